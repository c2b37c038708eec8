# Micro-benchmarks of the CPU core (Google Benchmark); GL frame times are `phonglab bench`.
find_package(benchmark REQUIRED)
add_executable(phonglab_microbench core_bench.cpp)
target_link_libraries(phonglab_microbench PRIVATE phonglab_core benchmark::benchmark
                                                  phonglab_warnings)
