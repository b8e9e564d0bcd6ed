// The `gl` coverage rule: a triangle covers the pixels whose centres lie inside it, decided by
// edge functions on vertices snapped to 1/256 pixel, with a tie rule for centres exactly on an edge
// so that two triangles sharing that edge cover each such pixel once. In pipediff's pixel space
// integer coordinates are pixel centres (see raster/projection.h); GL's window coordinates are
// these plus one half, with y up. Attributes (V: glm::vec2 pixel plus lerp(V, V, float)) are
// interpolated with the screen-space barycentric weights: affine, as the notes' rakes. (cpu-raster
// interpolates as llvmpipe does instead under `transform=matrix`: planes.h.)
//
// Tie rule: GL leaves it to the implementation. llvmpipe applies the top-left rule with rows
// counted from GL's window origin, the bottom; found by experiment (GlPipelines.NearFacesAnd
// ColourRules...: triangles with edges exactly through centres). As the picture shows it, a
// centre on an edge counts when the edge is a left edge or a horizontal edge along the
// triangle's bottom.
#pragma once

#include <algorithm>
#include <cmath>

#include "raster/interpolation.h"

namespace pipediff {

namespace pixel_centres_detail {

// Twice the signed area of (a, b, p), in y-down pixel space.
inline double edge(glm::vec2 a, glm::vec2 b, double px, double py) {
  return (double(b.x) - a.x) * (py - a.y) - (double(b.y) - a.y) * (px - a.x);
}

// Whether a centre exactly on the edge a -> b belongs to the triangle, for edges oriented so
// that the inside has edge() > 0.
inline bool owns_ties(glm::vec2 a, glm::vec2 b) {
  const double dx = double(b.x) - a.x, dy = double(b.y) - a.y;
  // With the interior on the positive side, a left edge (interior to its right on screen) runs
  // up the screen (dy < 0), and a bottom edge (interior above it) runs towards -x.
  return dy < 0.0 || (dy == 0.0 && dx < 0.0);
}

}  // namespace pixel_centres_detail

// GL_SUBPIXEL_BITS is 8 on llvmpipe: positions snap to 1/256 pixel, halves to even. Then every
// edge function below is exact in double precision (products stay far under 2^53), so the tie
// rule decides exactly the centres that lie on an edge.
inline float snap_to_subpixel(float v) { return float(std::nearbyint(double(v) * 256.0) / 256.0); }

// A position in GL's window coordinates (y up, centres at halves) snapped as llvmpipe snaps it,
// (p - 1/2) 256 rounded in GL's frame, then turned into pixel space (y down) exactly. Flipping
// first, H - y in float, can round away the last bits of y that decide a half.
inline glm::vec2 snapped_pixel_of_window(glm::vec2 window, int height) {
  const double x = std::nearbyint(double(window.x - 0.5f) * 256.0);
  const double y = std::nearbyint(double(window.y - 0.5f) * 256.0);
  return {float(x / 256.0), float((double(height - 1) * 256.0 - y) / 256.0)};
}

// Whether llvmpipe's setup takes the triangle with these GL window corners as a front face
// (counter-clockwise, y up): by the sign of its area in snapped fixed point (lp_setup_tri.c,
// triangle_ccw and triangle_cw), not in float. A sliver can turn over in the snap; one of area 0
// is drawn as neither.
inline bool llvmpipe_front_facing(glm::vec2 w0, glm::vec2 w1, glm::vec2 w2, int height) {
  const glm::vec2 p0 = snapped_pixel_of_window(w0, height),
                  p1 = snapped_pixel_of_window(w1, height),
                  p2 = snapped_pixel_of_window(w2, height);
  // Pixel space has y down: counter-clockwise in GL's window is a negative area here. Exact in
  // double: the corners are multiples of 1/256.
  return pixel_centres_detail::edge(p0, p1, p2.x, p2.y) < 0.0;
}

// visit(x, y) for every pixel centre the triangle (p0, p1, p2), in pixel space, covers inside a
// width x height image, in rows [row_begin, row_end) only (the default: all). Either winding.
template <class Visit>
void for_each_covered_pixel_centre(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, int width, int height,
                                   Visit&& visit, int row_begin = 0, int row_end = -1) {
  if (row_end < 0) row_end = height;
  using namespace pixel_centres_detail;
  for (glm::vec2* p : {&p0, &p1, &p2}) *p = {snap_to_subpixel(p->x), snap_to_subpixel(p->y)};
  const double area = edge(p0, p1, p2.x, p2.y);
  if (area == 0.0 || !std::isfinite(area)) return;  // zero-area triangles cover nothing
  if (area < 0.0) std::swap(p1, p2);
  const double min_x = std::min({p0.x, p1.x, p2.x}), max_x = std::max({p0.x, p1.x, p2.x});
  const double min_y = std::min({p0.y, p1.y, p2.y}), max_y = std::max({p0.y, p1.y, p2.y});
  // Clamped before the conversion: a corner projected absurdly far must not overflow an int.
  const int x0 = int(std::clamp(std::ceil(min_x), 0.0, double(width)));
  const int x1 = int(std::clamp(std::floor(max_x), -1.0, width - 1.0));
  const int y0 = int(std::clamp(std::ceil(min_y), double(row_begin), double(row_end)));
  const int y1 = int(std::clamp(std::floor(max_y), row_begin - 1.0, row_end - 1.0));
  const bool ties[3] = {owns_ties(p1, p2), owns_ties(p2, p0), owns_ties(p0, p1)};
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double w[3] = {edge(p1, p2, x, y), edge(p2, p0, x, y), edge(p0, p1, x, y)};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = w[k] > 0.0 || (w[k] == 0.0 && ties[k]);
      if (inside) visit(x, y);
    }
  }
}

// plot(x, y, attributes) for every covered pixel inside a width x height image, in rows
// [row_begin, row_end) only (the default: all).
template <class V, class Plot>
void fill_triangle_pixel_centres(V v0, V v1, V v2, int width, int height, Plot&& plot,
                                 int row_begin = 0, int row_end = -1) {
  using namespace pixel_centres_detail;
  glm::vec2 raw[3] = {v0.pixel, v1.pixel, v2.pixel};  // before snapping
  for (V* v : {&v0, &v1, &v2}) {
    v->pixel = {snap_to_subpixel(v->pixel.x), snap_to_subpixel(v->pixel.y)};
  }
  double area = edge(v0.pixel, v1.pixel, v2.pixel.x, v2.pixel.y);
  if (area == 0.0 || !std::isfinite(area)) return;  // zero-area triangles cover nothing
  if (area < 0.0) {
    std::swap(v1, v2);
    std::swap(raw[1], raw[2]);
    area = -area;
  }
  // A sliver whose float corners wind the other way than its snapped ones keeps snapped weights.
  const double raw_area = edge(raw[0], raw[1], raw[2].x, raw[2].y);
  const bool raw_weights = raw_area > 0.0 && std::isfinite(raw_area);
  auto covered = [&](int x, int y) {
    // Barycentric weights from the unsnapped corners, as llvmpipe sets up its attribute
    // planes from the float positions: snapping decides coverage only.
    const float b1 = raw_weights ? float(edge(raw[2], raw[0], x, y) / raw_area)
                                 : float(edge(v2.pixel, v0.pixel, x, y) / area);
    const float b2 = raw_weights ? float(edge(raw[0], raw[1], x, y) / raw_area)
                                 : float(edge(v0.pixel, v1.pixel, x, y) / area);
    const V first = b2 < 1.0f ? lerp(v0, v1, b1 / (1.0f - b2)) : v0;
    plot(x, y, lerp(first, v2, b2));
  };
  for_each_covered_pixel_centre(v0.pixel, v1.pixel, v2.pixel, width, height, covered, row_begin,
                                row_end);
}

}  // namespace pipediff
