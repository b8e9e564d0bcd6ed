// notes 4: ray/triangle intersection by the notes' matrix inverse and by Möller-Trumbore.
#include "raytrace/intersect.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace pipediff {

std::optional<Hit> intersect_notes(const Ray& ray, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                                   float t_max, float t_min) {
  const glm::vec3 e1 = p2 - p1, e2 = p3 - p1;
  const glm::mat3 m(-ray.direction, e1, e2);  // columns, as the notes write it
  // A zero determinant is the singular case: d lies in the triangle's plane or e1 x e2 = 0.
  if (glm::determinant(m) == 0.0f) return std::nullopt;
  const glm::vec3 tuv = glm::inverse(m) * (ray.origin - p1);
  const float t = tuv.x, u = tuv.y, v = tuv.z;
  // The notes' u <= 1 and v <= 1 follow from the other three; the negated form rejects NaN,
  // which a nearly singular matrix can give.
  if (!(u >= 0.0f && v >= 0.0f && u + v <= 1.0f)) return std::nullopt;
  if (!(t > t_min && t < t_max)) return std::nullopt;
  return Hit{t, u, v};
}

std::optional<Hit> intersect_moller_trumbore(const Ray& ray, glm::vec3 p1, glm::vec3 p2,
                                             glm::vec3 p3, float t_max, float t_min) {
  return intersect_moller_trumbore_edges(ray, p1, p2 - p1, p3 - p1, t_max, t_min);
}

}  // namespace pipediff
