# Loadable backends and exporters (Qt plugins), found through QPluginLoader in
# <bin>/../lib/wiremesh/plugins (build and install trees alike); plugins/README.md.
function(wm_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  wm_set_warnings(${name})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WM_PLUGIN_OUTPUT_DIR})
  install(TARGETS ${name} LIBRARY DESTINATION lib/wiremesh/plugins)
endfunction()

if(WM_BUILD_CERES_BACKEND)
  add_subdirectory(ceres_backend)
endif()
