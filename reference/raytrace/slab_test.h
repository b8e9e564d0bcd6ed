// The ray/box slab test the BVH traversals share (bvh.cpp one ray at a time, ray_packet.cpp
// sixteen at a time): both must take exactly these steps so that they agree bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/vec3.hpp>

#include "raytrace/bvh.h"
#include "raytrace/ray.h"

namespace pipediff {

// A ray prepared for slab tests: 1 / d, with zero components nudged so that a ray parallel to
// a slab gives +-huge, never 0 x inf = NaN.
inline float slab_inverse(float d) {
  return 1.0f / (std::abs(d) < 1e-30f ? std::copysign(1e-30f, d) : d);
}

struct SlabRay {
  glm::vec3 origin;
  glm::vec3 inv_direction;
  explicit SlabRay(const Ray& ray) : origin(ray.origin) {
    for (int a = 0; a < 3; ++a) inv_direction[a] = slab_inverse(ray.direction[a]);
  }
};

// The exit distance is widened by 1 + 2 gamma(3) (pbrt-v4, "Robust Ray-Bounds Intersections")
// so that rounding never loses a box as thin as the flat triangle it holds.
inline constexpr float slab_exit_widening = 1.0000004f;

// The distance at which the ray enters the node's box within (t_min, t_max), or infinity.
inline float entry_distance(const BvhNode& node, const SlabRay& r, float t_min, float t_max) {
  const float tx0 = (node.bounds_min.x - r.origin.x) * r.inv_direction.x;
  const float tx1 = (node.bounds_max.x - r.origin.x) * r.inv_direction.x;
  const float ty0 = (node.bounds_min.y - r.origin.y) * r.inv_direction.y;
  const float ty1 = (node.bounds_max.y - r.origin.y) * r.inv_direction.y;
  const float tz0 = (node.bounds_min.z - r.origin.z) * r.inv_direction.z;
  const float tz1 = (node.bounds_max.z - r.origin.z) * r.inv_direction.z;
  const float near = std::max(std::max(std::min(tx0, tx1), std::min(ty0, ty1)),
                              std::max(std::min(tz0, tz1), t_min));
  const float far = std::min(std::min(std::max(tx0, tx1), std::max(ty0, ty1)), std::max(tz0, tz1)) *
                    slab_exit_widening;
  return near <= far && near < t_max ? near : std::numeric_limits<float>::infinity();
}

}  // namespace pipediff
