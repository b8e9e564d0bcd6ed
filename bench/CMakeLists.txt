# Benchmarks (Google Benchmark): the comparer against memcpy of the same bytes.
find_package(benchmark REQUIRED)

add_executable(pipediff_bench compare_bench.cpp)
target_link_libraries(pipediff_bench PRIVATE pipediff_core benchmark::benchmark)
