// The BVH: binned SAH build (Wald 2007, "On fast construction of SAH-based bounding volume
// hierarchies") and nearest-first traversal with a fixed stack.
#include "raytrace/bvh.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include <glm/common.hpp>

#include "raytrace/slab_test.h"

namespace pipediff {
namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();
constexpr int depth_limit = bvh_depth_limit;
constexpr int stack_size = bvh_stack_size;

struct Box {
  glm::vec3 lo{infinity}, hi{-infinity};
  void grow(glm::vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
};

// Half the surface area: the SAH only compares ratios. An empty box counts as zero.
float half_area(const Box& b) {
  if (!(b.lo.x <= b.hi.x)) return 0.0f;
  const glm::vec3 d = b.hi - b.lo;
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

struct Split {
  int axis = -1;  // -1: no split beats a leaf
  int bin = 0;    // triangles in bins [0, bin) go left
  float cost = infinity;
};

class Builder {
 public:
  Builder(std::span<const TriangleVertices> triangles, const BvhOptions& options)
      : options_(options), bins_(std::clamp(options.bins, 2, max_bins)) {
    const std::size_t n = triangles.size();
    bounds_.resize(n);
    centroids_.resize(n);
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const glm::vec3& p : triangles[i]) bounds_[i].grow(p);
      centroids_[i] = (bounds_[i].lo + bounds_[i].hi) * 0.5f;
      order_[i] = int(i);
    }
    nodes_.reserve(std::max<std::size_t>(1, 2 * n));
    nodes_.emplace_back();
    if (n > 0) build(nodes_, max_depth_, 0, 0, std::uint32_t(n), 0);
  }

  std::vector<BvhNode> nodes_;
  std::vector<int> order_;  // leaf order -> caller's index
  int max_depth_ = 0;

 private:
  static constexpr int max_bins = 64;

  // The bin of centroid coordinate c. Clamped in float before the conversion: on extents near
  // the float range's ends (3e38 across, or 1e-44) the scale is 0 or infinite and (c - lo) *
  // scale can be NaN, which must not become an index.
  int bin_of(float c, float lo, float scale) const {
    const float t = (c - lo) * scale;
    if (!(t > 0.0f)) return 0;
    return t >= float(bins_ - 1) ? bins_ - 1 : int(t);
  }

  void build(std::vector<BvhNode>& nodes, int& max_depth, std::uint32_t node_index,
             std::uint32_t first, std::uint32_t count, int depth) {
    max_depth = std::max(max_depth, depth);
    Box box, centroid_box;
    for (std::uint32_t i = first; i < first + count; ++i) {
      box.grow(bounds_[order_[i]]);
      centroid_box.grow(centroids_[order_[i]]);
    }
    {
      BvhNode& node = nodes[node_index];
      node.bounds_min = box.lo;
      node.bounds_max = box.hi;
      node.first = first;
      node.count = count;  // a leaf until split below
    }
    if (count <= 1 || depth >= depth_limit) return;

    const Split split = find_split(first, count, box, centroid_box);
    std::uint32_t left_count = 0;
    if (split.axis >= 0) {
      const int a = split.axis;
      const float lo = centroid_box.lo[a];
      const float scale = float(bins_) / (centroid_box.hi[a] - lo);
      int* middle =
          std::partition(order_.data() + first, order_.data() + first + count,
                         [&](int t) { return bin_of(centroids_[t][a], lo, scale) < split.bin; });
      left_count = std::uint32_t(middle - (order_.data() + first));
    } else if (count > std::uint32_t(options_.max_leaf_triangles)) {
      // No SAH split pays, or every centroid coincides, yet the set is too large for one
      // leaf: halve it by centroid along the widest axis.
      const glm::vec3 extent = centroid_box.hi - centroid_box.lo;
      const int a =
          extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      int* begin = order_.data() + first;
      left_count = count / 2;
      std::nth_element(begin, begin + left_count, begin + count, [&](int x, int y) {
        return centroids_[x][a] < centroids_[y][a] ||
               (centroids_[x][a] == centroids_[y][a] && x < y);
      });
    } else {
      return;
    }
    if (left_count == 0 || left_count == count) return;  // cannot happen; stay a leaf if it does

    const std::uint32_t left = std::uint32_t(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[node_index].first = left;
    nodes[node_index].count = 0;
    // Large sets build their halves on two threads: each half partitions its own range of
    // order_ and writes its own node list, merged afterwards, so the tree is the same as a
    // one-thread build's, node for node, only numbered differently.
    if (count < options_.parallel_threshold) {
      build(nodes, max_depth, left, first, left_count, depth + 1);
      build(nodes, max_depth, left + 1, first + left_count, count - left_count, depth + 1);
      return;
    }
    std::vector<BvhNode> right_nodes(1);
    int right_depth = 0;
    std::thread right_half([&] {
      build(right_nodes, right_depth, 0, first + left_count, count - left_count, depth + 1);
    });
    build(nodes, max_depth, left, first, left_count, depth + 1);
    right_half.join();
    max_depth = std::max(max_depth, right_depth);
    // Append the right half's nodes: its root takes the slot reserved for it, node k >= 1
    // moves to base + k - 1 (sibling pairs stay side by side).
    const std::uint32_t base = std::uint32_t(nodes.size());
    auto moved = [&](std::uint32_t k) { return k == 0 ? left + 1 : base + k - 1; };
    for (std::size_t k = 0; k < right_nodes.size(); ++k) {
      BvhNode node = right_nodes[k];
      if (!node.is_leaf()) node.first = moved(node.first);
      if (k == 0) {
        nodes[left + 1] = node;
      } else {
        nodes.push_back(node);
      }
    }
  }

  // The binned SAH: cost(split) = traversal + (A_left N_left + A_right N_right) / A, in units of
  // one triangle test; a leaf costs N.
  Split find_split(std::uint32_t first, std::uint32_t count, const Box& box,
                   const Box& centroid_box) const {
    Split best;
    const float leaf_cost = float(count);
    const float area = half_area(box);
    for (int a = 0; a < 3; ++a) {
      const float lo = centroid_box.lo[a], extent = centroid_box.hi[a] - lo;
      if (!(extent > 0.0f)) continue;
      const float scale = float(bins_) / extent;
      std::array<Box, max_bins> bin_box;
      std::array<std::uint32_t, max_bins> bin_count{};
      for (std::uint32_t i = first; i < first + count; ++i) {
        const int t = order_[i];
        const int b = bin_of(centroids_[t][a], lo, scale);
        bin_box[b].grow(bounds_[t]);
        ++bin_count[b];
      }
      // right_cost[b]: area x count of bins [b, bins) together.
      std::array<float, max_bins> right_cost{};
      Box right;
      std::uint32_t right_n = 0;
      for (int b = bins_ - 1; b > 0; --b) {
        right.grow(bin_box[b]);
        right_n += bin_count[b];
        right_cost[b] = half_area(right) * float(right_n);
      }
      Box left;
      std::uint32_t left_n = 0;
      for (int b = 1; b < bins_; ++b) {
        left.grow(bin_box[b - 1]);
        left_n += bin_count[b - 1];
        if (left_n == 0 || left_n == count) continue;
        const float cost =
            options_.traversal_cost + (half_area(left) * float(left_n) + right_cost[b]) / area;
        if (cost < best.cost) best = {a, b, cost};
      }
    }
    // A flat box (area 0) gives NaN or infinite costs: split only when the set is too large.
    const bool splitting_pays = best.cost < leaf_cost;
    if (best.axis >= 0 && !splitting_pays && count <= std::uint32_t(options_.max_leaf_triangles))
      best.axis = -1;
    if (!(area > 0.0f) && count <= std::uint32_t(options_.max_leaf_triangles)) best.axis = -1;
    return best;
  }

  BvhOptions options_;
  int bins_;
  std::vector<Box> bounds_;
  std::vector<glm::vec3> centroids_;
};

template <IntersectMethod method>
inline std::optional<Hit> intersect_leaf_triangle(const Bvh& bvh, std::uint32_t i, const Ray& ray,
                                                  float t_max, float t_min) {
  if constexpr (method == IntersectMethod::notes) {
    const TriangleVertices& p = bvh.vertices[i];
    return intersect_notes(ray, p[0], p[1], p[2], t_max, t_min);
  } else {
    const TriangleEdges& e = bvh.edges[i];
    return intersect_moller_trumbore_edges(ray, e.p1, e.e1, e.e2, t_max, t_min);
  }
}

// Nearest first: of two children the nearer is visited and the farther pushed with its entry
// distance; a popped node that starts beyond the best hit so far is skipped. any = true returns
// at the first hit.
template <IntersectMethod method, bool any>
std::optional<Hit> traverse(const Bvh& bvh, const Ray& ray, float t_max, float t_min) {
  if (bvh.original_index.empty()) return std::nullopt;
  const SlabRay slab(ray);
  const BvhNode* nodes = bvh.nodes.data();
  if (entry_distance(nodes[0], slab, t_min, t_max) == infinity) return std::nullopt;

  struct Entry {
    std::uint32_t node;
    float t;
  };
  std::array<Entry, stack_size> stack;
  int top = 0;
  std::optional<Hit> best;
  float best_t = t_max;
  std::uint32_t leaf_position = 0;
  std::uint32_t current = 0;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (node.is_leaf()) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        if (const auto hit = intersect_leaf_triangle<method>(bvh, i, ray, best_t, t_min)) {
          best = hit;
          best_t = hit->t;
          leaf_position = i;
          if constexpr (any) {
            best->triangle = bvh.original_index[i];
            return best;
          }
        }
      }
    } else {
      const float t_left = entry_distance(nodes[node.first], slab, t_min, best_t);
      const float t_right = entry_distance(nodes[node.first + 1], slab, t_min, best_t);
      if (t_left != infinity || t_right != infinity) {
        const bool left_first = t_left <= t_right;
        const std::uint32_t near_node = left_first ? node.first : node.first + 1;
        const std::uint32_t far_node = left_first ? node.first + 1 : node.first;
        const float t_far = left_first ? t_right : t_left;
        if (t_far != infinity) stack[top++] = {far_node, t_far};
        current = near_node;
        continue;
      }
    }
    // Pop the next node that could still hold something nearer.
    for (;;) {
      if (top == 0) {
        if (best) best->triangle = bvh.original_index[leaf_position];
        return best;
      }
      const Entry e = stack[--top];
      if (e.t < best_t) {
        current = e.node;
        break;
      }
    }
  }
}

}  // namespace

Bvh build_bvh(std::span<const TriangleVertices> triangles, const BvhOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Builder builder(triangles, options);
  Bvh bvh;
  bvh.nodes = std::move(builder.nodes_);
  bvh.nodes.shrink_to_fit();
  bvh.original_index = std::move(builder.order_);
  bvh.edges.reserve(triangles.size());
  bvh.vertices.reserve(triangles.size());
  for (const int i : bvh.original_index) {
    const TriangleVertices& p = triangles[std::size_t(i)];
    bvh.vertices.push_back(p);
    bvh.edges.push_back({p[0], p[1] - p[0], p[2] - p[0]});
  }
  BvhStats& s = bvh.stats;
  s.nodes = int(bvh.nodes.size());
  for (const BvhNode& node : bvh.nodes)
    if (node.is_leaf()) {
      ++s.leaves;
      s.max_leaf_triangles = std::max(s.max_leaf_triangles, int(node.count));
    }
  if (triangles.empty()) s.leaves = 1;
  s.max_depth = builder.max_depth_;
  s.bytes = bvh.nodes.size() * sizeof(BvhNode) + bvh.edges.size() * sizeof(TriangleEdges) +
            bvh.vertices.size() * sizeof(TriangleVertices) +
            bvh.original_index.size() * sizeof(int);
  s.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return bvh;
}

std::optional<Hit> Bvh::closest_hit(const Ray& ray, float t_max, IntersectMethod method,
                                    float t_min) const {
  if (method == IntersectMethod::notes)
    return traverse<IntersectMethod::notes, false>(*this, ray, t_max, t_min);
  return traverse<IntersectMethod::moller_trumbore, false>(*this, ray, t_max, t_min);
}

bool Bvh::any_hit(const Ray& ray, float t_max, float t_min) const {
  return traverse<IntersectMethod::moller_trumbore, true>(*this, ray, t_max, t_min).has_value();
}

}  // namespace pipediff
