add_executable(wiremesh main.cpp)
target_link_libraries(wiremesh PRIVATE wm_ui)
target_compile_definitions(wiremesh PRIVATE WM_VERSION="${PROJECT_VERSION}")
wm_set_warnings(wiremesh)
