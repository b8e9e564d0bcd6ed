# Unit tests (GoogleTest), one binary per layer of the tree so that each links only what its
# layer may see, every test registered with ctest; conformance cases; command-line tests.
find_package(GTest REQUIRED)
find_package(tinyobjloader REQUIRED)  # an independent OBJ reader to check ours against
include(GoogleTest)

function(pipediff_test_binary name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE unit)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PIPEDIFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PIPEDIFF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PIPEDIFF_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images"
    PIPEDIFF_MODELS_DIR="${PROJECT_SOURCE_DIR}/third_party/models")
  if(ARG_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# src/: errors and outputs, images, scenes and loaders, rules and clip space, the comparer.
# No renderer.
pipediff_test_binary(pipediff_core_tests
  SOURCES
    unit/base/error_test.cpp
    unit/base/input_file_test.cpp
    unit/base/json_input_test.cpp
    unit/base/output_file_test.cpp
    unit/base/output_folder_test.cpp
    unit/image/colour_test.cpp
    unit/image/image_test.cpp
    unit/scene/camera_test.cpp
    unit/scene/normals_test.cpp
    unit/scene/obj_against_tinyobj_test.cpp
    unit/scene/obj_loader_test.cpp
    unit/scene/scene_file_test.cpp
    unit/scene/triangulate_test.cpp
    unit/pipeline/clip_space_test.cpp
    unit/pipeline/capabilities_test.cpp
    unit/pipeline/rules_test.cpp
    unit/pipeline/projection_test.cpp
    unit/compare/compare_test.cpp
    unit/compare/diff_pictures_test.cpp
    unit/compare/fail_reason_test.cpp
  LIBRARIES pipediff_core tinyobjloader::tinyobjloader)

# reference/: the CPU pipelines, without GL.
pipediff_test_binary(pipediff_reference_tests
  SOURCES
    unit/reference/raster/interpolation_test.cpp
    unit/reference/raster/line_test.cpp
    unit/reference/raster/rakes_test.cpp
    unit/reference/raster/cpu_raster_test.cpp
    unit/reference/raster/golden_test.cpp
    unit/reference/raster/threads_test.cpp
    unit/reference/raster/pixel_trace_test.cpp
    unit/reference/raster/llvmpipe/clipper_test.cpp
    unit/reference/raster/llvmpipe/coverage_test.cpp
    unit/reference/raster/llvmpipe/depth_test.cpp
    unit/reference/raster/llvmpipe/lines_test.cpp
    unit/reference/raster/llvmpipe/points_test.cpp
    unit/reference/shading/lighting_test.cpp
    unit/reference/shading/surface_shading_test.cpp
    unit/reference/shading/texture_sampling_test.cpp
    unit/reference/raytrace/cpu_ray_test.cpp
    unit/reference/raytrace/ray_intersect_test.cpp
    unit/reference/raytrace/bvh_test.cpp
    unit/reference/raytrace/ray_packet_test.cpp
  LIBRARIES pipediff_reference pipediff_compare)

# The pipelines together, through the registry: OpenGL (Mesa's llvmpipe here) against the CPU
# side, the GLSL lighting against the C++.
pipediff_test_binary(pipediff_pipeline_tests
  SOURCES
    unit/registry/gl_pipelines_test.cpp
    unit/registry/lighting_glsl_test.cpp
    unit/registry/persistent_renderer_test.cpp
    unit/registry/rule_checklist_test.cpp
    unit/registry/rounding_ties_test.cpp
    unit/sweep/case_scene_test.cpp
    unit/sweep/generated_models_test.cpp
    unit/sweep/random_view_test.cpp
    unit/sweep/sweep_test.cpp
    unit/session/explain_test.cpp
    unit/session/lesson_test.cpp
    unit/session/shapley_test.cpp
    unit/gl/vertex_layout_test.cpp
  LIBRARIES pipediff_registry pipediff_reference pipediff_gl pipediff_compare pipediff_sweep
    pipediff_session)

# The suite: its manifest and baseline, and its reports (JUnit XML, JSON and its merge, the HTML
# page) on results made by hand, checked again by python3's ElementTree (suite/check_junit.py)
# and headless Chromium (suite/screenshot_html.sh).
pipediff_test_binary(pipediff_suite_tests
  SOURCES
    unit/suite/manifest_test.cpp
    unit/suite/outside_command_test.cpp
    unit/suite/suite_reports_test.cpp
  LIBRARIES pipediff_suite nlohmann_json::nlohmann_json)

# Command-line tests: real models from Debian's assimp-testmodels and our own hostile inputs.
foreach(group help builtin ray models invalid hostile gl compare sweep export lesson)
  add_test(NAME cli.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:pipediff> ${group})
endforeach()

# The layout's arrows (docs/architecture.md): which folders may include which. The README's and
# docs/' links: each to a file in the repository.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The lab (docs/lab): every exercise runs, and its answers are what pipediff prints.
add_test(NAME lab.answers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lab/check_lab.sh $<TARGET_FILE:pipediff>)

add_test(NAME layout.includes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout.links
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_links.py ${PROJECT_SOURCE_DIR})
# docs/architecture.md, the contributor's map, names only files and folders that exist.
add_test(NAME layout.architecture
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_architecture.py ${PROJECT_SOURCE_DIR})

# The window (pipediff-view): its model without a window, then the real window under Xvfb.
pipediff_test_binary(pipediff_view_tests
  SOURCES
    view/view_model_test.cpp
    view/view_window_test.cpp
  LIBRARIES pipediff_view_model
  # One X server at a time: xvfb-run -a picks a free display number, racily when two start at once.
  PROPERTIES RESOURCE_LOCK xvfb)
target_include_directories(pipediff_view_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(pipediff_view_tests PRIVATE
  PIPEDIFF_VIEW="$<TARGET_FILE:pipediff-view>" PIPEDIFF_CLI="$<TARGET_FILE:pipediff>")
add_dependencies(pipediff_view_tests pipediff-view pipediff)

# pipediff suite end to end: outcomes, baselines, goldens, reports, bad manifests.
foreach(group outcomes baseline goldens reports manifest)
  add_test(NAME suite.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite/suite_test.sh $<TARGET_FILE:pipediff> ${group})
  set_tests_properties(suite.${group} PROPERTIES LABELS suite)
endforeach()
add_test(NAME suite.example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite/suite_test.sh $<TARGET_FILE:pipediff> example
                 $<TARGET_FILE_DIR:gl33-renderer>)
set_tests_properties(suite.example PROPERTIES LABELS "suite;example")

# The conformance cases are manifests (conformance/conformance.json) run by pipediff suite, a
# ctest per group; conformance/baseline.csv holds the named residuals.
# Under the sanitizers (scripts/sanitize.sh) the sweep runs its shard 1/4, 64 of its 256 cases:
# the same code on every model, in a quarter of the time that -O1 and ASan take.
set(sweep_part "")
if(PIPEDIFF_SANITIZE)
  set(sweep_part --shard 1/4)
endif()
foreach(group scenes wireframe sweep)
  set(part "")
  if(group STREQUAL "sweep")
    set(part ${sweep_part})
  endif()
  add_test(NAME conformance.${group}
           COMMAND $<TARGET_FILE:pipediff> suite ${CMAKE_CURRENT_SOURCE_DIR}/conformance/conformance.json
                   --filter ${group}.* ${part} --baseline ${CMAKE_CURRENT_SOURCE_DIR}/conformance/baseline.csv
                   -j 2 --out ${CMAKE_CURRENT_BINARY_DIR}/conformance/${group}
                   --junit ${CMAKE_CURRENT_BINARY_DIR}/conformance/${group}.xml)
  set_tests_properties(conformance.${group} PROPERTIES LABELS "conformance;${group}")
endforeach()
# The longest test: started first, so that the others run beside it rather than after it.
set_tests_properties(conformance.sweep PROPERTIES COST 10000)

# Faults rather than malformed bytes (tests/faults/faults_test.sh): devices, FIFOs and links as
# outputs and inputs, deep JSON, two suites into one folder, signals and kill -9 checked with the
# process table, shards that do not belong together, a command that prints a megabyte, read-only
# and full file systems (tmpfs mounts: these run as root, as CI does).
foreach(group outputs inputs json crowd signals merge caps paths)
  add_test(NAME faults.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/faults_test.sh $<TARGET_FILE:pipediff> ${group})
  set_tests_properties(faults.${group} PROPERTIES LABELS faults)
endforeach()
