// Surface normals (notes 5.2, 5.5): a face normal from the cross product of two edges, counter-
// clockwise corners facing the viewer; a vertex normal as the mean of its faces' normals.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pipediff {

// Unit normal of the triangle a, b, c: (b - a) x (c - a), zero for a degenerate triangle.
glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c);

// notes 5.5: one normal per position, the normalised mean of the unit normals of the faces that
// use it (degenerate faces do not vote). Positions used by no face get (0, 0, 0).
std::vector<glm::vec3> mean_vertex_normals(const std::vector<glm::vec3>& positions,
                                           const std::vector<Triangle>& triangles);

}  // namespace pipediff
