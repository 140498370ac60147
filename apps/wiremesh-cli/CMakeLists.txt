add_executable(wiremesh-cli main.cpp cli_commands.cpp)
target_link_libraries(wiremesh-cli PRIVATE wm_analysis)
target_compile_definitions(wiremesh-cli PRIVATE WM_VERSION="${PROJECT_VERSION}")
wm_set_warnings(wiremesh-cli)
