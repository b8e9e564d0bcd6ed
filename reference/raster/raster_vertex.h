// A vertex in pixel space with its attributes: what the rakes (notes 3.3) and lines (3.2)
// interpolate. Pixel space as projection.h: y down, integers at pixel centres.
#pragma once

#include <glm/vec2.hpp>

#include "raster/interpolation.h"
#include "shading/surface_shading.h"

namespace pipediff {

struct RasterVertex {
  glm::vec2 pixel{0.0f};
  Varyings v;
  // The same position in GL's window coordinates (y up, pixel centres at halves), where GL's
  // rules (llvmpipe/) take it.
  glm::vec2 window{0.0f};
};

inline RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, float t) {
  return {pipediff::lerp(a.pixel, b.pixel, t), lerp(a.v, b.v, t),
          pipediff::lerp(a.window, b.window, t)};
}

}  // namespace pipediff
