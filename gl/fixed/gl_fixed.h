// gl-fixed: the OpenGL 2.1 fixed-function pipeline. The notes' projection as a matrix,
// GL_LIGHTING with glLight and glMaterial, GL_FLAT or GL_SMOOTH, textures with GL_MODULATE,
// wireframe with glPolygonMode; primitive ids by a second pass that draws ids as colours.
// It honours only what fixed function can express: flat or Gouraud, half-vector specular, GL
// attenuation (which includes the notes' inverse square), added ambient, perspective
// interpolation, GL's colour conversion.
#pragma once

#include <memory>
#include <string_view>

#include "pipeline/renderer.h"

namespace pipediff {

// Flat and Gouraud (no per-pixel lighting: no Phong); GL's value of every rule but the culling
// choices, falloff and nearest texturing, which fixed function can express both ways.
const PipelineCapabilities& gl_fixed_capabilities();

// `context`: egl or osmesa. Throws InputError when GL is unusable.
std::unique_ptr<Renderer> make_gl_fixed_renderer(std::string_view context);

}  // namespace pipediff
