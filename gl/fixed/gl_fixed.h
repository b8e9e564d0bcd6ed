// gl-fixed: the OpenGL 2.1 fixed-function pipeline. The notes' projection as a matrix,
// GL_LIGHTING with glLight and glMaterial, GL_FLAT or GL_SMOOTH, textures with GL_MODULATE,
// wireframe with glPolygonMode; primitive ids by a second pass that draws ids as colours.
// It honours only what fixed function can express: flat or Gouraud, half-vector specular, GL
// attenuation (which includes the notes' inverse square), added ambient, perspective
// interpolation, GL's colour conversion.
#pragma once

#include <cstddef>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

bool gl_fixed_supports(std::size_t rule, int value);
bool gl_fixed_can_shade(Shading shading);  // no per-pixel lighting: no Phong

Frame render_gl_fixed(const Scene& scene, const RenderRequest& request);

}  // namespace pipediff
