// Attribute interpolation as Mesa 22.3's llvmpipe does it, bit for bit, for the triangles it draws
// (those its clipper makes too: clipper.h). Where a pixel centre sits exactly on the edge
// between two texels, the texel GL_NEAREST picks depends on the last bits of the interpolated
// coordinate; so do roundings of colours. Any other order of float operations (barycentric weights
// in double, say) differs there.
//
// What llvmpipe does (src/gallium/drivers/llvmpipe):
//  - lp_setup_tri.c: the triangle's area is taken in fixed point on the snapped positions; when it
//    is negative (clockwise in llvmpipe's window space), v0 and v1 swap (provoking vertex last).
//    The setup below sees the vertices in that order.
//  - lp_state_setup.c (init_args, calc_coef4): per triangle, in float, no fused operations:
//      dxy01 = v0 - v1, dxy20 = v2 - v0, ooa = 1 / (dx01 dy20 - dy01 dx20),
//      dadx = da01 (dy20 ooa) - da20 (dy01 ooa), dady = da20 (dx01 ooa) - da01 (dx20 ooa),
//      a0 = a_0 - (dadx x0c + dady y0c) with (x0c, y0c) = v0 - 1/2 (half-pixel centres): the
//    value at the framebuffer origin, so that a pixel's integer index is where it is evaluated.
//    Perspective-correct attributes are premultiplied by the vertex's 1/w first
//    (apply_perspective_corr); position's w plane interpolates 1/w itself.
//  - lp_bld_interp.c (attribs_update_simple, interp_attrib_linear): at pixel (x, y), integers
//    counted from the framebuffer's origin, a = fmuladd(dady, y, fmuladd(dadx, x, a0)); fused
//    on CPUs with FMA, as the machines we compare on are. Then a *= 1 / w (lp_build_rcp is a
//    true division).
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>

#include <glm/vec2.hpp>

#include "base/always_inline.h"

namespace pipediff {

// Whether llvmpipe's setup swaps v0 and v1: the fixed-point area on positions snapped to 1/256
// pixel (x - 1/2, rounded to nearest even as _mm_cvtps_epi32 does) is negative.
inline bool llvmpipe_swaps_01(glm::vec2 w0, glm::vec2 w1, glm::vec2 w2) {
  auto fixed = [](float c) { return std::int64_t(std::nearbyint((c - 0.5f) * 256.0f)); };
  const std::int64_t x0 = fixed(w0.x), x1 = fixed(w1.x), x2 = fixed(w2.x);
  const std::int64_t y0 = fixed(w0.y), y1 = fixed(w1.y), y2 = fixed(w2.y);
  return (x0 - x1) * (y2 - y0) - (x2 - x0) * (y0 - y1) < 0;
}

// One attribute's plane: its value at the framebuffer origin and its steps along x and y.
struct AttributePlane {
  float a0 = 0.0f, dadx = 0.0f, dady = 0.0f;
  // The value at pixel (x, y), integer indices from the framebuffer origin (y up).
  PIPEDIFF_ALWAYS_INLINE float at(float x, float y) const {
    return std::fma(dady, y, std::fma(dadx, x, a0));
  }
};

// A triangle's setup, from its vertices in GL window coordinates (y up, pixel centres at
// halves) in llvmpipe's order.
class LlvmpipeSetup {
 public:
  LlvmpipeSetup(glm::vec2 w0, glm::vec2 w1, glm::vec2 w2)
      : x0_centre_(w0.x - 0.5f), y0_centre_(w0.y - 0.5f) {
    const float dx01 = w0.x - w1.x, dy01 = w0.y - w1.y;
    const float dx20 = w2.x - w0.x, dy20 = w2.y - w0.y;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    dx01_ooa_ = dx01 * ooa;
    dy01_ooa_ = dy01 * ooa;
    dx20_ooa_ = dx20 * ooa;
    dy20_ooa_ = dy20 * ooa;
  }

  // The plane through the attribute's values at the three vertices (calc_coef4).
  AttributePlane plane(float a0, float a1, float a2) const {
    const float da01 = a0 - a1, da20 = a2 - a0;
    AttributePlane p;
    p.dadx = da01 * dy20_ooa_ - da20 * dy01_ooa_;
    p.dady = da20 * dx01_ooa_ - da01 * dx20_ooa_;
    p.a0 = a0 - (p.dadx * x0_centre_ + p.dady * y0_centre_);
    return p;
  }

 private:
  float x0_centre_, y0_centre_;
  float dx01_ooa_ = 0.0f, dy01_ooa_ = 0.0f, dx20_ooa_ = 0.0f, dy20_ooa_ = 0.0f;
};

}  // namespace pipediff
