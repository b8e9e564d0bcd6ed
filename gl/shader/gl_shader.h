// gl-shader: OpenGL 3.3 core with GLSL (gl/shaders). The vertex stage is the notes' camera and
// projection; flat and Gouraud light in the vertex stage, Phong in the fragment stage, with
// every lighting rule; affine or perspective interpolation; scene-wide primitive ids.
#pragma once

#include <memory>
#include <string_view>

#include "pipeline/renderer.h"

namespace pipediff {

// GL decides coverage, depth and line rasterisation itself; every other rule is a choice.
const PipelineCapabilities& gl_shader_capabilities();

// `context`: egl or osmesa. Frame depth is GL's window z (greater is nearer). Throws InputError
// when GL is unusable.
std::unique_ptr<Renderer> make_gl_shader_renderer(std::string_view context);

}  // namespace pipediff
