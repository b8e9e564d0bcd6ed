// The `gl` coverage rule: a triangle covers the pixels whose centres lie inside it, decided by
// edge functions on vertices snapped to 1/256 pixel, with a tie rule for centres exactly on an edge
// so that two triangles sharing that edge cover each such pixel once. In pipediff's pixel space
// integer coordinates are pixel centres (see pipeline/projection.h); GL's window coordinates are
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
#include "raster/pixel_rect.h"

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

// Whether every edge function of a triangle with these snapped corners is exact in double at
// every pixel of an image up to 2^16 pixels a side: corners within 2^16 pixels of the origin, on
// the 1/256 grid, make each product at most 50 bits and each difference of two 51.
inline bool exact_in_double(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2) {
  constexpr float limit = 65536.0f;
  for (const glm::vec2& p : {p0, p1, p2}) {
    if (!(std::fabs(p.x) <= limit && std::fabs(p.y) <= limit)) return false;
  }
  return true;
}

// visit_run(y, first, last) for every run of pixel centres [first, last] in row y that the
// triangle (p0, p1, p2), in pixel space, covers inside `clip` (the image, or a tile of it), row by
// row, left to right. Either winding.
template <class VisitRun>
void for_each_covered_run(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, PixelRect clip,
                          VisitRun&& visit_run) {
  using namespace pixel_centres_detail;
  for (glm::vec2* p : {&p0, &p1, &p2}) *p = {snap_to_subpixel(p->x), snap_to_subpixel(p->y)};
  const double area = edge(p0, p1, p2.x, p2.y);
  if (area == 0.0 || !std::isfinite(area)) return;  // zero-area triangles cover nothing
  if (area < 0.0) std::swap(p1, p2);
  const double min_x = std::min({p0.x, p1.x, p2.x}), max_x = std::max({p0.x, p1.x, p2.x});
  const double min_y = std::min({p0.y, p1.y, p2.y}), max_y = std::max({p0.y, p1.y, p2.y});
  // Clamped before the conversion: a corner projected absurdly far must not overflow an int.
  const int x0 = int(std::clamp(std::ceil(min_x), double(clip.x0), double(clip.x1)));
  const int x1 = int(std::clamp(std::floor(max_x), clip.x0 - 1.0, clip.x1 - 1.0));
  const int y0 = int(std::clamp(std::ceil(min_y), double(clip.y0), double(clip.y1)));
  const int y1 = int(std::clamp(std::floor(max_y), clip.y0 - 1.0, clip.y1 - 1.0));
  const glm::vec2 from[3] = {p1, p2, p0}, to[3] = {p2, p0, p1};
  const bool ties[3] = {owns_ties(p1, p2), owns_ties(p2, p0), owns_ties(p0, p1)};
  auto inside_edge = [&](int k, int x, int y) {
    const double w = edge(from[k], to[k], x, y);
    return w > 0.0 || (w == 0.0 && ties[k]);
  };
  auto inside = [&](int x, int y) {
    return inside_edge(0, x, y) && inside_edge(1, x, y) && inside_edge(2, x, y);
  };
  if (!exact_in_double(p0, p1, p2)) {
    // Far corners: every centre of the box tested, as the test decides it in double.
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (inside(x, y)) visit_run(y, x, x);
    return;
  }
  // Exact edge functions are linear in x along a row: the centres inside one edge are a run to
  // one side of where it crosses the row, and those inside all three the runs' overlap. Each
  // edge's crossing is estimated by a division and then settled by the test itself, so the run
  // holds exactly the centres the test accepts, with no test of the centres between.
  for (int y = y0; y <= y1; ++y) {
    int first = x0, last = x1;
    for (int k = 0; k < 3 && first <= last; ++k) {
      const double dy = double(to[k].y) - from[k].y;  // the edge function falls by dy per pixel
      if (dy == 0.0) {
        if (!inside_edge(k, first, y)) first = last + 1;
        continue;
      }
      const double crossing = from[k].x + (double(to[k].x) - from[k].x) * (y - from[k].y) / dy;
      if (dy < 0.0) {  // inside from the crossing rightwards
        int x = int(std::ceil(std::clamp(crossing, double(first), last + 1.0)));
        while (x > first && inside_edge(k, x - 1, y)) --x;
        while (x <= last && !inside_edge(k, x, y)) ++x;
        first = x;
      } else {  // inside up to the crossing
        int x = int(std::floor(std::clamp(crossing, first - 1.0, double(last))));
        while (x < last && inside_edge(k, x + 1, y)) ++x;
        while (x >= first && !inside_edge(k, x, y)) --x;
        last = x;
      }
    }
    if (first <= last) visit_run(y, first, last);
  }
}

// visit(x, y) for every pixel centre the triangle covers inside `clip`, row by row, left to
// right.
template <class Visit>
void for_each_covered_pixel_centre(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, PixelRect clip,
                                   Visit&& visit) {
  for_each_covered_run(p0, p1, p2, clip, [&](int y, int first, int last) {
    for (int x = first; x <= last; ++x) visit(x, y);
  });
}

// plot(x, y, attributes) for every covered pixel inside `clip` (the image, or a tile of it).
template <class V, class Plot>
void fill_triangle_pixel_centres(V v0, V v1, V v2, PixelRect clip, Plot&& plot) {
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
  for_each_covered_pixel_centre(v0.pixel, v1.pixel, v2.pixel, clip, covered);
}

}  // namespace pipediff
