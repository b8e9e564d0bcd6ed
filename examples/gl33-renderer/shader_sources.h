// The GLSL of shaders/, built into the binary (CMake writes shader_sources.cpp from
// shader_sources.cpp.in), so that the renderer runs from anywhere on the PATH.
#pragma once

namespace gl33::shader_sources {

extern const char* const lighting_glsl;
extern const char* const scene_vert;
extern const char* const scene_frag;

}  // namespace gl33::shader_sources
