// The `gl` lines rule: one-pixel lines as Mesa 22.3's llvmpipe draws them, bit for bit
// (src/gallium/drivers/llvmpipe/lp_setup_line.c, try_setup_line, without multisampling: its
// "diamond exit" lines, not the rectangular ones).
//
// llvmpipe does not walk the line. It decides in float, on the unsnapped window positions, whether
// GL's diamond-exit rule (OpenGL 2.1, section 3.4.1) draws the pixel of each end: the first end's
// pixel is drawn when the line starts inside its diamond or leaves it, the last end's when the line
// leaves its diamond before it ends (the tests on the fractions x - floor(x) - 1/2 and, in the
// corner cases, where the line crosses the pixel's edge). It then draws a parallelogram one pixel
// across the minor axis: for an x-major line the corners are the two ends moved down and up by
// 1/2 pixel, snapped to 1/256 pixel (util_iround: away from zero) with the pixel centres at
// integers. Its ends are vertical edges through the line's end points, which would cover an end's
// pixel when that end lies right (left) of its centre; where that disagrees with the diamond-exit
// decision, the end is moved along the line to the pixel's boundary (x +- 1/2 from its centre,
// y by the slope). The four edges then cover pixel centres as a triangle's do (lp_setup_tri.c's
// fill convention: a centre exactly on a left edge, or on a horizontal edge at the bottom of GL's
// window, is inside). y-major lines likewise with the axes swapped. So the pixels are, nearly,
// those of the diamond-exit rule: one a column (x-major), in the row whose centre lies within half
// a pixel of the line where it crosses the column's centre.
//
// Attributes get a plane each (linear_coef) that varies along the major axis only ("the preferred
// wide-lines formula"): for an x-major line dadx = (a1 - a2) (dx (1 + (dy/dx)^2)) / (dx^2 + dy^2),
// dady = 0, a0 = a1 - (dadx (x1 - 1/2) + dady (y1 - 1/2)), in float, unfused, from the first end
// as drawn (before any swap); the fragment shader evaluates it as for triangles
// (planes.h). Depth (the position's z) and 1/w are planes too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include <glm/vec2.hpp>

#include "raster/llvmpipe/planes.h"
#include "raster/pixel_rect.h"

namespace pipediff {

namespace gl_lines_detail {

// lp_setup_line.c's subpixel_snap: util_iround(FIXED_ONE a), which on x86-64 is
// (int)(f +- 0.5f), in float: halves away from zero.
inline std::int64_t subpixel_snap(float a) {
  const float f = 256.0f * a;
  return f >= 0.0f ? std::int64_t(f + 0.5f) : std::int64_t(f - 0.5f);
}

inline bool sign(float x) { return x >= 0.0f; }
inline float fracf(float f) { return f - std::floor(f); }

}  // namespace gl_lines_detail

// One line from v1 to v2 (GL window coordinates: y up, pixel centres at halves), in llvmpipe's
// order of float operations.
class GlLine {
 public:
  GlLine(glm::vec2 v1, glm::vec2 v2) : first_(v1) {
    using namespace gl_lines_detail;
    const float dx = v1.x - v2.x, dy = v1.y - v2.y;
    const float area = dx * dx + dy * dy;
    if (area == 0.0f) return;  // a point: nothing is drawn
    // (Far outside any framebuffer llvmpipe's fixed point would overflow; nothing is drawn.)
    for (float v : {v1.x, v1.y, v2.x, v2.y}) {
      if (!(std::fabs(v) < 1e6f)) return;
    }
    empty_ = false;
    one_over_area_ = 1.0f / area;
    dx_ = dx;
    dy_ = dy;
    float x_offset = 0.0f, y_offset = 0.0f, x_offset_end = 0.0f, y_offset_end = 0.0f;
    // Where each end lies from its pixel's centre (lp_setup_line.c ignores pixel_offset here).
    const float x1diff = v1.x - std::floor(v1.x) - 0.5f;
    const float y1diff = v1.y - std::floor(v1.y) - 0.5f;
    float x2diff = v2.x - std::floor(v2.x) - 0.5f;
    float y2diff = v2.y - std::floor(v2.y) - 0.5f;
    constexpr std::int64_t half_width = 256 / 2;  // util_iround(1) * FIXED_ONE / 2
    glm::vec2 p1 = v1, p2 = v2;
    if (std::fabs(dx) >= std::fabs(dy)) {
      const float dydx = dy / dx;
      if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
      bool draw_start, draw_end;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
        draw_start = true;
      } else if (sign(x1diff) == sign(-dx)) {
        draw_start = false;
      } else if (sign(-y1diff) != sign(dy)) {
        draw_start = true;
      } else {
        const float yintersect = fracf(v1.y) + x1diff * dydx;
        draw_start = yintersect < 1.0f && yintersect > 0.0f;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
        draw_end = false;
      } else if (sign(x2diff) != sign(-dx)) {
        draw_end = false;
      } else if (sign(-y2diff) == sign(dy)) {
        draw_end = true;
      } else {
        const float yintersect = fracf(v2.y) + x2diff * dydx;
        draw_end = yintersect < 1.0f && yintersect > 0.0f;
      }
      dx_ *= 1.0f + dydx * dydx;
      dy_ = 0.0f;
      if (dx < 0.0f) {
        std::swap(p1, p2);  // p1 the right end
        if ((x1diff <= 0.0f) != draw_start) {
          x_offset_end = -x1diff - 0.5f;
          y_offset_end = x_offset_end * dydx;
        }
        if ((x2diff > 0.0f) != draw_end) {
          x_offset = -x2diff - 0.5f;
          y_offset = x_offset * dydx;
        }
      } else {
        if ((x1diff > 0.0f) != draw_start) {
          x_offset = -x1diff + 0.5f;
          y_offset = x_offset * dydx;
        }
        if ((x2diff <= 0.0f) != draw_end) {
          x_offset_end = -x2diff + 0.5f;
          y_offset_end = x_offset_end * dydx;
        }
      }
      x_[0] = x_[3] = subpixel_snap(p1.x + x_offset - 0.5f);
      x_[1] = x_[2] = subpixel_snap(p2.x + x_offset_end - 0.5f);
      y_[0] = subpixel_snap(p1.y + y_offset - 0.5f) - half_width;
      y_[1] = subpixel_snap(p2.y + y_offset_end - 0.5f) - half_width;
      y_[2] = subpixel_snap(p2.y + y_offset_end - 0.5f) + half_width;
      y_[3] = subpixel_snap(p1.y + y_offset - 0.5f) + half_width;
    } else {
      const float dxdy = dx / dy;
      if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
      bool draw_start, draw_end;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
        draw_start = true;
      } else if (sign(-y1diff) == sign(dy)) {
        draw_start = false;
      } else if (sign(x1diff) != sign(-dx)) {
        draw_start = true;
      } else {
        const float xintersect = fracf(v1.x) + y1diff * dxdy;
        draw_start = xintersect < 1.0f && xintersect > 0.0f;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
        draw_end = false;
      } else if (sign(-y2diff) != sign(dy)) {
        draw_end = false;
      } else if (sign(x2diff) == sign(-dx)) {
        draw_end = true;
      } else {
        const float xintersect = fracf(v2.x) + y2diff * dxdy;
        draw_end = xintersect < 1.0f && xintersect >= 0.0f;  // sic: >= here
      }
      dx_ = 0.0f;
      dy_ *= 1.0f + dxdy * dxdy;
      // GL's rasteriser state has bottom_edge_rule off (the top-left rule in llvmpipe's rows).
      if (dy > 0.0f) {
        std::swap(p1, p2);  // p1 the lower end
        if ((y1diff > 0.0f) != draw_start) {
          y_offset_end = -y1diff + 0.5f;
          x_offset_end = y_offset_end * dxdy;
        }
        if ((y2diff <= 0.0f) != draw_end) {
          y_offset = -y2diff + 0.5f;
          x_offset = y_offset * dxdy;
        }
      } else {
        if ((y1diff <= 0.0f) != draw_start) {
          y_offset = -y1diff - 0.5f;
          x_offset = y_offset * dxdy;
        }
        if ((y2diff > 0.0f) != draw_end) {
          y_offset_end = -y2diff - 0.5f;
          x_offset_end = y_offset_end * dxdy;
        }
      }
      x_[0] = subpixel_snap(p1.x + x_offset - 0.5f) - half_width;
      x_[1] = subpixel_snap(p2.x + x_offset_end - 0.5f) - half_width;
      x_[2] = subpixel_snap(p2.x + x_offset_end - 0.5f) + half_width;
      x_[3] = subpixel_snap(p1.x + x_offset - 0.5f) + half_width;
      y_[0] = y_[3] = subpixel_snap(p1.y + y_offset - 0.5f);
      y_[1] = y_[2] = subpixel_snap(p2.y + y_offset_end - 0.5f);
    }
  }

  // The plane of an attribute with values a1, a2 at v1, v2 (linear_coef).
  AttributePlane plane(float a1, float a2) const {
    const float da21 = a1 - a2;
    AttributePlane p;
    p.dadx = da21 * dx_ * one_over_area_;
    p.dady = da21 * dy_ * one_over_area_;
    p.a0 = a1 - (p.dadx * (first_.x - 0.5f) + p.dady * (first_.y - 0.5f));
    return p;
  }

  // visit(x, y) for each pixel the line covers, x and y its integer indices from GL's window
  // origin (y up), inside `clip` (in those coordinates too): the parallelogram's four edges as
  // lp_setup_line.c sets them up (c = dcdx x_i - dcdy y_i, one more on the edges that own their
  // ties) and the rasteriser tests them (inside where c + dcdy y - dcdx x > 0), over its bounding
  // box.
  template <class Visit>
  void for_each_pixel(PixelRect clip, Visit&& visit) const {
    if (empty_) return;
    std::array<std::int64_t, 4> c, dcdx, dcdy;
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      dcdy[i] = x_[i] - x_[j];
      dcdx[i] = y_[i] - y_[j];
      c[i] = dcdx[i] * x_[i] - dcdy[i] * y_[i];
      if (dcdx[i] < 0 || (dcdx[i] == 0 && dcdy[i] > 0)) ++c[i];
    }
    const auto [min_x, max_x] = std::minmax_element(x_.begin(), x_.end());
    const auto [min_y, max_y] = std::minmax_element(y_.begin(), y_.end());
    const std::int64_t x0 = std::max<std::int64_t>((*min_x + 255) >> 8, clip.x0);
    const std::int64_t x1 = std::min<std::int64_t>(((*max_x + 255) >> 8) - 1, clip.x1 - 1);
    const std::int64_t y0 = std::max<std::int64_t>((*min_y + 255) >> 8, clip.y0);
    const std::int64_t y1 = std::min<std::int64_t>(((*max_y + 255) >> 8) - 1, clip.y1 - 1);
    for (std::int64_t y = y0; y <= y1; ++y) {
      for (std::int64_t x = x0; x <= x1; ++x) {
        bool inside = true;
        for (int i = 0; i < 4 && inside; ++i) {
          inside = c[i] + dcdy[i] * 256 * y - dcdx[i] * 256 * x > 0;
        }
        if (inside) visit(int(x), int(y));
      }
    }
  }

 private:
  bool empty_ = true;
  glm::vec2 first_;
  float dx_ = 0.0f, dy_ = 0.0f, one_over_area_ = 0.0f;
  std::array<std::int64_t, 4> x_{}, y_{};  // the parallelogram, 1/256 pixel, centres at integers
};

}  // namespace pipediff
