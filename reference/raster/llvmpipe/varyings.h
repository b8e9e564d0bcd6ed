// The varyings of one triangle or line as llvmpipe interpolates them (planes.h, lines.h): a plane
// per float component. Pixels are pipediff's (rows from the top); the planes count rows from GL's
// window origin, the bottom.
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include "base/always_inline.h"
#include "raster/llvmpipe/lines.h"
#include "raster/llvmpipe/planes.h"
#include "raster/raster_vertex.h"
#include "shading/surface_shading.h"

namespace pipediff {

// The planes come from the corners in llvmpipe's order. The values at a pixel still carry the
// perspective 1/w (as one_over_w, the w plane's value), divided out by the fragment stage as
// llvmpipe does: times 1 / w.
class LlvmpipeVaryings {
 public:
  // A triangle's, from its corners as the vertex stage made them: the planes of the components in
  // `used` (bit k: the k-th of for_each_component; the depth always). The others are left flat at
  // 0. The fragment stage asks for what it shades with (shaded_components).
  LlvmpipeVaryings(const std::array<RasterVertex, 3>& corners, int height,
                   std::uint32_t used = all_components)
      : height_(height) {
    const RasterVertex *v0 = &corners[0], *v1 = &corners[1], *v2 = &corners[2];
    if (llvmpipe_swaps_01(v0->window, v1->window, v2->window)) std::swap(v0, v1);
    const LlvmpipeSetup setup(v0->window, v1->window, v2->window);
    int k = 0;
    for_each_component(
        [&](float a0, float a1, float a2) {
          if (k == 0 || (used >> k & 1u)) set(k, setup.plane(a0, a1, a2));
          ++k;
        },
        v0->v, v1->v, v2->v);
  }

  // A line's, from its ends as drawn: every component.
  LlvmpipeVaryings(const GlLine& line, const RasterVertex& v1, const RasterVertex& v2, int height)
      : height_(height) {
    int k = 0;
    for_each_component([&](float a1, float a2) { set(k++, line.plane(a1, a2)); }, v1.v, v2.v);
  }

  // At pixel (x, y) of pipediff's pixel space (rows from the top); llvmpipe counts rows of a
  // framebuffer object from GL's window origin, the bottom. Every plane at once, as llvmpipe's
  // shaders do (a flat plane gives 0): the same fused operations as AttributePlane::at, lane by
  // lane, which the compiler runs eight wide.
  PIPEDIFF_ALWAYS_INLINE Varyings at(int x, int y) const {
    const float fx = float(x), fy = float(height_ - 1 - y);
    alignas(32) std::array<float, lanes> values;
    for (int k = 0; k < lanes; ++k)
      values[k] = std::fma(dady_[k], fy, std::fma(dadx_[k], fx, a0_[k]));
    return varyings_of(values);
  }

  // The depth plane's value alone, for the depth test before anything else is interpolated.
  PIPEDIFF_ALWAYS_INLINE float inverse_depth_at(int x, int y) const {
    return AttributePlane{a0_[0], dadx_[0], dady_[0]}.at(float(x), float(height_ - 1 - y));
  }

 private:
  void set(int component, const AttributePlane& plane) {
    a0_[component] = plane.a0;
    dadx_[component] = plane.dadx;
    dady_[component] = plane.dady;
  }

  // The planes by component, padded to a whole number of eight-float vectors.
  static constexpr int lanes = (varying_components + 7) / 8 * 8;
  alignas(32) std::array<float, lanes> a0_{}, dadx_{}, dady_{};
  int height_;
};

}  // namespace pipediff
