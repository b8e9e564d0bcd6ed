// What the ray tests share: a soup of random small triangles scattered through a 20-unit cube,
// and a flat grid of squares.
#pragma once

#include <random>
#include <vector>

#include "raytrace/ray.h"

namespace pipediff::test {

inline std::vector<TriangleVertices> random_soup(int count, std::mt19937& rng) {
  std::uniform_real_distribution<float> centre(-10.0f, 10.0f), offset(-1.0f, 1.0f);
  std::uniform_real_distribution<float> size(0.05f, 2.0f);
  std::vector<TriangleVertices> triangles;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 c{centre(rng), centre(rng), centre(rng)};
    const float s = size(rng);
    TriangleVertices t;
    for (glm::vec3& p : t) p = c + s * glm::vec3{offset(rng), offset(rng), offset(rng)};
    triangles.push_back(t);
  }
  return triangles;
}

// n x n unit squares in z = 0, two triangles each, sharing edges and vertices: every BVH box is
// flat in z and many rays meet two triangles at the same t.
inline std::vector<TriangleVertices> flat_grid(int n) {
  std::vector<TriangleVertices> triangles;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const glm::vec3 a(x, y, 0), b(x + 1, y, 0), c(x + 1, y + 1, 0), d(x, y + 1, 0);
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  return triangles;
}

}  // namespace pipediff::test
