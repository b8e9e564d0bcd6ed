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
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # Debian builds the stb implementations into libstb

# core: scene model and loaders, camera, images, pipeline rules. No GL, no renderer.
add_library(pipediff_core STATIC
  src/camera.cpp
  src/clip_space.cpp
  src/colour.cpp
  src/colour_map.cpp
  src/depth_range.cpp
  src/compare.cpp
  src/diff_pictures.cpp
  src/image.cpp
  src/mtl_loader.cpp
  src/normals.cpp
  src/obj_loader.cpp
  src/output_file.cpp
  src/pipeline_rules.cpp
  src/ppm.cpp
  src/report.cpp
  src/scene_file.cpp
  src/scene_info.cpp
  src/text.cpp
  src/triangulate.cpp
  src/warnings.cpp
)
target_include_directories(pipediff_core PUBLIC src)
target_link_libraries(pipediff_core PRIVATE PkgConfig::STB)
target_link_libraries(pipediff_core PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(pipediff_core PUBLIC
  GLM_FORCE_CTOR_INIT
  PIPEDIFF_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")

# reference: the CPU pipelines of the notes. Links core only; never sees GL.
add_library(pipediff_reference STATIC
  reference/raster/cpu_raster.cpp
  reference/raster/line.cpp
  reference/raster/projection.cpp
  reference/raytrace/bvh.cpp
  reference/raytrace/cpu_ray.cpp
  reference/raytrace/intersect.cpp
  reference/raytrace/ray_packet.cpp
  reference/shading/lighting.cpp
  reference/shading/surface_shading.cpp
  reference/shading/texture_sampling.cpp
)
target_include_directories(pipediff_reference PUBLIC reference)
target_link_libraries(pipediff_reference PUBLIC pipediff_core Threads::Threads)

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
  gl/platform/egl_context.cpp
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
target_link_libraries(pipediff_gl PUBLIC pipediff_core PRIVATE PkgConfig::EGL ${CMAKE_DL_LIBS})

# The command-line tool.
add_executable(pipediff
  src/app/main.cpp
  src/app/compare_command.cpp
  src/app/diff_command.cpp
  src/app/explain_command.cpp
  src/app/info_command.cpp
  src/app/policy_options.cpp
  src/app/pipelines.cpp
  src/app/render_command.cpp
  src/app/render_options.cpp
)
target_link_libraries(pipediff PRIVATE pipediff_reference pipediff_gl CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(PIPEDIFF_BENCHMARKS "Build the benchmarks (bench/)" ON)
if(PIPEDIFF_BENCHMARKS)
  add_subdirectory(bench)
endif()
