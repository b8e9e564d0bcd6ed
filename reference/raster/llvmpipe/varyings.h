// The varyings of one triangle or line as llvmpipe interpolates them (planes.h, lines.h): a plane
// per float component. Pixels are pipediff's (rows from the top); the planes count rows from GL's
// window origin, the bottom.
#pragma once

#include <array>
#include <utility>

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
  // A triangle's, from its corners as the vertex stage made them.
  LlvmpipeVaryings(const std::array<RasterVertex, 3>& corners, int height) : height_(height) {
    const RasterVertex *v0 = &corners[0], *v1 = &corners[1], *v2 = &corners[2];
    if (llvmpipe_swaps_01(v0->window, v1->window, v2->window)) std::swap(v0, v1);
    const LlvmpipeSetup setup(v0->window, v1->window, v2->window);
    int k = 0;
    for_each_component(
        [&](float a0, float a1, float a2) { planes_[k++] = setup.plane(a0, a1, a2); }, v0->v, v1->v,
        v2->v);
  }

  // A line's, from its ends as drawn.
  LlvmpipeVaryings(const GlLine& line, const RasterVertex& v1, const RasterVertex& v2, int height)
      : height_(height) {
    int k = 0;
    for_each_component([&](float a1, float a2) { planes_[k++] = line.plane(a1, a2); }, v1.v, v2.v);
  }

  // At pixel (x, y) of pipediff's pixel space (rows from the top); llvmpipe counts rows of a
  // framebuffer object from GL's window origin, the bottom.
  Varyings at(int x, int y) const {
    const float fx = float(x), fy = float(height_ - 1 - y);
    Varyings out;
    int k = 0;
    for_each_component([&](float& c) { c = planes_[k++].at(fx, fy); }, out);
    return out;
  }

 private:
  std::array<AttributePlane, varying_components> planes_;
  int height_;
};

}  // namespace pipediff
