// Texture lookups for the CPU pipelines. Texture coordinates as in OBJ: (0, 0) is the image's
// bottom left, (1, 1) its top right; outside [0, 1] they repeat, or are held at the edge (an
// MTL's `-clamp on`: GL_CLAMP_TO_EDGE). GL's t is v itself: the GL pipelines upload an image
// bottom row first, so GL's row 0 is the image's last.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/always_inline.h"
#include "image/colour.h"
#include "image/image.h"
#include "pipeline/rules.h"

namespace pipediff {

enum class TextureWrap { repeat, clamp_to_edge };

// Inline, as shade_point: the fragment stage looks a texel up at every pixel.
namespace texture_detail {

// Position in [0, 1) of a repeating coordinate as the notes' code takes it, or the coordinate
// held to [0, 1]; NaN maps to 0.
PIPEDIFF_ALWAYS_INLINE float wrap(float t, TextureWrap mode) {
  if (mode == TextureWrap::clamp_to_edge) return t > 0.0f ? std::min(t, 1.0f) : 0.0f;
  const float w = t - std::floor(t);
  return w >= 0.0f && w < 1.0f ? w : 0.0f;
}

// The fraction as llvmpipe takes it (lp_build_fract_safe): t - floor(t), held at the float
// just below 1 where it rounds up to 1; NaN maps to 0.
PIPEDIFF_ALWAYS_INLINE float gl_fraction(float t) {
  const float f = t - std::floor(t);
  return f >= 0.0f ? std::min(f, std::nextafter(1.0f, 0.0f)) : 0.0f;
}

// The texel GL_NEAREST takes along one axis of `size` texels. Clamped: llvmpipe truncates t
// size and holds it to [0, size - 1] (the same as floor there); NaN maps to 0.
PIPEDIFF_ALWAYS_INLINE int gl_nearest_index(float t, int size, TextureWrap mode) {
  if (mode == TextureWrap::repeat) return int(gl_fraction(t) * float(size));
  const float u = t * float(size);
  return u > 0.0f ? int(std::min(u, float(size - 1))) : 0;
}

// Texel index i along an axis of `size` texels, wrapped around or held to the edge.
PIPEDIFF_ALWAYS_INLINE int wrap_index(int i, int size, TextureWrap mode) {
  if (mode == TextureWrap::clamp_to_edge) return std::clamp(i, 0, size - 1);
  return ((i % size) + size) % size;
}

}  // namespace texture_detail

// notes 3.3.1 as the course code does it: texel (floor(u W), floor((1 - v) H)), nearest.
PIPEDIFF_ALWAYS_INLINE glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv,
                                                TextureWrap mode = TextureWrap::repeat) {
  const int x =
      std::min(int(texture_detail::wrap(uv.x, mode) * float(texture.width)), texture.width - 1);
  const int y = std::min(int((1.0f - texture_detail::wrap(uv.y, mode)) * float(texture.height)),
                         texture.height - 1);
  return to_float(texture.at(x, y));
}

// GL_NEAREST with GL_REPEAT (GL 4.6 section 8.14.2: i = floor(s W) mod W), computed as llvmpipe
// does for every size: the fraction of s, held below 1, times W, truncated. The two agree but
// where s W rounds onto a texel edge; where s is just below an integer, s - floor(s) rounds to
// 1 and the last texel is taken, not the first. GL_CLAMP_TO_EDGE: floor(s W) held to [0, W - 1].
PIPEDIFF_ALWAYS_INLINE glm::vec3 sample_gl_nearest(const Image& texture, glm::vec2 uv,
                                                   TextureWrap mode = TextureWrap::repeat) {
  // GL's rows count from the bottom.
  const int i = texture_detail::gl_nearest_index(uv.x, texture.width, mode);
  const int j = texture_detail::gl_nearest_index(uv.y, texture.height, mode);
  return to_float(texture.at(i, texture.height - 1 - j));
}

// GL_LINEAR: the four texels around (s W - 1/2, t H - 1/2), weighted by distance; texel
// centres sit at half-integers, as in GL. Indices past the edge wrap around, or are held to it.
PIPEDIFF_ALWAYS_INLINE glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv,
                                                 TextureWrap mode = TextureWrap::repeat) {
  // y from the bottom, as GL's t.
  const float x = texture_detail::wrap(uv.x, mode) * float(texture.width) - 0.5f;
  const float y = texture_detail::wrap(uv.y, mode) * float(texture.height) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int i, int j) PIPEDIFF_ALWAYS_INLINE_LAMBDA {
    i = texture_detail::wrap_index(i, texture.width, mode);
    j = texture_detail::wrap_index(j, texture.height, mode);
    return to_float(texture.at(i, texture.height - 1 - j));
  };
  const glm::vec3 lower = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 upper = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return lower * (1.0f - fy) + upper * fy;
}

// The lookup the texture rule names.
PIPEDIFF_ALWAYS_INLINE glm::vec3 sample_texture(const Image& texture, glm::vec2 uv,
                                                TextureFilter filter,
                                                TextureWrap mode = TextureWrap::repeat) {
  switch (filter) {
    case TextureFilter::notes_nearest: return sample_nearest(texture, uv, mode);
    case TextureFilter::gl_nearest: return sample_gl_nearest(texture, uv, mode);
    case TextureFilter::gl_bilinear: return sample_bilinear(texture, uv, mode);
  }
  return sample_nearest(texture, uv, mode);
}

}  // namespace pipediff
