find_package(benchmark REQUIRED)
add_executable(bench_interval interval_bench.cpp)
target_link_libraries(bench_interval PRIVATE fbv_core benchmark::benchmark)
