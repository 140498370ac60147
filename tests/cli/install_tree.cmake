# Installs the build into a fresh prefix and checks that the installed
# wiremesh-cli finds the installed solver plugin (<prefix>/bin/../lib/wiremesh/plugins).
# Run by ctest: cmake -DBUILD_DIR=… -DPREFIX=… -P install_tree.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND "${PREFIX}/bin/wiremesh-cli" backends RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed wiremesh-cli backends failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "plugin loaded: ${PREFIX}/lib/wiremesh/plugins/libwm_ceres_backend.so \\(ceres\\)")
  message(FATAL_ERROR "the installed CLI did not load the installed Ceres plugin:\n${out}\n${err}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
