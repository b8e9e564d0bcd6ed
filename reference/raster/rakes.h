// notes 3.3: a filled triangle drawn in rakes, top to bottom, left to right.
//   Sort the vertices by y to get v1, v2, v3; find v' on (v1, v3) at the height of v2,
//     v' = v1 + ((y2 - y1) / (y3 - y1)) (v3 - v1);
//   the top part's rakes run between I(x1, x', y2 - y1) and I(x1, x2, y2 - y1), one per row
//   from y1; the bottom part's between I(x', x3, y3 - y2) and I(x2, x3, y3 - y2), from y2.
// Rows are the vertices' y rounded to whole pixels, so the triangle fills rows y1 .. y3 - 1:
// the bottom vertex's row belongs to the triangle below. Each rake fills every pixel from its
// rounded left end to its rounded right end, both included, so two triangles sharing an edge
// both fill the pixels on it. Attributes (V: glm::vec2 pixel plus lerp(V, V, float)) are
// interpolated the same way along the edges and along each rake: affine in screen space.
#pragma once

#include <algorithm>
#include <utility>

#include "raster/interpolation.h"
#include "raster/pixel_rect.h"
#include "raster/pixel_rounding.h"

namespace pipediff {

namespace rakes_detail {

// One rake: row `y` between the edge points a and b, its pixels in columns [clip.x0, clip.x1).
template <class V, class Plot>
void fill_rake(const V& a, const V& b, long long y, PixelRect clip, Plot& plot) {
  const bool a_is_left = a.pixel.x <= b.pixel.x;
  const V& left = a_is_left ? a : b;
  const V& right = a_is_left ? b : a;
  const long long x_left = round_to_pixel(left.pixel.x), x_right = round_to_pixel(right.pixel.x);
  const long long pixels = x_right - x_left + 1;
  // Visit only the part of the rake inside the clip; the interpolation is indexed, not
  // accumulated, so skipping pixels changes nothing.
  const long long first = std::max(x_left, (long long)clip.x0);
  const long long last = std::min(x_right, (long long)clip.x1 - 1);
  for (long long x = first; x <= last; ++x) {
    plot(int(x), int(y), interpolation_step(left, right, pixels, x - x_left + 1));
  }
}

// The rakes between the edges (a0 -> a1) and (b0 -> b1), `steps` rows from `first_row`, of
// which only the clip's rows are visited.
template <class V, class Plot>
void fill_section(const V& a0, const V& a1, const V& b0, const V& b1, long long first_row,
                  long long steps, PixelRect clip, Plot& plot) {
  const long long i_first = std::max(1ll, 1 + clip.y0 - first_row);
  const long long i_last = std::min(steps, (long long)clip.y1 - first_row);
  for (long long i = i_first; i <= i_last; ++i) {
    fill_rake(interpolation_step(a0, a1, steps, i), interpolation_step(b0, b1, steps, i),
              first_row + i - 1, clip, plot);
  }
}

}  // namespace rakes_detail

// plot(x, y, attributes) for every pixel of the triangle inside `clip` (the image, or the tile a
// thread draws).
template <class V, class Plot>
void fill_triangle_rakes(V v1, V v2, V v3, PixelRect clip, Plot&& plot) {
  auto row = [](const V& v) { return round_to_pixel(v.pixel.y); };
  if (row(v2) < row(v1)) std::swap(v1, v2);
  if (row(v3) < row(v2)) std::swap(v2, v3);
  if (row(v2) < row(v1)) std::swap(v1, v2);
  const long long y1 = row(v1), y2 = row(v2), y3 = row(v3);
  if (y3 == y1) return;  // all three on one row: no rake has any length in y

  const V split = lerp(v1, v3, float(double(y2 - y1) / double(y3 - y1)));  // v'
  rakes_detail::fill_section(v1, split, v1, v2, y1, y2 - y1, clip, plot);
  rakes_detail::fill_section(split, v3, v2, v3, y2, y3 - y2, clip, plot);
}

}  // namespace pipediff
