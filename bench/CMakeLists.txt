# Kernel benchmarks (not part of the test suite): build/bench/bench_kernels
find_package(benchmark REQUIRED)
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE pdp_model pdp_solvers benchmark::benchmark)
