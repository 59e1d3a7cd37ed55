find_package(benchmark REQUIRED)

add_executable(bench_interval interval_bench.cpp)
target_link_libraries(bench_interval PRIVATE fbv_core benchmark::benchmark)

# Reuses the test suite's random model generator.
add_executable(bench_dynamics dynamics_bench.cpp)
target_include_directories(bench_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_dynamics PRIVATE fbv benchmark::benchmark)

# Time to certify each constant of a shipped model: `bench_constants MODEL [gap]` prints a table.
add_executable(bench_constants constants_bench.cpp)
target_link_libraries(bench_constants PRIVATE fbv)

# Certified enclosures versus Nelder-Mead (single and multi-start) and random sampling, on the
# same functions and domains: `bench_sampling MODEL [options]` prints Markdown
# (scripts/sampling-benchmark.sh writes benchmarks/results/sampling.md).
find_package(NLopt REQUIRED)
add_executable(bench_sampling sampling_bench.cpp)
target_link_libraries(bench_sampling PRIVATE fbv NLopt::nlopt)

# Time to certify the conditions' constants versus the arm's dimension (rover base, 2..6 active
# joints): `bench_scaling models/rover [gap] [limit]` (scripts/scaling-benchmark.sh).
add_executable(bench_scaling scaling_bench.cpp)
target_link_libraries(bench_scaling PRIVATE fbv)

# Replay of a certificate, fast versus --exact (MPFI), in the same run: `bench_check CERT`.
add_executable(bench_check check_bench.cpp)
target_link_libraries(bench_check PRIVATE fbv)
