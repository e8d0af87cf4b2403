# umvr-bench: quick per-algorithm timings with Google Benchmark (`make bench`).
find_package(benchmark REQUIRED)
add_executable(umvr-bench bench_main.cpp integrator_bench.cpp)
target_link_libraries(umvr-bench PRIVATE umvr_harness benchmark::benchmark)
set_target_properties(umvr-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
