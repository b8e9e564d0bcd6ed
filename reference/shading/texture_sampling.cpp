// Nearest texel lookup with repeat wrapping.
#include "shading/texture_sampling.h"

#include <algorithm>
#include <cmath>

#include "image/colour.h"

namespace pipediff {
namespace {

// Position in [0, 1) of a repeating coordinate; NaN maps to 0.
float wrap(float t) {
  const float w = t - std::floor(t);
  return w >= 0.0f && w < 1.0f ? w : 0.0f;
}

}  // namespace

glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv) {
  const int x = std::min(int(wrap(uv.x) * float(texture.width)), texture.width - 1);
  const int y = std::min(int((1.0f - wrap(uv.y)) * float(texture.height)), texture.height - 1);
  return to_float(texture.at(x, y));
}

glm::vec3 sample_bilinear(const Image& texture, glm::vec2 uv) {
  const float x = wrap(uv.x) * float(texture.width) - 0.5f;
  const float y = (1.0f - wrap(uv.y)) * float(texture.height) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int i, int j) {  // repeat: indices wrap around the image
    i = ((i % texture.width) + texture.width) % texture.width;
    j = ((j % texture.height) + texture.height) % texture.height;
    return to_float(texture.at(i, j));
  };
  const glm::vec3 top = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 bottom = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

glm::vec3 sample_texture(const Image& texture, glm::vec2 uv, TextureFilter filter) {
  return filter == TextureFilter::gl_bilinear ? sample_bilinear(texture, uv)
                                              : sample_nearest(texture, uv);
}

}  // namespace pipediff
