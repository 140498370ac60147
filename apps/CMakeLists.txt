add_subdirectory(wiremesh-cli)
if(WM_BUILD_GUI)
  add_subdirectory(wiremesh)
endif()
