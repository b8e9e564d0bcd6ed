// Polygons to triangles. Convex polygons become a fan around their first corner (what exporters
// expect, and exact); concave ones are cut by ear clipping in the polygon's own plane, so that
// no triangle covers a notch. Either way an n-gon gives n - 2 triangles.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace pipediff {

// The most corners a polygon may have: ear clipping costs up to the cube of the corners, and a
// face of very many corners drawn as thin triangles costs corners times pixels. The OBJ loader
// refuses larger faces (one line naming the file and line).
inline constexpr int max_face_corners = 1024;

// Index triples into `polygon` (at most max_face_corners corners), counter-clockwise about the
// polygon's own (Newell) normal.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<glm::vec3>& polygon);

}  // namespace pipediff
