// What the rasteriser tests share: a vertex that is only a position (and one attribute to
// watch), a record of how often each pixel was filled, and random triangles with their area
// and perimeter, the yardsticks of the coverage tests.
#pragma once

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "raster/interpolation.h"

namespace pipediff::test {

struct Point {
  glm::vec2 pixel{0.0f};
  float value = 0.0f;  // an attribute, to watch the interpolation
};

inline Point lerp(const Point& a, const Point& b, float t) {
  return {pipediff::lerp(a.pixel, b.pixel, t), pipediff::lerp(a.value, b.value, t)};
}

using Coverage = std::map<std::pair<int, int>, int>;  // (x, y) -> times filled

struct RandomTriangle {
  glm::vec2 a, b, c;
  float area() const {
    return std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2.0f;
  }
  float perimeter() const { return glm::length(b - a) + glm::length(c - b) + glm::length(a - c); }
};

inline RandomTriangle random_triangle(std::mt19937& random, float lo, float hi) {
  std::uniform_real_distribution<float> coordinate(lo, hi);
  RandomTriangle t;
  for (glm::vec2* p : {&t.a, &t.b, &t.c}) {
    p->x = coordinate(random);
    p->y = coordinate(random);
  }
  return t;
}

}  // namespace pipediff::test
