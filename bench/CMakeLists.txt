# Benchmarks print tables; results and commands live in docs/performance.md.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE wm_analysis)
wm_set_warnings(bench_model)
