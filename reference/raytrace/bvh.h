// A bounding volume hierarchy over world-space triangles for the notes' ray caster (notes 4:
// "find the closest intersection"). Binned surface-area-heuristic build; 32-byte nodes whose
// children sit side by side; triangles stored in leaf order, each keeping its caller's index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "raytrace/intersect.h"
#include "raytrace/ray.h"

namespace pipediff {

// An axis-aligned box and what is under it. Inner node: first = index of the left child (the
// right child is first + 1), count = 0. Leaf: triangles [first, first + count) in leaf order.
struct BvhNode {
  glm::vec3 bounds_min{0.0f};
  std::uint32_t first = 0;
  glm::vec3 bounds_max{0.0f};
  std::uint32_t count = 0;
  bool is_leaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32, "two nodes to a 64-byte cache line");

// Traversal pushes at most one node per level, so a depth limit bounds the stack; a set still
// unsplit at the limit becomes one large leaf.
inline constexpr int bvh_depth_limit = 63;
inline constexpr int bvh_stack_size = bvh_depth_limit + 1;

// What Möller-Trumbore reads, precomputed once per triangle (36 bytes).
struct TriangleEdges {
  glm::vec3 p1, e1, e2;
};

struct BvhOptions {
  int bins = 16;                // per axis, over the centroids' bounds
  int max_leaf_triangles = 8;   // a larger set is always split
  float traversal_cost = 1.0f;  // SAH cost of visiting a node, relative to one triangle test
  // Sets at least this large build their two halves on two threads (the same tree either way).
  std::uint32_t parallel_threshold = 200000;
};

struct BvhStats {
  int nodes = 0;
  int leaves = 0;
  int max_depth = 0;  // the root is depth 0
  int max_leaf_triangles = 0;
  std::size_t bytes = 0;  // nodes, edges, vertices and indices
  double build_ms = 0.0;
};

struct Bvh {
  std::vector<BvhNode> nodes;              // nodes[0] is the root
  std::vector<TriangleEdges> edges;        // leaf order, for Möller-Trumbore
  std::vector<TriangleVertices> vertices;  // leaf order, as given, for the notes' method
  std::vector<int> original_index;         // leaf order -> the caller's triangle index
  BvhStats stats;

  // The nearest hit with t_min < t < t_max; Hit::triangle is the caller's index.
  std::optional<Hit> closest_hit(const Ray& ray, float t_max,
                                 IntersectMethod method = IntersectMethod::moller_trumbore,
                                 float t_min = default_t_min) const;
  // Whether anything lies at t_min < t < t_max: a shadow ray's question (Möller-Trumbore).
  bool any_hit(const Ray& ray, float t_max, float t_min = default_t_min) const;
};

// Empty input gives one empty leaf that nothing hits.
Bvh build_bvh(std::span<const TriangleVertices> triangles, const BvhOptions& options = {});

}  // namespace pipediff
