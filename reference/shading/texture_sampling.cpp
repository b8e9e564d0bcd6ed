// Texture lookups: the notes' nearest, GL's nearest and bilinear, repeated or clamped.
#include "shading/texture_sampling.h"

#include <algorithm>
#include <cmath>

#include "image/colour.h"

namespace pipediff {
namespace {

// Position in [0, 1) of a repeating coordinate as the notes' code takes it, or the coordinate
// held to [0, 1]; NaN maps to 0.
float wrap(float t, TextureWrap mode) {
  if (mode == TextureWrap::clamp_to_edge) return t > 0.0f ? std::min(t, 1.0f) : 0.0f;
  const float w = t - std::floor(t);
  return w >= 0.0f && w < 1.0f ? w : 0.0f;
}

// The fraction as llvmpipe takes it (lp_build_fract_safe): t - floor(t), held at the float
// just below 1 where it rounds up to 1; NaN maps to 0.
float gl_fraction(float t) {
  const float f = t - std::floor(t);
  return f >= 0.0f ? std::min(f, std::nextafter(1.0f, 0.0f)) : 0.0f;
}

// The texel GL_NEAREST takes along one axis of `size` texels. Clamped: llvmpipe truncates t
// size and holds it to [0, size - 1] (the same as floor there); NaN maps to 0.
int gl_nearest_index(float t, int size, TextureWrap mode) {
  if (mode == TextureWrap::repeat) return int(gl_fraction(t) * float(size));
  const float u = t * float(size);
  return u > 0.0f ? int(std::min(u, float(size - 1))) : 0;
}

// Texel index i along an axis of `size` texels, wrapped around or held to the edge.
int wrap_index(int i, int size, TextureWrap mode) {
  if (mode == TextureWrap::clamp_to_edge) return std::clamp(i, 0, size - 1);
  return ((i % size) + size) % size;
}

}  // namespace

glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv, TextureWrap mode) {
  const int x = std::min(int(wrap(uv.x, mode) * float(texture.width)), texture.width - 1);
  const int y =
      std::min(int((1.0f - wrap(uv.y, mode)) * float(texture.height)), texture.height - 1);
  return to_float(texture.at(x, y));
}

glm::vec3 sample_gl_nearest(const Image& texture, glm::vec2 uv, TextureWrap mode) {
  const int i = gl_nearest_index(uv.x, texture.width, mode);
  const int j = gl_nearest_index(uv.y, texture.height, mode);  // GL's rows count from the bottom
  return to_float(texture.at(i, texture.height - 1 - j));
}

glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv, TextureWrap mode) {
  const float x = wrap(uv.x, mode) * float(texture.width) - 0.5f;
  const float y = wrap(uv.y, mode) * float(texture.height) - 0.5f;  // from the bottom, as GL's t
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int i, int j) {
    i = wrap_index(i, texture.width, mode);
    j = wrap_index(j, texture.height, mode);
    return to_float(texture.at(i, texture.height - 1 - j));
  };
  const glm::vec3 lower = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 upper = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return lower * (1.0f - fy) + upper * fy;
}

glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter,
                         TextureWrap mode) {
  switch (filter) {
    case TextureFilter::notes_nearest: return sample_nearest(texture, uv, mode);
    case TextureFilter::gl_nearest: return sample_gl_nearest(texture, uv, mode);
    case TextureFilter::gl_bilinear: return sample_bilinear(texture, uv, mode);
  }
  return sample_nearest(texture, uv, mode);
}

}  // namespace pipediff
