# Benchmarks print tables; results and commands live in docs/performance.md.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE wm_analysis)
wm_set_warnings(bench_model)
add_executable(bench_spatial bench_spatial.cpp)
target_link_libraries(bench_spatial PRIVATE wm_model)
wm_set_warnings(bench_spatial)
