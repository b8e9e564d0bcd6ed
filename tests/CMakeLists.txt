# Unit tests (GoogleTest, one binary, each test registered with ctest) and command-line tests.
find_package(GTest REQUIRED)
find_package(tinyobjloader REQUIRED)  # an independent OBJ reader to check ours against
include(GoogleTest)

add_executable(pipediff_unit_tests
  # core
  unit/camera_test.cpp
  unit/clip_space_test.cpp
  unit/colour_test.cpp
  unit/compare_test.cpp
  unit/diff_pictures_test.cpp
  unit/normals_test.cpp
  unit/pipeline_rules_test.cpp
  unit/scene_file_test.cpp
  # loaders (images, PPM, OBJ, MTL)
  unit/image_test.cpp
  unit/obj_loader_test.cpp
  unit/obj_against_tinyobj_test.cpp
  unit/triangulate_test.cpp
  # reference
  unit/interpolation_test.cpp
  unit/line_test.cpp
  unit/projection_test.cpp
  unit/rakes_test.cpp
  unit/pixel_centres_test.cpp
  unit/llvmpipe_clipper_test.cpp
  unit/lighting_test.cpp
  unit/texture_sampling_test.cpp
  unit/cpu_raster_test.cpp
  unit/cpu_ray_test.cpp
  unit/ray_intersect_test.cpp
  unit/bvh_test.cpp
  unit/ray_packet_test.cpp
  # OpenGL (Mesa's llvmpipe here), against the CPU side
  unit/gl_pipelines_test.cpp
  unit/lighting_glsl_test.cpp
  # conformance: cpu-raster (gl rules) against llvmpipe
  conformance/conformance_test.cpp
  unit/golden_test.cpp
)
target_link_libraries(pipediff_unit_tests PRIVATE pipediff_reference pipediff_gl GTest::gtest GTest::gtest_main
  tinyobjloader::tinyobjloader)
target_compile_definitions(pipediff_unit_tests PRIVATE
  PIPEDIFF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PIPEDIFF_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images"
  PIPEDIFF_MODELS_DIR="${PROJECT_SOURCE_DIR}/third_party/models")
gtest_discover_tests(pipediff_unit_tests DISCOVERY_TIMEOUT 60)

# Command-line tests: real models from Debian's assimp-testmodels and our own hostile inputs.
foreach(group help builtin ray models invalid hostile gl compare)
  add_test(NAME cli.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:pipediff> ${group})
endforeach()
