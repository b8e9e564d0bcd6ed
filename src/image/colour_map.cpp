// viridis by linear interpolation between nine of its published samples (0, 1/8, ..., 1):
// monotonic in lightness, so the order of errors survives.
#include "image/colour_map.h"

#include <algorithm>
#include <cmath>

namespace pipediff {

Rgba8 viridis(float t) {
  static const float samples[9][3] = {
      {0.267004f, 0.004874f, 0.329415f}, {0.275191f, 0.194905f, 0.496005f},
      {0.212395f, 0.359683f, 0.551710f}, {0.153364f, 0.497000f, 0.557724f},
      {0.122312f, 0.633153f, 0.530398f}, {0.288921f, 0.758394f, 0.428426f},
      {0.626579f, 0.854645f, 0.223353f}, {0.935904f, 0.891008f, 0.108717f},
      {0.993248f, 0.906157f, 0.143936f}};
  const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 8.0f;
  const int i = std::min(int(x), 7);
  const float f = x - float(i);
  Rgba8 out;
  unsigned char* channel[3] = {&out.r, &out.g, &out.b};
  for (int c = 0; c < 3; ++c) {
    const float v = samples[i][c] + f * (samples[i + 1][c] - samples[i][c]);
    *channel[c] = static_cast<unsigned char>(std::lround(v * 255.0f));
  }
  return out;
}

}  // namespace pipediff
