# Benchmarks (Google Benchmark). Not tests: run them with Scripts/benchmark.sh.
find_package(benchmark REQUIRED)
add_executable(BenchPhongShading BenchPhongShading.cxx)
target_link_libraries(BenchPhongShading PRIVATE LocalIllumination::Core benchmark::benchmark)
localillumination_warnings(BenchPhongShading)
