// notes 3.2: the line's step count, and which steps are worth visiting.
#include "raster/line.h"

namespace pipediff {

long long line_steps(glm::vec2 a, glm::vec2 b) {
  const long long dx = std::llabs(round_to_pixel(b.x - a.x));
  const long long dy = std::llabs(round_to_pixel(b.y - a.y));
  return std::max({2ll, dx, dy});
}

StepRange visible_steps(glm::vec2 a, glm::vec2 b, long long steps, PixelRect clip) {
  // Clip the parameter t in [0, 1] of a + t (b - a) against the slab of each axis (Liang-Barsky).
  double t0 = 0.0, t1 = 1.0;
  const double lo[2] = {clip.x0 - 1.0, clip.y0 - 1.0}, hi[2] = {double(clip.x1), double(clip.y1)};
  const double p0[2] = {a.x, a.y}, d[2] = {double(b.x) - a.x, double(b.y) - a.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (p0[axis] < lo[axis] || p0[axis] > hi[axis]) return {};
      continue;
    }
    double enter = (lo[axis] - p0[axis]) / d[axis], leave = (hi[axis] - p0[axis]) / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return {};
  }
  // Step i sits at t = (i - 1) / (s - 1); widen by a step each way for rounding at the border.
  const double span = double(steps - 1);
  const long long first = std::max(1ll, (long long)std::floor(t0 * span) + 1 - 1);
  const long long last = std::min(steps, (long long)std::ceil(t1 * span) + 1 + 1);
  return {first, last};
}

}  // namespace pipediff
