// Packets of 16 coherent rays (a 4 x 4 block of camera rays) traced through the BVH together:
// one node fetch and one 16-wide box test serve every ray. Each ray's answer is bit for bit the
// one Bvh::closest_hit gives it, under either intersection method: same triangle, t, u and v;
// and packets of shadow rays, each ray with Bvh::any_hit's answer.
#pragma once

#include <array>
#include <cstdint>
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

  // Inline: every camera ray passes through both.
  void set(int lane, const Ray& ray) {
    origin_x[lane] = ray.origin.x, origin_y[lane] = ray.origin.y, origin_z[lane] = ray.origin.z;
    direction_x[lane] = ray.direction.x, direction_y[lane] = ray.direction.y;
    direction_z[lane] = ray.direction.z;
  }
  Ray ray(int lane) const {
    return {{origin_x[lane], origin_y[lane], origin_z[lane]},
            {direction_x[lane], direction_y[lane], direction_z[lane]}};
  }
};

using PacketHits = std::array<std::optional<Hit>, RayPacket::size>;

// For each lane k < count: bvh.closest_hit(packet.ray(k), t_max, method, t_min); lanes from
// count on are left empty.
PacketHits closest_hits(const Bvh& bvh, const RayPacket& packet, float t_max,
                        IntersectMethod method, float t_min = default_t_min);

// The same with Möller-Trumbore.
inline PacketHits closest_hits(const Bvh& bvh, const RayPacket& packet, float t_max,
                               float t_min = default_t_min) {
  return closest_hits(bvh, packet, t_max, IntersectMethod::moller_trumbore, t_min);
}

// Bit k set for each lane k < count where bvh.any_hit(packet.ray(k), t_max, t_min): shadow
// rays, 16 at a time.
std::uint32_t any_hits(const Bvh& bvh, const RayPacket& packet, float t_max,
                       float t_min = default_t_min);

// Counts over this thread's closest_hits calls since it last set them to {}, for the benchmark
// and the tests: how many rays there were, how many left their packet (to go round again with
// the others that left: see ray_packet.cpp), and how many of those were at last traced alone.
struct PacketStats {
  long long rays = 0;
  long long left_packet = 0;
  long long traced_alone = 0;
};
PacketStats& packet_stats();

}  // namespace pipediff
