# Benchmarks: the comparer against memcpy of the same bytes (Google Benchmark); cpu-ray BVH throughput.
find_package(benchmark REQUIRED)

add_executable(pipediff_bench compare_bench.cpp)
target_link_libraries(pipediff_bench PRIVATE pipediff_core benchmark::benchmark)

# Primary-ray throughput of the cpu-ray BVH on an OBJ model (plain timing, no framework).
add_executable(pipediff_ray_bench ray_bench.cpp)
target_link_libraries(pipediff_ray_bench PRIVATE pipediff_reference Threads::Threads)
