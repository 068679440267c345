# Kernel benchmarks (not part of the test suite): build/bench/bench_kernels
find_package(benchmark REQUIRED)
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE pdp_model pdp_solvers benchmark::benchmark)
# The bare PMB sweep, directed against pair-once (issue 11): build/bench/bench_pairs
add_executable(bench_pairs bench_pairs.cpp)
target_link_libraries(bench_pairs PRIVATE pdp_core benchmark::benchmark OpenMP::OpenMP_CXX)
