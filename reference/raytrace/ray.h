// notes 4: a ray s + t d and what it hits. t is measured in units of |d| (a distance when d is a
// unit vector); (u, v) are the notes' barycentrics: the hit point is p1 + u e1 + v e2.
#pragma once

#include <array>

#include <glm/vec3.hpp>

namespace pipediff {

struct Ray {
  glm::vec3 origin{0.0f};     // s
  glm::vec3 direction{0.0f};  // d; need not be normalised
};

struct Hit {
  float t = 0.0f;
  float u = 0.0f, v = 0.0f;
  int triangle = -1;  // the caller's triangle index; -1 when the test had no index to give
};

// One world-space triangle (p1, p2, p3); e1 = p2 - p1 and e2 = p3 - p1 (notes 4).
using TriangleVertices = std::array<glm::vec3, 3>;

}  // namespace pipediff
