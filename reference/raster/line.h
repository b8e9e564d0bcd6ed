// notes 3.2: a line from a to b drawn by two interpolations, x and y, in
//   s = max(2, |x2 - x1|, |y2 - y1|)
// steps, filling the pixel nearest each step. The differences are rounded to whole pixels
// first so that s is an integer. Attributes travel with the position (V: glm::vec2 pixel plus
// whatever lerp(V, V, float) interpolates).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec2.hpp>

#include "raster/interpolation.h"
#include "raster/pixel_rect.h"
#include "raster/pixel_rounding.h"

namespace pipediff {

// The step count s of notes 3.2.
long long line_steps(glm::vec2 a, glm::vec2 b);

// The range of steps [first, last] (1-based) whose points lie within a pixel of `clip`, so that a
// line reaching far off screen, or across many tiles, costs only the steps that can land in
// `clip`. Empty when first > last.
struct StepRange {
  long long first = 1;
  long long last = 0;
};
StepRange visible_steps(glm::vec2 a, glm::vec2 b, long long steps, PixelRect clip);

// plot(x, y, attributes) for each step's pixel inside `clip` (the image, or part of it), in step
// order.
template <class V, class Plot>
void draw_line(const V& a, const V& b, PixelRect clip, Plot&& plot) {
  const long long s = line_steps(a.pixel, b.pixel);
  const StepRange range = visible_steps(a.pixel, b.pixel, s, clip);
  for (long long i = range.first; i <= range.last; ++i) {
    const V v = interpolation_step(a, b, s, i);
    const long long x = round_to_pixel(v.pixel.x), y = round_to_pixel(v.pixel.y);
    if (clip.contains(x, y)) plot(int(x), int(y), v);
  }
}

}  // namespace pipediff
