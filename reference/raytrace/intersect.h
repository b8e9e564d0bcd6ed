// notes 4: ray/triangle intersection, two ways with one convention: a hit has t_min < t < t_max,
// u >= 0, v >= 0, u + v <= 1; a singular system (ray parallel to the plane, zero-area triangle)
// is no hit. t_min keeps a ray that leaves a surface from hitting that surface again.
#pragma once

#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "raytrace/ray.h"

namespace pipediff {

// Absolute, in units of t: 1e-4 of a scene a few units across, as the framed OBJ scenes are.
inline constexpr float default_t_min = 1e-4f;

enum class IntersectMethod {
  notes,            // notes 4: invert [-d e1 e2]; the readable one
  moller_trumbore,  // the same system solved by Cramer's rule with shared cross products
};

// notes 4, literally: (t, u, v) = [-d e1 e2]^-1 (s - p1).
std::optional<Hit> intersect_notes(const Ray& ray, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3,
                                   float t_max, float t_min = default_t_min);

// Möller and Trumbore (1997), on precomputed edges e1 = p2 - p1, e2 = p3 - p1. Inline: the BVH
// calls it once per candidate triangle.
inline std::optional<Hit> intersect_moller_trumbore_edges(const Ray& ray, glm::vec3 p1,
                                                          glm::vec3 e1, glm::vec3 e2, float t_max,
                                                          float t_min = default_t_min) {
  // Cramer's rule on [-d e1 e2] (t u v) = s - p1: each unknown is a triple product over det, and
  // the triple products share p = d x e2 and q = (s - p1) x e1.
  const glm::vec3 p = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, p);  // = det [-d e1 e2]
  if (det == 0.0f) return std::nullopt;
  const float inv_det = 1.0f / det;
  const glm::vec3 s = ray.origin - p1;
  const float u = glm::dot(s, p) * inv_det;
  if (!(u >= 0.0f && u <= 1.0f)) return std::nullopt;  // written so that NaN is rejected too
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(ray.direction, q) * inv_det;
  if (!(v >= 0.0f && u + v <= 1.0f)) return std::nullopt;
  const float t = glm::dot(e2, q) * inv_det;
  if (!(t > t_min && t < t_max)) return std::nullopt;
  return Hit{t, u, v};
}

std::optional<Hit> intersect_moller_trumbore(const Ray& ray, glm::vec3 p1, glm::vec3 p2,
                                             glm::vec3 p3, float t_max,
                                             float t_min = default_t_min);

}  // namespace pipediff
