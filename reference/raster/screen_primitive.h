// The vertex stage's output: primitives in pixel space, in scene order (the order the depth test
// sees), ready to be drawn into any band of rows; and the checks a triangle passes on its way in.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pipeline/rules.h"
#include "raster/raster_vertex.h"
#include "shading/surface_shading.h"

namespace pipediff {

struct ScreenPrimitive {
  enum class Kind : std::uint8_t { triangle, line, point };
  Kind kind = Kind::triangle;
  std::array<RasterVertex, 3> corners;  // a line uses two, a point one
  Surface surface;
  std::uint32_t id = 0;
};

using ScreenPrimitives = std::vector<ScreenPrimitive>;

// Whether the projection left the vertex somewhere (not at infinity or NaN).
bool finite_pixel(const RasterVertex& vertex);

// Whether the `faces` rule drops the triangle: counter-clockwise as the camera sees it is the
// front.
bool culled(Faces faces, const std::array<RasterVertex, 3>& corners);

// A triangle onto `out`, unless a corner is not finite or the `faces` rule drops it.
void emit_triangle(Faces faces, const std::array<RasterVertex, 3>& corners, const Surface& surface,
                   std::uint32_t primitive, ScreenPrimitives& out);

// A line onto `out`, unless an end is not finite.
void emit_line(const RasterVertex& a, const RasterVertex& b, const Surface& surface,
               std::uint32_t primitive, ScreenPrimitives& out);

}  // namespace pipediff
