// Polygons to triangles by the convention of pipediff's export ("primitive_ids",
// "triangulation"): a fan from the first corner where the polygon is convex, ear clipping where
// it is not, so that triangle k here is triangle k there.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace gl33 {

// Corner index triples, n - 2 of them for n >= 3 corners.
std::vector<std::array<int, 3>> triangulate(const std::vector<glm::vec3>& polygon);

}  // namespace gl33
