// Packets of 16 coherent rays (a 4 x 4 block of camera rays) traced through the BVH together:
// one node fetch and one 16-wide box test serve every ray. Each ray's answer is bit for bit the
// one Bvh::closest_hit gives it (Möller-Trumbore): same triangle, t, u and v.
#pragma once

#include <array>
#include <optional>

#include "raytrace/bvh.h"
#include "raytrace/ray.h"

namespace pipediff {

// Rays stored by component (structure of arrays), so that lane k of every array is ray k.
struct RayPacket {
  static constexpr int size = 16;
  alignas(32) std::array<float, size> origin_x{}, origin_y{}, origin_z{};
  alignas(32) std::array<float, size> direction_x{}, direction_y{}, direction_z{};
  int count = 0;  // lanes [0, count) hold rays; the rest are ignored

  void set(int lane, const Ray& ray);
  Ray ray(int lane) const;
};

using PacketHits = std::array<std::optional<Hit>, RayPacket::size>;

// For each lane k < count: bvh.closest_hit(packet.ray(k), t_max, moller_trumbore, t_min);
// lanes from count on are left empty.
PacketHits closest_hits(const Bvh& bvh, const RayPacket& packet, float t_max,
                        float t_min = default_t_min);

// Counts over this thread's closest_hits calls since it last set them to {}, for the benchmark
// and the tests: how many rays there were and how many left their packet to be traced alone
// (see ray_packet.cpp).
struct PacketStats {
  long long rays = 0;
  long long traced_alone = 0;
};
PacketStats& packet_stats();

}  // namespace pipediff
