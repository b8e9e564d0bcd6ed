# pipediff: renders one scene through several graphics pipelines and reports where they differ.
cmake_minimum_required(VERSION 3.25)
project(pipediff VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Golden images compare bit for bit: keep the floating-point results the same on every build.
# -fno-math-errno changes no result (nothing reads errno after arithmetic); it lets a loop of
# square roots become one instruction over its lanes (shading/lanes.h).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno)
# The building machine's AVX2 and FMA where it has them (x86-64-v3): llvmpipe's attribute planes
# are fused multiply-adds (std::fma), otherwise a call into libm per plane and pixel, and loops over
# pixels vectorise eight wide. -ffp-contract=off keeps every other sum as it is written, so the
# pictures are the same with and without; PIPEDIFF_PORTABLE=ON builds for any x86-64.
option(PIPEDIFF_PORTABLE "Build for any x86-64, not for this machine's AVX2 and FMA" OFF)
if(NOT PIPEDIFF_PORTABLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        PIPEDIFF_HOST_HAS_AVX2_FMA)
  if(PIPEDIFF_HOST_HAS_AVX2_FMA)
    add_compile_options(-march=x86-64-v3)
  endif()
endif()
# AddressSanitizer and UndefinedBehaviorSanitizer over everything (scripts/sanitize.sh).
option(PIPEDIFF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(PIPEDIFF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/, scripts/fuzz.sh): clang only; every library instrumented for them.
option(PIPEDIFF_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)
if(PIPEDIFF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PIPEDIFF_FUZZ needs clang: configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # Debian builds the stb implementations into libstb
# Decoders of files from anywhere: libpng and libjpeg-turbo (src/image/decoders.h says why);
# libpng encodes too (src/image/png_encoder.h says how).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

# core: src/ by concept, a library each, the arrows between them in their links. No GL, no
# renderer: nothing here includes reference/ or gl/ (tests/layout checks it).
#   base: errors, warnings, writing files whole
add_library(pipediff_base STATIC
  src/base/error.cpp
  src/base/input_file.cpp
  src/base/json_input.cpp
  src/base/output_file.cpp
  src/base/frame_memory.cpp
  src/base/output_folder.cpp
  src/base/warnings.cpp
)
target_include_directories(pipediff_base PUBLIC src)
target_link_libraries(pipediff_base PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(pipediff_base PUBLIC GLM_FORCE_CTOR_INIT)
#   image: RGBA8 images, PNG, JPEG and PPM, colours, colour maps, text
add_library(pipediff_image STATIC
  src/image/colour_map.cpp
  src/image/image.cpp
  src/image/jpeg_decoder.cpp
  src/image/png_decoder.cpp
  src/image/png_encoder.cpp
  src/image/ppm.cpp
  src/image/text.cpp
)
target_link_libraries(pipediff_image PUBLIC pipediff_base glm::glm
  PRIVATE PkgConfig::STB PkgConfig::PNG PkgConfig::TURBOJPEG)  # stb: text.cpp's font
#   scene: the scene model, OBJ/MTL and scene files, triangulation, normals, the camera
add_library(pipediff_scene STATIC
  src/scene/camera.cpp
  src/scene/mtl_loader.cpp
  src/scene/normals.cpp
  src/scene/obj_loader.cpp
  src/scene/scene_file.cpp
  src/scene/scene_info.cpp
  src/scene/triangulate.cpp
)
target_link_libraries(pipediff_scene PUBLIC pipediff_image PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(pipediff_scene PRIVATE
  PIPEDIFF_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
#   pipeline: the rules, the request, the frame, clip space, eye space and depth range, the renderer
#   interface
add_library(pipediff_pipeline STATIC
  src/pipeline/capabilities.cpp
  src/pipeline/clip_space.cpp
  src/pipeline/depth_range.cpp
  src/pipeline/eye_space.cpp
  src/pipeline/projection.cpp
  src/pipeline/near_cull.cpp
  src/pipeline/primitive_ids.cpp
  src/pipeline/renderer.cpp
  src/pipeline/rules.cpp
)
target_link_libraries(pipediff_pipeline PUBLIC pipediff_scene)
#   compare: metrics, causes, the pictures of a difference, reports
add_library(pipediff_compare STATIC
  src/compare/compare.cpp
  src/compare/diff_pictures.cpp
  src/compare/fail_reason.cpp
  src/compare/html_text.cpp
  src/compare/report.cpp
)
target_link_libraries(pipediff_compare PUBLIC pipediff_pipeline PRIVATE nlohmann_json::nlohmann_json)
add_library(pipediff_core INTERFACE)
target_link_libraries(pipediff_core INTERFACE
  pipediff_base pipediff_image pipediff_scene pipediff_pipeline pipediff_compare)

# reference: the CPU pipelines of the notes. Links core only; never sees GL.
add_library(pipediff_reference STATIC
  reference/raster/cpu_raster.cpp
  reference/raster/tiles.cpp
  reference/raster/primitive_batches.cpp
  reference/raster/line.cpp
  reference/raster/llvmpipe/vertex_transform.cpp
  reference/raster/screen_primitive.cpp
  reference/raster/vertex_stage.cpp
  reference/raytrace/bvh.cpp
  reference/raytrace/cpu_ray.cpp
  reference/raytrace/intersect.cpp
  reference/raytrace/ray_packet.cpp
  reference/shading/lighting.cpp
  reference/shading/surface_shading.cpp
)
target_include_directories(pipediff_reference PUBLIC reference)
target_link_libraries(pipediff_reference PUBLIC pipediff_pipeline Threads::Threads)

# gl: the OpenGL pipelines. Links core only; never sees reference. GL entry points come from
# each context's getProcAddress, so neither libGL nor libOSMesa is linked (libOSMesa is opened
# at run time); libEGL exports no gl* names.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
set(PIPEDIFF_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/lighting.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/lighting_probe.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/raster.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/raster.vert
)
string(REPLACE ";" "|" PIPEDIFF_SHADER_LIST "${PIPEDIFF_SHADERS}")  # one shell word
set(PIPEDIFF_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(
  OUTPUT ${PIPEDIFF_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PIPEDIFF_EMBEDDED_SHADERS} -DINPUTS=${PIPEDIFF_SHADER_LIST}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gl/embed_shaders.cmake
  DEPENDS ${PIPEDIFF_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/gl/embed_shaders.cmake
  COMMENT "Embedding GLSL sources"
  VERBATIM)
add_library(pipediff_gl STATIC
  gl/fixed/gl_fixed.cpp
  gl/gl_scene.cpp
  gl/platform/egl_context.cpp
  gl/platform/frame_timer.cpp
  gl/platform/framebuffer.cpp
  gl/platform/gl_context.cpp
  gl/platform/gl_functions.cpp
  gl/platform/osmesa_context.cpp
  gl/scene_geometry.cpp
  gl/scene_textures.cpp
  gl/shader/gl_shader.cpp
  gl/shader/program.cpp
  ${PIPEDIFF_EMBEDDED_SHADERS}
)
target_include_directories(pipediff_gl PUBLIC gl)
# Prototypes for decltype in gl_functions.h, whichever header includes GL/gl.h first.
target_compile_definitions(pipediff_gl PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(pipediff_gl PUBLIC pipediff_pipeline PRIVATE PkgConfig::EGL ${CMAKE_DL_LIBS})

# registry: the pipelines by name, with what each can do; the one place that sees both the CPU
# and the GL pipelines. The CLI, the tests, the window and the benchmarks create renderers here.
add_library(pipediff_registry STATIC src/registry/registry.cpp)
target_link_libraries(pipediff_registry PUBLIC pipediff_pipeline PRIVATE pipediff_reference pipediff_gl)

# sweep: random views of many models against the 1-step target (pipediff sweep, the conformance
# sweep test, and later the suite).
add_library(pipediff_sweep STATIC
  src/sweep/case_scene.cpp
  src/sweep/generated_models.cpp
  src/sweep/random_view.cpp
  src/sweep/sweep.cpp
  src/sweep/sweep_models.cpp
)
target_compile_definitions(pipediff_sweep PRIVATE
  PIPEDIFF_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/third_party/models")
target_link_libraries(pipediff_sweep PUBLIC pipediff_registry pipediff_compare
  PRIVATE nlohmann_json::nlohmann_json)

# The docs lesson quotes, built in (rule_docs.h); CMake configures again when they change.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/docs/pipelines.md" PIPEDIFF_PIPELINES_MD)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/docs/notes.md" PIPEDIFF_NOTES_MD)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  docs/pipelines.md docs/notes.md src/session/docs_text.cpp.in)
configure_file(src/session/docs_text.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/docs_text.cpp"
  @ONLY)

# session: what the command line and the window share: the rendering and policy options, the
# prepared sides and their renderers.
add_library(pipediff_session STATIC
  src/session/policy_options.cpp
  src/session/phase_clock.cpp
  src/session/progress_line.cpp
  src/session/render_options.cpp
  src/session/diff_folder.cpp
  src/session/view_scene.cpp
  src/session/export_scene.cpp
  src/session/explain.cpp
  src/session/shapley.cpp
  src/session/measure.cpp
  src/session/lesson.cpp
  src/session/empty_picture.cpp
  src/session/rule_docs.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/generated/docs_text.cpp"
)
target_link_libraries(pipediff_session PUBLIC pipediff_registry pipediff_compare CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json)

# suite: conformance runs from a manifest (pipediff suite): cases, outcomes, baselines, goldens,
# worker processes, and the reports (JUnit XML, JSON, HTML).
add_library(pipediff_suite STATIC
  src/suite/baseline.cpp
  src/suite/case_folder.cpp
  src/suite/case_runner.cpp
  src/suite/child_processes.cpp
  src/suite/ending_signals.cpp
  src/suite/html_report.cpp
  src/suite/junit_report.cpp
  src/suite/manifest.cpp
  src/suite/outcome.cpp
  src/suite/outside_command.cpp
  src/suite/suite_folder.cpp
  src/suite/suite_json.cpp
  src/suite/worker_pool.cpp
)
target_link_libraries(pipediff_suite PUBLIC pipediff_session pipediff_sweep
  PRIVATE nlohmann_json::nlohmann_json)

# The command-line tool.
add_executable(pipediff
  src/app/main.cpp
  src/app/compare_command.cpp
  src/app/diff_command.cpp
  src/app/explain_command.cpp
  src/app/lesson_command.cpp
  src/app/info_command.cpp
  src/app/render_command.cpp
  src/app/sweep_command.cpp
  src/app/export_command.cpp
  src/app/suite_command.cpp
)
target_link_libraries(pipediff PRIVATE pipediff_session pipediff_sweep pipediff_suite
  nlohmann_json::nlohmann_json)

# The window: GLFW and Dear ImGui (Debian's libimgui.a carries its GLFW and OpenGL 3 backends)
# on libGL's GLX for display only; the pipelines render on a worker thread through the same
# renderers as the command line (EGL or OSMesa).
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(pipediff_view_model STATIC
  src/view/explain_table.cpp
  src/view/frame_worker.cpp
  src/view/orbit_camera.cpp
  src/view/panel_layout.cpp
  src/view/predict.cpp
  src/view/script.cpp
  src/view/view_labels.cpp
)
target_link_libraries(pipediff_view_model PUBLIC pipediff_session pipediff_sweep)
add_executable(pipediff-view
  src/view/main.cpp
  src/view/display_texture.cpp
  src/view/view_app.cpp
  src/view/view_inspector.cpp
  src/view/view_panels.cpp
  src/view/view_pictures.cpp
  src/view/view_predict.cpp
)
target_link_libraries(pipediff-view PRIVATE pipediff_view_model PkgConfig::IMGUI glfw OpenGL::GL
  nlohmann_json::nlohmann_json)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(PIPEDIFF_BENCHMARKS "Build the benchmarks (bench/)" ON)
if(PIPEDIFF_BENCHMARKS)
  add_subdirectory(bench)
endif()
# Programs of their own that read what pipediff writes (the GL 3.3 renderer of its exports).
add_subdirectory(examples)
if(PIPEDIFF_FUZZ)
  add_subdirectory(fuzz)
endif()
