// Texture lookups: the notes' nearest, GL's nearest and bilinear, all with repeat wrapping.
#include "shading/texture_sampling.h"

#include <algorithm>
#include <cmath>

#include "image/colour.h"

namespace pipediff {
namespace {

// Position in [0, 1) of a repeating coordinate as the notes' code takes it; NaN maps to 0.
float wrap(float t) {
  const float w = t - std::floor(t);
  return w >= 0.0f && w < 1.0f ? w : 0.0f;
}

// The fraction as llvmpipe takes it (lp_build_fract_safe): t - floor(t), held at the float
// just below 1 where it rounds up to 1; NaN maps to 0.
float gl_fraction(float t) {
  const float f = t - std::floor(t);
  return f >= 0.0f ? std::min(f, std::nextafter(1.0f, 0.0f)) : 0.0f;
}

// The texel GL_NEAREST takes along one axis of `size` texels.
int gl_nearest_index(float t, int size) { return int(gl_fraction(t) * float(size)); }

}  // namespace

glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv) {
  const int x = std::min(int(wrap(uv.x) * float(texture.width)), texture.width - 1);
  const int y = std::min(int((1.0f - wrap(uv.y)) * float(texture.height)), texture.height - 1);
  return to_float(texture.at(x, y));
}

glm::vec3 sample_gl_nearest(const Image& texture, glm::vec2 uv) {
  const int i = gl_nearest_index(uv.x, texture.width);
  const int j = gl_nearest_index(uv.y, texture.height);  // GL's rows count from the bottom
  return to_float(texture.at(i, texture.height - 1 - j));
}

glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv) {
  const float x = wrap(uv.x) * float(texture.width) - 0.5f;
  const float y = wrap(uv.y) * float(texture.height) - 0.5f;  // from the bottom, as GL's t
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int i, int j) {  // repeat: indices wrap around the image
    i = ((i % texture.width) + texture.width) % texture.width;
    j = ((j % texture.height) + texture.height) % texture.height;
    return to_float(texture.at(i, texture.height - 1 - j));
  };
  const glm::vec3 lower = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 upper = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return lower * (1.0f - fy) + upper * fy;
}

glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter) {
  switch (filter) {
    case TextureFilter::notes_nearest: return sample_nearest(texture, uv);
    case TextureFilter::gl_nearest: return sample_gl_nearest(texture, uv);
    case TextureFilter::gl_bilinear: return sample_bilinear(texture, uv);
  }
  return sample_nearest(texture, uv);
}

}  // namespace pipediff
