// Packet traversal: the scalar traversal of bvh.cpp run for 16 rays at once with AVX2 (two
// 8-lane halves), each ray keeping its own best t, and an active mask saying which rays are in
// the node at hand. Without AVX2 each ray is traced alone, which gives the same answers.
//
// Why the answers are exactly closest_hit's: a ray's result depends on the order in which it
// meets the triangles (the first of two equal t wins; a box is skipped once a hit is nearer).
// So every ray here takes the very steps of its own scalar traversal: the same slab test
// (slab_test.h) and triangle test (Möller-Trumbore or the notes' inverse) lane by lane, operation
// for operation (no FMA: AVX2 alone is enabled and the project builds with -ffp-contract=off),
// the same t_max, and the same child order. Where both children are hit, the packet visits them
// in the order most of its rays want; a ray that wants the other order leaves the packet there.
// The rays that left start again from the root as a packet of their own, which most of them
// then agree on, and a last one left over is traced alone.
#include "raytrace/ray_packet.h"

#include <bit>
#include <cstdint>
#include <limits>

#include "raytrace/slab_test.h"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define PIPEDIFF_PACKETS_AVX2 1
#endif

namespace pipediff {

PacketStats& packet_stats() {
  thread_local PacketStats stats;
  return stats;
}

namespace {

PacketHits closest_hits_alone(const Bvh& bvh, const RayPacket& packet, std::uint32_t lanes,
                              float t_max, IntersectMethod method, float t_min, PacketHits hits) {
  for (; lanes; lanes &= lanes - 1) {
    const int k = std::countr_zero(lanes);
    hits[k] = bvh.closest_hit(packet.ray(k), t_max, method, t_min);
  }
  return hits;
}

#ifdef PIPEDIFF_PACKETS_AVX2
// Everything from here to the pop is compiled for AVX2 (called only where the CPU has it): GCC
// by its target pragma, clang by applying the target attribute to each function.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

constexpr int halves = RayPacket::size / 8;

// The scalar code's std::min(a, b) is b < a ? b : a and std::max(a, b) is a < b ? b : a;
// _mm256_min_ps(x, y) is x < y ? x : y, so swapping the operands gives the same value even for
// NaN and signed zeros.
inline __m256 scalar_min(__m256 a, __m256 b) { return _mm256_min_ps(b, a); }
inline __m256 scalar_max(__m256 a, __m256 b) { return _mm256_max_ps(b, a); }

struct Vec3x8 {
  __m256 x, y, z;
};
inline Vec3x8 cross(const Vec3x8& a, const Vec3x8& b) {  // glm::cross, term for term
  return {_mm256_sub_ps(_mm256_mul_ps(a.y, b.z), _mm256_mul_ps(b.y, a.z)),
          _mm256_sub_ps(_mm256_mul_ps(a.z, b.x), _mm256_mul_ps(b.z, a.x)),
          _mm256_sub_ps(_mm256_mul_ps(a.x, b.y), _mm256_mul_ps(b.x, a.y))};
}
inline __m256 dot(const Vec3x8& a, const Vec3x8& b) {  // glm::dot: (x + y) + z
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a.x, b.x), _mm256_mul_ps(a.y, b.y)),
                       _mm256_mul_ps(a.z, b.z));
}
inline Vec3x8 broadcast(glm::vec3 v) {
  return {_mm256_set1_ps(v.x), _mm256_set1_ps(v.y), _mm256_set1_ps(v.z)};
}
inline Vec3x8 minus(const Vec3x8& a, const Vec3x8& b) {
  return {_mm256_sub_ps(a.x, b.x), _mm256_sub_ps(a.y, b.y), _mm256_sub_ps(a.z, b.z)};
}
inline __m256 negate(__m256 a) { return _mm256_xor_ps(a, _mm256_set1_ps(-0.0f)); }  // exact
inline std::uint32_t bits(__m256 mask) { return std::uint32_t(_mm256_movemask_ps(mask)); }

// One triangle against eight rays: each lane's (t, u, v) and whether it passes the scalar
// test's checks but the last, t < the ray's best t, which the traversal adds.
struct LaneHits {
  __m256 t, u, v, ok;
};

// intersect_moller_trumbore_edges, lane by lane.
inline LaneHits moller_trumbore_x8(const Vec3x8& origin, const Vec3x8& d,
                                   const TriangleEdges& edges, __m256 t_min) {
  const Vec3x8 e1 = broadcast(edges.e1), e2 = broadcast(edges.e2);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const Vec3x8 p = cross(d, e2);
  const __m256 det = dot(e1, p);
  const __m256 inv_det = _mm256_div_ps(one, det);
  const Vec3x8 s = minus(origin, broadcast(edges.p1));
  const __m256 u = _mm256_mul_ps(dot(s, p), inv_det);
  const Vec3x8 q = cross(s, e1);
  const __m256 v = _mm256_mul_ps(dot(d, q), inv_det);
  const __m256 t = _mm256_mul_ps(dot(e2, q), inv_det);
  // The scalar code's tests, ordered comparisons so that NaN fails them as it does there.
  __m256 ok = _mm256_cmp_ps(det, zero, _CMP_NEQ_OQ);
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(u, one, _CMP_LE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(v, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(_mm256_add_ps(u, v), one, _CMP_LE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(t, t_min, _CMP_GT_OQ));
  return {t, u, v, ok};
}

// intersect_notes, lane by lane: glm's determinant, inverse and matrix times vector for the
// columns m0 = -d, m1 = e1, m2 = e2, term for term as glm/detail/func_matrix.inl and
// type_mat3x3.inl write them. bvh.edges hold the very differences intersect_notes takes.
inline LaneHits notes_x8(const Vec3x8& origin, const Vec3x8& d, const TriangleEdges& edges,
                         __m256 t_min) {
  const Vec3x8 m0 = {negate(d.x), negate(d.y), negate(d.z)};
  const Vec3x8 m1 = broadcast(edges.e1), m2 = broadcast(edges.e2);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  // a * b - c * e
  auto minor = [](__m256 a, __m256 b, __m256 c, __m256 e) {
    return _mm256_sub_ps(_mm256_mul_ps(a, b), _mm256_mul_ps(c, e));
  };
  const __m256 c00 = minor(m1.y, m2.z, m2.y, m1.z);
  const __m256 c01 = minor(m0.y, m2.z, m2.y, m0.z);
  const __m256 c02 = minor(m0.y, m1.z, m1.y, m0.z);
  const __m256 det = _mm256_add_ps(
      _mm256_sub_ps(_mm256_mul_ps(m0.x, c00), _mm256_mul_ps(m1.x, c01)), _mm256_mul_ps(m2.x, c02));
  const __m256 k = _mm256_div_ps(one, det);
  // inverse[column][row]; -(x) * k is -(x * k) exactly.
  const __m256 i00 = _mm256_mul_ps(c00, k);
  const __m256 i10 = negate(_mm256_mul_ps(minor(m1.x, m2.z, m2.x, m1.z), k));
  const __m256 i20 = _mm256_mul_ps(minor(m1.x, m2.y, m2.x, m1.y), k);
  const __m256 i01 = negate(_mm256_mul_ps(c01, k));
  const __m256 i11 = _mm256_mul_ps(minor(m0.x, m2.z, m2.x, m0.z), k);
  const __m256 i21 = negate(_mm256_mul_ps(minor(m0.x, m2.y, m2.x, m0.y), k));
  const __m256 i02 = _mm256_mul_ps(c02, k);
  const __m256 i12 = negate(_mm256_mul_ps(minor(m0.x, m1.z, m1.x, m0.z), k));
  const __m256 i22 = _mm256_mul_ps(minor(m0.x, m1.y, m1.x, m0.y), k);
  const Vec3x8 w = minus(origin, broadcast(edges.p1));
  auto row = [&w](__m256 a, __m256 b, __m256 c) {  // (a w.x + b w.y) + c w.z
    return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a, w.x), _mm256_mul_ps(b, w.y)),
                         _mm256_mul_ps(c, w.z));
  };
  const __m256 t = row(i00, i10, i20), u = row(i01, i11, i21), v = row(i02, i12, i22);
  // The scalar code's tests: det == 0 rejects (unordered !=, as !(det == 0)); then ordered
  // comparisons, so that NaN fails them as it does there.
  __m256 ok = _mm256_cmp_ps(det, zero, _CMP_NEQ_UQ);
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(v, zero, _CMP_GE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(_mm256_add_ps(u, v), one, _CMP_LE_OQ));
  ok = _mm256_and_ps(ok, _mm256_cmp_ps(t, t_min, _CMP_GT_OQ));
  return {t, u, v, ok};
}

template <IntersectMethod method>
class PacketTraversal {
 public:
  PacketTraversal(const Bvh& bvh, const RayPacket& packet, float t_max, float t_min)
      : bvh_(bvh), t_min_(_mm256_set1_ps(t_min)) {
    alignas(32) float inverse[3][RayPacket::size];
    for (int k = 0; k < RayPacket::size; ++k) {
      inverse[0][k] = slab_inverse(packet.direction_x[k]);
      inverse[1][k] = slab_inverse(packet.direction_y[k]);
      inverse[2][k] = slab_inverse(packet.direction_z[k]);
    }
    for (int h = 0; h < halves; ++h) {
      origin_[h] = {_mm256_load_ps(&packet.origin_x[8 * h]),
                    _mm256_load_ps(&packet.origin_y[8 * h]),
                    _mm256_load_ps(&packet.origin_z[8 * h])};
      direction_[h] = {_mm256_load_ps(&packet.direction_x[8 * h]),
                       _mm256_load_ps(&packet.direction_y[8 * h]),
                       _mm256_load_ps(&packet.direction_z[8 * h])};
      inverse_[h] = {_mm256_load_ps(&inverse[0][8 * h]), _mm256_load_ps(&inverse[1][8 * h]),
                     _mm256_load_ps(&inverse[2][8 * h])};
      best_t_[h] = _mm256_set1_ps(t_max);
      best_u_[h] = best_v_[h] = _mm256_setzero_ps();
      best_leaf_[h] = _mm256_set1_epi32(-1);
    }
  }

  // Lanes in `lanes` that leave the packet are added to `alone`; the rest get their hits.
  void run(std::uint32_t lanes, std::uint32_t& alone, PacketHits& hits) {
    const BvhNode* nodes = bvh_.nodes.data();
    __m256 near_root[halves];
    std::uint32_t active = box_test(nodes[0], lanes, near_root);
    struct Entry {
      std::uint32_t node;
      std::uint32_t lanes;  // the rays that entered its box when it was pushed
    };
    Entry stack[bvh_stack_size];
    int top = 0;
    std::uint32_t current = 0;
    while (active) {
      const BvhNode& node = nodes[current];
      if (node.is_leaf()) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) intersect(i, active);
      } else {
        __m256 near_left[halves], near_right[halves];
        std::uint32_t left = box_test(nodes[node.first], active, near_left);
        std::uint32_t right = box_test(nodes[node.first + 1], active, near_right);
        if (left | right) {
          // A ray in both boxes goes first into the one it enters first, left on a tie.
          const std::uint32_t both = left & right;
          std::uint32_t wants_left = 0;
          for (int h = 0; h < halves; ++h)
            wants_left |= bits(_mm256_cmp_ps(near_left[h], near_right[h], _CMP_LE_OQ)) << 8 * h;
          wants_left &= both;
          const std::uint32_t wants_right = both & ~wants_left;
          const int votes = std::popcount(wants_left) - std::popcount(wants_right);
          const bool left_first = votes > 0 || (votes == 0 && left != 0);
          const std::uint32_t leaving = left_first ? wants_right : wants_left;
          alone |= leaving;
          left &= ~leaving, right &= ~leaving;
          const std::uint32_t near_lanes = left_first ? left : right;
          const std::uint32_t far_lanes = left_first ? right : left;
          if (far_lanes) stack[top++] = {left_first ? node.first + 1 : node.first, far_lanes};
          if (near_lanes) {
            current = left_first ? node.first : node.first + 1;
            active = near_lanes;
            continue;
          }
        }
      }
      // Pop the next node some ray still needs: entered when pushed, still nearer than its
      // best hit (the scalar code's check at the pop; the box test repeats its arithmetic).
      active = 0;
      while (top > 0 && !active) {
        const Entry e = stack[--top];
        __m256 near[halves];
        active = box_test(nodes[e.node], e.lanes & ~alone, near);
        current = e.node;
      }
    }
    alignas(32) float t[RayPacket::size], u[RayPacket::size], v[RayPacket::size];
    alignas(32) std::int32_t leaf[RayPacket::size];
    for (int h = 0; h < halves; ++h) {
      _mm256_store_ps(&t[8 * h], best_t_[h]);
      _mm256_store_ps(&u[8 * h], best_u_[h]);
      _mm256_store_ps(&v[8 * h], best_v_[h]);
      _mm256_store_si256(reinterpret_cast<__m256i*>(&leaf[8 * h]), best_leaf_[h]);
    }
    for (std::uint32_t m = lanes & ~alone; m; m &= m - 1) {
      const int k = std::countr_zero(m);
      if (leaf[k] >= 0) hits[k] = Hit{t[k], u[k], v[k], bvh_.original_index[leaf[k]]};
    }
  }

  // Any hit (Möller-Trumbore): the lanes in `lanes` with a triangle at t_min < t < t_max.
  // A ray's answer is whether some triangle in a leaf whose boxes all let it in is hit, and
  // t_max never shrinks, so the order of the visits cannot change it: both children take
  // every ray that enters them, and none leaves the packet.
  std::uint32_t run_any(std::uint32_t lanes) {
    const BvhNode* nodes = bvh_.nodes.data();
    __m256 near[halves];
    std::uint32_t active = box_test(nodes[0], lanes, near), blocked = 0;
    struct Entry {
      std::uint32_t node;
      std::uint32_t lanes;  // the rays that entered its box
    };
    Entry stack[bvh_stack_size];
    int top = 0;
    std::uint32_t current = 0;
    while (active) {
      const BvhNode& node = nodes[current];
      if (node.is_leaf()) {
        for (std::uint32_t i = node.first; i < node.first + node.count && active; ++i) {
          blocked |= blockers(i, active);
          active &= ~blocked;
        }
      } else {
        const std::uint32_t left = box_test(nodes[node.first], active, near);
        const std::uint32_t right = box_test(nodes[node.first + 1], active, near);
        if (left | right) {
          // Into the child more rays entered; the other waits with its own rays.
          const bool left_first = std::popcount(left) >= std::popcount(right);
          const std::uint32_t far_lanes = left_first ? right : left;
          if (far_lanes) stack[top++] = {left_first ? node.first + 1 : node.first, far_lanes};
          current = left_first ? node.first : node.first + 1;
          active = left_first ? left : right;
          continue;
        }
      }
      active = 0;
      while (top > 0 && !active) {
        const Entry e = stack[--top];
        active = e.lanes & ~blocked;
        current = e.node;
      }
    }
    return blocked;
  }

 private:
  // entry_distance for every lane in `lanes`: the lanes that enter the box nearer than their
  // best hit, and the entry distances.
  std::uint32_t box_test(const BvhNode& n, std::uint32_t lanes, __m256 near[halves]) const {
    std::uint32_t hit = 0;
    for (int h = 0; h < halves; ++h) {
      if (!(lanes >> 8 * h & 0xff)) {
        near[h] = _mm256_setzero_ps();
        continue;
      }
      const Vec3x8 &o = origin_[h], &inv = inverse_[h];
      const __m256 tx0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_min.x), o.x), inv.x);
      const __m256 tx1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_max.x), o.x), inv.x);
      const __m256 ty0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_min.y), o.y), inv.y);
      const __m256 ty1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_max.y), o.y), inv.y);
      const __m256 tz0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_min.z), o.z), inv.z);
      const __m256 tz1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(n.bounds_max.z), o.z), inv.z);
      near[h] = scalar_max(scalar_max(scalar_min(tx0, tx1), scalar_min(ty0, ty1)),
                           scalar_max(scalar_min(tz0, tz1), t_min_));
      const __m256 far = _mm256_mul_ps(
          scalar_min(scalar_min(scalar_max(tx0, tx1), scalar_max(ty0, ty1)), scalar_max(tz0, tz1)),
          _mm256_set1_ps(slab_exit_widening));
      const __m256 enters = _mm256_and_ps(_mm256_cmp_ps(near[h], far, _CMP_LE_OQ),
                                          _mm256_cmp_ps(near[h], best_t_[h], _CMP_LT_OQ));
      hit |= bits(enters) << 8 * h;
    }
    return hit & lanes;
  }

  // The lanes in `lanes` that leaf triangle i blocks: hit nearer than their (fixed) t_max.
  std::uint32_t blockers(std::uint32_t i, std::uint32_t lanes) const {
    std::uint32_t hit = 0;
    for (int h = 0; h < halves; ++h) {
      if (!(lanes >> 8 * h & 0xff)) continue;
      const LaneHits l = moller_trumbore_x8(origin_[h], direction_[h], bvh_.edges[i], t_min_);
      hit |= bits(_mm256_and_ps(l.ok, _mm256_cmp_ps(l.t, best_t_[h], _CMP_LT_OQ))) << 8 * h;
    }
    return hit & lanes;
  }

  // The scalar triangle test for leaf triangle i and every lane in `lanes`, each against its
  // own best t; a hit replaces the lane's best.
  void intersect(std::uint32_t i, std::uint32_t lanes) {
    const TriangleEdges& edges = bvh_.edges[i];
    for (int h = 0; h < halves; ++h) {
      const std::uint32_t half_lanes = lanes >> 8 * h & 0xff;
      if (!half_lanes) continue;
      const LaneHits hit = method == IntersectMethod::notes
                               ? notes_x8(origin_[h], direction_[h], edges, t_min_)
                               : moller_trumbore_x8(origin_[h], direction_[h], edges, t_min_);
      const std::uint32_t accept =
          bits(_mm256_and_ps(hit.ok, _mm256_cmp_ps(hit.t, best_t_[h], _CMP_LT_OQ))) & half_lanes;
      if (!accept) continue;
      const __m256 mask = _mm256_castsi256_ps(_mm256_and_si256(
          _mm256_set1_epi32(int(accept)), _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)));
      const __m256 take = _mm256_cmp_ps(mask, _mm256_setzero_ps(), _CMP_NEQ_UQ);
      best_t_[h] = _mm256_blendv_ps(best_t_[h], hit.t, take);
      best_u_[h] = _mm256_blendv_ps(best_u_[h], hit.u, take);
      best_v_[h] = _mm256_blendv_ps(best_v_[h], hit.v, take);
      best_leaf_[h] = _mm256_castps_si256(
          _mm256_blendv_ps(_mm256_castsi256_ps(best_leaf_[h]),
                           _mm256_castsi256_ps(_mm256_set1_epi32(int(i))), take));
    }
  }

  const Bvh& bvh_;
  __m256 t_min_;
  Vec3x8 origin_[halves], direction_[halves], inverse_[halves];
  __m256 best_t_[halves], best_u_[halves], best_v_[halves];
  __m256i best_leaf_[halves];
};

// One pass over `lanes`: their hits into `hits`, but for the rays that left (`alone`).
void closest_hits_avx2(const Bvh& bvh, const RayPacket& packet, std::uint32_t lanes, float t_max,
                       IntersectMethod method, float t_min, std::uint32_t& alone,
                       PacketHits& hits) {
  if (method == IntersectMethod::notes) {
    PacketTraversal<IntersectMethod::notes>(bvh, packet, t_max, t_min).run(lanes, alone, hits);
  } else {
    PacketTraversal<IntersectMethod::moller_trumbore>(bvh, packet, t_max, t_min)
        .run(lanes, alone, hits);
  }
}

std::uint32_t any_hits_avx2(const Bvh& bvh, const RayPacket& packet, std::uint32_t lanes,
                            float t_max, float t_min) {
  return PacketTraversal<IntersectMethod::moller_trumbore>(bvh, packet, t_max, t_min)
      .run_any(lanes);
}

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

}  // namespace

PacketHits closest_hits(const Bvh& bvh, const RayPacket& packet, float t_max,
                        IntersectMethod method, float t_min) {
  const std::uint32_t lanes = packet.count >= 32 ? ~0u : (1u << packet.count) - 1u;
  PacketStats& stats = packet_stats();
  stats.rays += std::popcount(lanes);
  if (bvh.original_index.empty()) return {};
#ifdef PIPEDIFF_PACKETS_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) {
    // Each pass finishes at least one of its rays: where rays part, the majority stays.
    PacketHits hits;
    std::uint32_t pending = lanes;
    for (bool first = true; std::popcount(pending) > 1; first = false) {
      std::uint32_t left = 0;
      closest_hits_avx2(bvh, packet, pending, t_max, method, t_min, left, hits);
      if (first) stats.left_packet += std::popcount(left);
      pending = left;
    }
    stats.traced_alone += std::popcount(pending);
    return pending ? closest_hits_alone(bvh, packet, pending, t_max, method, t_min, hits) : hits;
  }
#endif
  stats.left_packet += std::popcount(lanes);
  stats.traced_alone += std::popcount(lanes);
  return closest_hits_alone(bvh, packet, lanes, t_max, method, t_min, {});
}

std::uint32_t any_hits(const Bvh& bvh, const RayPacket& packet, float t_max, float t_min) {
  const std::uint32_t lanes = packet.count >= 32 ? ~0u : (1u << packet.count) - 1u;
  if (bvh.original_index.empty()) return 0;
#ifdef PIPEDIFF_PACKETS_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return any_hits_avx2(bvh, packet, lanes, t_max, t_min);
#endif
  std::uint32_t blocked = 0;
  for (std::uint32_t m = lanes; m; m &= m - 1) {
    const int k = std::countr_zero(m);
    if (bvh.any_hit(packet.ray(k), t_max, t_min)) blocked |= 1u << k;
  }
  return blocked;
}

}  // namespace pipediff
