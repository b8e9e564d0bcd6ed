// Fan for convex polygons, ear clipping for concave ones.
#include "scene/triangulate.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace pipediff {
namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// The polygon projected onto the coordinate plane its normal points most along, oriented so
// that the polygon winds counter-clockwise there.
std::vector<glm::vec2> flatten(const std::vector<glm::vec3>& polygon) {
  glm::vec3 normal(0.0f);  // Newell's method: robust for non-planar and concave polygons
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec3 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    normal +=
        glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const glm::vec3 size = glm::abs(normal);
  const int drop = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const bool flip = normal[drop] < 0.0f;
  std::vector<glm::vec2> flat;
  for (const glm::vec3& p : polygon) flat.push_back({p[u], flip ? -p[v] : p[v]});
  return flat;
}

bool is_convex(const std::vector<glm::vec2>& flat) {
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const glm::vec2 a = flat[i], b = flat[(i + 1) % flat.size()], c = flat[(i + 2) % flat.size()];
    if (cross2(b - a, c - b) < 0.0f) return false;
  }
  return true;
}

bool inside_triangle(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return cross2(b - a, p - a) >= 0.0f && cross2(c - b, p - b) >= 0.0f &&
         cross2(a - c, p - c) >= 0.0f;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<glm::vec3>& polygon) {
  const int n = int(polygon.size());
  std::vector<std::array<int, 3>> triangles;
  if (n < 3) return triangles;
  const std::vector<glm::vec2> flat = flatten(polygon);
  // Ear clipping costs O(n^3) at worst: past the limit (which the OBJ loader enforces) a fan.
  if (n == 3 || n > max_face_corners || is_convex(flat)) {
    for (int i = 1; i + 1 < n; ++i) triangles.push_back({0, i, i + 1});
    return triangles;
  }

  // Ear clipping: cut off a convex corner whose triangle holds no other corner, repeatedly.
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  while (remaining.size() > 3) {
    const int m = int(remaining.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      const int ia = remaining[(i + m - 1) % m], ib = remaining[i], ic = remaining[(i + 1) % m];
      const glm::vec2 a = flat[ia], b = flat[ib], c = flat[ic];
      if (cross2(b - a, c - b) <= 0.0f) continue;  // a reflex (or straight) corner
      bool empty = true;
      for (int k : remaining) {
        if (k != ia && k != ib && k != ic && flat[k] != a && flat[k] != b && flat[k] != c &&
            inside_triangle(flat[k], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      remaining.erase(remaining.begin() + i);
      clipped = true;
    }
    if (!clipped) break;  // self-intersecting or degenerate: fan what is left
  }
  for (std::size_t i = 1; i + 1 < remaining.size(); ++i) {
    triangles.push_back({remaining[0], remaining[i], remaining[i + 1]});
  }
  return triangles;
}

}  // namespace pipediff
