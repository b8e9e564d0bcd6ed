// Texture lookups for the CPU pipelines. Texture coordinates as in OBJ: (0, 0) is the image's
// bottom left, (1, 1) its top right; outside [0, 1] they repeat, or are held at the edge (an
// MTL's `-clamp on`: GL_CLAMP_TO_EDGE). GL's t is v itself: the GL pipelines upload an image
// bottom row first, so GL's row 0 is the image's last.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/image.h"
#include "pipeline/rules.h"

namespace pipediff {

enum class TextureWrap { repeat, clamp_to_edge };

// notes 3.3.1 as the course code does it: texel (floor(u W), floor((1 - v) H)), nearest.
glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv,
                         TextureWrap wrap = TextureWrap::repeat);

// GL_NEAREST with GL_REPEAT (GL 4.6 section 8.14.2: i = floor(s W) mod W), computed as llvmpipe
// does for every size: the fraction of s, held below 1, times W, truncated. The two agree but
// where s W rounds onto a texel edge; where s is just below an integer, s - floor(s) rounds to
// 1 and the last texel is taken, not the first. GL_CLAMP_TO_EDGE: floor(s W) held to [0, W - 1].
glm::vec3 sample_gl_nearest(const Image& texture, glm::vec2 uv,
                            TextureWrap wrap = TextureWrap::repeat);

// GL_LINEAR: the four texels around (s W - 1/2, t H - 1/2), weighted by distance; texel
// centres sit at half-integers, as in GL. Indices past the edge wrap around, or are held to it.
glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv,
                          TextureWrap wrap = TextureWrap::repeat);

// The lookup the texture rule names.
glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter,
                         TextureWrap wrap = TextureWrap::repeat);

}  // namespace pipediff
