// Texture lookups for the CPU pipelines. Texture coordinates as in OBJ: (0, 0) is the image's
// bottom left, (1, 1) its top right; outside [0, 1] they repeat. GL's t is v itself: the GL
// pipelines upload an image bottom row first, so GL's row 0 is the image's last.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/image.h"
#include "pipeline/rules.h"

namespace pipediff {

// notes 3.3.1 as the course code does it: texel (floor(u W), floor((1 - v) H)), nearest.
glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv);

// GL_NEAREST with GL_REPEAT (GL 4.6 section 8.14.2: i = floor(s W) mod W), computed as llvmpipe
// does for every size: the fraction of s, held below 1, times W, truncated. The two agree but
// where s W rounds onto a texel edge; where s is just below an integer, s - floor(s) rounds to
// 1 and the last texel is taken, not the first.
glm::vec3 sample_gl_nearest(const Image& texture, glm::vec2 uv);

// GL_LINEAR with GL_REPEAT: the four texels around (s W - 1/2, t H - 1/2), weighted by
// distance; texel centres sit at half-integers, as in GL.
glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv);

// The lookup the texture rule names.
glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter);

}  // namespace pipediff
