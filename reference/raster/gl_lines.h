// The `gl` lines rule: OpenGL's line rasterisation by the diamond-exit rule (OpenGL 2.1,
// section 3.4.1), for one-pixel lines. In pipediff's pixel space (integer coordinates at pixel
// centres) a line makes a fragment at each pixel whose diamond |x - i| + |y - j| < 1/2 it
// leaves; for an x-major line that is one pixel a column, at the row nearest the line where it
// crosses the column's centre, from the column of its first point up to but not including the
// column of its last (the last point's diamond is not left). y-major lines likewise by rows.
// Attributes are interpolated at the crossing (V: glm::vec2 pixel plus lerp(V, V, float)).
#pragma once

#include <algorithm>
#include <cmath>

#include "raster/interpolation.h"
#include "raster/pixel_rounding.h"

namespace pipediff {

template <class V, class Plot>
void draw_gl_line(V a, V b, int width, int height, Plot&& plot) {
  for (V* v : {&a, &b}) {  // 8 subpixel bits, as for triangles
    v->pixel = {float(std::nearbyint(double(v->pixel.x) * 256.0) / 256.0),
                float(std::nearbyint(double(v->pixel.y) * 256.0) / 256.0)};
  }
  const double dx = double(b.pixel.x) - a.pixel.x, dy = double(b.pixel.y) - a.pixel.y;
  if (dx == 0.0 && dy == 0.0) return;  // a point: no diamond is left
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const double major_a = x_major ? a.pixel.x : a.pixel.y, major_b = x_major ? b.pixel.x : b.pixel.y;
  const double minor_a = x_major ? a.pixel.y : a.pixel.x;
  const double span = major_b - major_a, slope = (x_major ? dy : dx) / span;
  const long long first = round_to_pixel(float(major_a)), last = round_to_pixel(float(major_b));
  const long long step = last >= first ? 1 : -1;
  const long long limit = x_major ? width : height;
  for (long long i = first; i != last; i += step) {
    if (i < 0 || i >= limit) continue;
    const double t = std::clamp((double(i) - major_a) / span, 0.0, 1.0);
    const long long j = round_to_pixel(float(minor_a + (double(i) - major_a) * slope));
    const long long x = x_major ? i : j, y = x_major ? j : i;
    if (x >= 0 && x < width && y >= 0 && y < height) plot(int(x), int(y), lerp(a, b, float(t)));
  }
}

}  // namespace pipediff
