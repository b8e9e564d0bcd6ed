# examples/: programs of their own that read what pipediff writes. None of them includes or links
# anything of pipediff's (src/, reference/, gl/): each is another renderer, written apart, whose
# pictures pipediff measures (examples/README.md, examples/manifest.json).

# gl33-renderer: draws a `pipediff export` with OpenGL 3.3 core (EGL surfaceless, libOpenGL),
# GLSL 330 and its own OBJ reader. Built into build/examples/gl33-renderer/, where a suite run
# finds it on the PATH.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
set(GL33_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/gl33-renderer)
# The shaders go into the binary: read here, written into a source file by configure_file.
file(READ ${GL33_SOURCE}/shaders/lighting.glsl LIGHTING_GLSL)
file(READ ${GL33_SOURCE}/shaders/scene.vert SCENE_VERT)
file(READ ${GL33_SOURCE}/shaders/scene.frag SCENE_FRAG)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${GL33_SOURCE}/shaders/lighting.glsl ${GL33_SOURCE}/shaders/scene.vert
  ${GL33_SOURCE}/shaders/scene.frag)
configure_file(${GL33_SOURCE}/shader_sources.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp @ONLY)
add_executable(gl33-renderer
  gl33-renderer/main.cpp
  gl33-renderer/draw.cpp
  gl33-renderer/egl_context.cpp
  gl33-renderer/export_file.cpp
  gl33-renderer/geometry.cpp
  gl33-renderer/images.cpp
  gl33-renderer/obj_file.cpp
  gl33-renderer/polygon.cpp
  gl33-renderer/text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp
)
target_include_directories(gl33-renderer PRIVATE ${GL33_SOURCE})
target_link_libraries(gl33-renderer PRIVATE OpenGL::OpenGL OpenGL::EGL glm::glm
  nlohmann_json::nlohmann_json PkgConfig::STB PkgConfig::TURBOJPEG)
set_target_properties(gl33-renderer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/gl33-renderer)

if(BUILD_TESTING)
  # The renderer end to end without the suite: export, draw, compare with cpu-raster under the
  # manifest's policy, and the id image decoded.
  add_test(NAME example.gl33_renderer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gl33_renderer_test.sh
                   $<TARGET_FILE:pipediff> $<TARGET_FILE:gl33-renderer>)
endif()
