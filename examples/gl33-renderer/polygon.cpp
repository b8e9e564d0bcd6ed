// Convex polygons as fans, concave ones by ear clipping in the plane they face most.
#include "polygon.h"

#include <cmath>

#include <glm/vec2.hpp>

namespace gl33 {
namespace {

// The z of the cross product of two vectors of the plane: > 0 turns anticlockwise.
float turn(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// The corners in the coordinate plane that the polygon's Newell normal points most along (x
// before y before z on a tie), turned over where that normal points down its axis so that the
// polygon runs anticlockwise.
std::vector<glm::vec2> projected(const std::vector<glm::vec3>& polygon) {
  glm::vec3 newell(0.0f);
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 p = polygon[i], q = polygon[(i + 1) % n];
    newell +=
        glm::vec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
  }
  const float ax = std::abs(newell.x), ay = std::abs(newell.y), az = std::abs(newell.z);
  const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const int first = (axis + 1) % 3, second = (axis + 2) % 3;
  const bool turned = newell[axis] < 0.0f;
  std::vector<glm::vec2> out;
  out.reserve(n);
  for (const glm::vec3& p : polygon) out.emplace_back(p[first], turned ? -p[second] : p[second]);
  return out;
}

bool every_turn_anticlockwise(const std::vector<glm::vec2>& corners) {
  const std::size_t n = corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec2 a = corners[i], b = corners[(i + 1) % n], c = corners[(i + 2) % n];
    if (turn(b - a, c - b) < 0.0f) return false;
  }
  return true;
}

// Inside or on the edges of the anticlockwise triangle a, b, c.
bool in_triangle(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return turn(b - a, p - a) >= 0.0f && turn(c - b, p - b) >= 0.0f && turn(a - c, p - c) >= 0.0f;
}

void fan(const std::vector<int>& corners, std::vector<std::array<int, 3>>& out) {
  for (std::size_t i = 1; i + 1 < corners.size(); ++i)
    out.push_back({corners[0], corners[i], corners[i + 1]});
}

}  // namespace

std::vector<std::array<int, 3>> triangulate(const std::vector<glm::vec3>& polygon) {
  std::vector<std::array<int, 3>> out;
  const int n = int(polygon.size());
  if (n < 3) return out;
  std::vector<int> left(n);
  for (int i = 0; i < n; ++i) left[i] = i;
  const std::vector<glm::vec2> flat = projected(polygon);
  if (n == 3 || every_turn_anticlockwise(flat)) {
    fan(left, out);
    return out;
  }
  // Cut off the first ear (an anticlockwise corner whose triangle holds no other corner),
  // then look again from the start, until three corners are left or no ear is found.
  while (left.size() > 3) {
    const int m = int(left.size());
    int ear = -1;
    for (int i = 0; i < m && ear < 0; ++i) {
      const int ia = left[(i + m - 1) % m], ib = left[i], ic = left[(i + 1) % m];
      const glm::vec2 a = flat[ia], b = flat[ib], c = flat[ic];
      if (turn(b - a, c - b) <= 0.0f) continue;
      bool holds_another = false;
      for (int k : left) {
        const glm::vec2 p = flat[k];
        if (k == ia || k == ib || k == ic || p == a || p == b || p == c) continue;
        if (in_triangle(p, a, b, c)) {
          holds_another = true;
          break;
        }
      }
      if (!holds_another) {
        out.push_back({ia, ib, ic});
        ear = i;
      }
    }
    if (ear < 0) break;
    left.erase(left.begin() + ear);
  }
  fan(left, out);
  return out;
}

}  // namespace gl33
