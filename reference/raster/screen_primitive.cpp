// The checks a primitive passes on its way out of the vertex stage.
#include "raster/screen_primitive.h"

#include <algorithm>
#include <cmath>

namespace pipediff {

bool finite_pixel(const RasterVertex& vertex) {
  return std::isfinite(vertex.pixel.x) && std::isfinite(vertex.pixel.y);
}

bool culled(Faces faces, const std::array<RasterVertex, 3>& corners) {
  // Pixel y points down, so a front face has a negative signed area in pixel space.
  const glm::vec2 e1 = corners[1].pixel - corners[0].pixel,
                  e2 = corners[2].pixel - corners[0].pixel;
  const float pixel_area = e1.x * e2.y - e1.y * e2.x;
  return faces == Faces::cull_back && !(pixel_area < 0.0f);
}

void emit_triangle(Faces faces, const std::array<RasterVertex, 3>& corners, const Surface& surface,
                   std::uint32_t primitive, ScreenPrimitives& out) {
  if (!std::all_of(corners.begin(), corners.end(), finite_pixel) || culled(faces, corners)) return;
  out.push_back({ScreenPrimitive::Kind::triangle, corners, surface, primitive});
}

void emit_line(const RasterVertex& a, const RasterVertex& b, const Surface& surface,
               std::uint32_t primitive, ScreenPrimitives& out) {
  if (finite_pixel(a) && finite_pixel(b)) {
    out.push_back({ScreenPrimitive::Kind::line, {a, b, RasterVertex{}}, surface, primitive});
  }
}

}  // namespace pipediff
