// Nearest texel lookup with repeat wrapping.
#include "shading/texture_sampling.h"

#include <algorithm>
#include <cmath>

#include "colour.h"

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

}  // namespace pipediff
