// gl-shader: OpenGL 3.3 core with GLSL (gl/shaders). The vertex stage is the notes' camera and
// projection; flat and Gouraud light in the vertex stage, Phong in the fragment stage, with
// every lighting rule; affine or perspective interpolation; scene-wide primitive ids.
#pragma once

#include <cstddef>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

bool gl_shader_supports(std::size_t rule, int value);

// Frame depth is GL's window z (greater is nearer). Throws InputError when GL is unusable.
Frame render_gl_shader(const Scene& scene, const RenderRequest& request);

}  // namespace pipediff
