// Texture lookups for the CPU pipelines. Texture coordinates as in OBJ: (0, 0) is the image's
// bottom left, (1, 1) its top right; outside [0, 1] they repeat.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/image.h"
#include "pipeline/rules.h"

namespace pipediff {

// notes 3.3.1 as the course code does it: texel (floor(u W), floor((1 - v) H)), nearest.
glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv);

// GL_LINEAR with GL_REPEAT: the four texels around (u W - 1/2, (1 - v) H - 1/2), weighted by
// distance; texel centres sit at half-integers, as in GL.
glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv);

// The lookup the texture rule names: nearest (the notes' floor(uv * size), which is also GL's
// GL_NEAREST) or bilinear.
glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter);

}  // namespace pipediff
