# Benchmarks: never part of the test suite. See bench/README.md.
find_package(benchmark REQUIRED)

add_executable(bench_dam_break bench_dam_break.cpp)
target_link_libraries(bench_dam_break PRIVATE hydrolink_core)

add_executable(bench_neighbors bench_neighbors.cpp)
target_link_libraries(bench_neighbors PRIVATE hydrolink_core benchmark::benchmark_main)
