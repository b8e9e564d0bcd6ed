# Benchmarks: the comparer against memcpy of the same bytes (Google Benchmark); cpu-ray BVH
# throughput beside Embree; every pipeline's frame cost through the renderer interface.
find_package(benchmark REQUIRED)

add_executable(pipediff_bench compare_bench.cpp)
target_link_libraries(pipediff_bench PRIVATE pipediff_compare benchmark::benchmark)

# Primary-ray throughput of the cpu-ray BVH beside Embree 3 (Debian's libembree-dev) on the same
# rays: Embree is the benchmark's reference point only, so nothing else links it.
# scripts/setup.sh installs it; without it the configure fails rather than drop the benchmark.
find_package(embree 3 REQUIRED)
add_executable(pipediff_ray_bench ray_bench.cpp)
target_link_libraries(pipediff_ray_bench PRIVATE pipediff_reference embree Threads::Threads)
target_compile_definitions(pipediff_ray_bench PRIVATE
  PIPEDIFF_MODELS_DIR="${PROJECT_SOURCE_DIR}/third_party/models")

# Frame cost of every pipeline through the renderer interface: persistent (warm) against a fresh
# renderer per frame (one-shot), side by side.
add_executable(pipediff_renderer_bench renderer_bench.cpp)
target_link_libraries(pipediff_renderer_bench PRIVATE pipediff_registry benchmark::benchmark)

# cpu-raster's warm frames against llvmpipe's through persistent renderers, pair by pair; the
# scaling exponents; whole commands' time and peak memory (it runs the pipediff binary).
add_executable(pipediff_raster_bench raster_bench.cpp)
target_link_libraries(pipediff_raster_bench PRIVATE pipediff_registry)
target_compile_definitions(pipediff_raster_bench PRIVATE
  PIPEDIFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PIPEDIFF_BINARY="$<TARGET_FILE:pipediff>")
add_dependencies(pipediff_raster_bench pipediff)
