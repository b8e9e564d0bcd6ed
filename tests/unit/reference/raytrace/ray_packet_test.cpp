// Packets against single rays: every lane of closest_hits must be bvh.closest_hit of that ray,
// the same triangle, t, u and v bit for bit, under both intersection methods, on random soups
// (rays that diverge at once), on coherent 4 x 4 blocks of camera rays (the bunny, a flat grid
// where rays cross shared edges and meet equal t), and on packets made to split; and every lane
// of any_hits must be bvh.any_hit of that ray.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "ray_test_support.h"
#include "raytrace/ray_packet.h"
#include "raytrace/world_triangles.h"
#include "scene/scene_file.h"

using namespace pipediff;
using pipediff::test::random_soup;

namespace {

// Packs the rays 16 at a time (the last packet partly filled) and checks every lane, by each
// intersection method, and any_hits too; returns how many hit (Möller-Trumbore).
int expect_packets_match_single_rays(const Bvh& bvh, const std::vector<Ray>& rays, float t_max) {
  int hits = 0;
  for (const IntersectMethod method : {IntersectMethod::moller_trumbore, IntersectMethod::notes})
    for (std::size_t first = 0; first < rays.size(); first += RayPacket::size) {
      RayPacket packet;
      packet.count = int(std::min<std::size_t>(RayPacket::size, rays.size() - first));
      for (int k = 0; k < packet.count; ++k) packet.set(k, rays[first + k]);
      const PacketHits got = closest_hits(bvh, packet, t_max, method);
      const std::uint32_t blocked = any_hits(bvh, packet, t_max);
      for (int k = 0; k < RayPacket::size; ++k) {
        SCOPED_TRACE(testing::Message() << "ray " << first + k << " method " << int(method));
        if (k >= packet.count) {
          EXPECT_FALSE(got[k].has_value());
          EXPECT_FALSE(blocked >> k & 1u);
          continue;
        }
        EXPECT_EQ(bool(blocked >> k & 1u), bvh.any_hit(rays[first + k], t_max));
        const auto expected = bvh.closest_hit(rays[first + k], t_max, method);
        EXPECT_EQ(got[k].has_value(), expected.has_value());
        if (!expected || !got[k]) continue;
        hits += method == IntersectMethod::moller_trumbore;
        EXPECT_EQ(got[k]->triangle, expected->triangle);
        EXPECT_EQ(got[k]->t, expected->t);
        EXPECT_EQ(got[k]->u, expected->u);
        EXPECT_EQ(got[k]->v, expected->v);
      }
    }
  return hits;
}

// A pinhole camera at `eye` looking down -z, one ray per pixel of a
// width x height image, listed in 4 x 4 blocks (the packets) row by row of blocks.
std::vector<Ray> camera_blocks(glm::vec3 eye, float spread, int width, int height) {
  std::vector<Ray> rays;
  for (int by = 0; by < height; by += 4)
    for (int bx = 0; bx < width; bx += 4)
      for (int k = 0; k < 16; ++k) {
        const int x = bx + k % 4, y = by + k / 4;
        const float u = spread * (float(x) + 0.5f - 0.5f * float(width)) / float(height);
        const float v = spread * (0.5f * float(height) - float(y) - 0.5f) / float(height);
        rays.push_back({eye, glm::vec3(u, v, -1.0f)});
      }
  return rays;
}

}  // namespace

TEST(RayPacket, RandomRaysThroughARandomSoupMatchSingleRays) {
  std::mt19937 rng(11);
  const Bvh bvh = build_bvh(random_soup(2000, rng));
  std::uniform_real_distribution<float> from(-16.0f, 16.0f), to(-10.0f, 10.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < 3001; ++i) {  // not a multiple of 16: the last packet is partial
    const glm::vec3 o{from(rng), from(rng), from(rng)}, target{to(rng), to(rng), to(rng)};
    rays.push_back({o, target - o});
  }
  EXPECT_GT(expect_packets_match_single_rays(bvh, rays, INFINITY), 1000);
  expect_packets_match_single_rays(bvh, rays, 0.8f);  // a finite t_max stops some short
}

TEST(RayPacket, CameraBlocksOnARandomSoupMatchSingleRays) {
  std::mt19937 rng(12);
  const Bvh bvh = build_bvh(random_soup(20000, rng));
  PacketStats& stats = packet_stats();
  stats = {};
  const auto rays = camera_blocks({0.5f, -0.25f, 30.0f}, 0.8f, 128, 96);
  EXPECT_GT(expect_packets_match_single_rays(bvh, rays, INFINITY), int(rays.size()) / 2);
  EXPECT_EQ(stats.rays, 2 * (long long)rays.size());  // once by each method
}

TEST(RayPacket, CameraBlocksOnTheBunnyMatchSingleRaysAndMostlyStayTogether) {
  const std::string bunny = PIPEDIFF_MODELS_DIR "/bunny-58k.obj";
  ASSERT_TRUE(std::filesystem::exists(bunny)) << bunny << " is missing: run scripts/setup.sh";
  const Scene scene = load_scene(bunny);
  const std::vector<TriangleVertices> triangles = world_triangles(scene);
  const Bvh bvh = build_bvh(triangles);
  // The scene's own camera: rays from points on the image plane (as cpu-ray casts them).
  const Camera& c = scene.camera;
  const int width = 160, height = 120;
  const float ppu = float(height) / c.plane_height;
  std::vector<Ray> rays;
  for (int by = 0; by < height; by += 4)
    for (int bx = 0; bx < width; bx += 4)
      for (int k = 0; k < 16; ++k) {
        const float u = (float(bx + k % 4) - 0.5f * float(width)) / ppu;
        const float v = (0.5f * float(height) - float(by + k / 4)) / ppu;
        rays.push_back({c.position + c.orientation * glm::vec3(u, v, 0.0f),
                        c.orientation * glm::vec3(u, v, -c.focal_length)});
      }
  PacketStats& stats = packet_stats();
  stats = {};
  EXPECT_GT(expect_packets_match_single_rays(bvh, rays, INFINITY), int(rays.size()) / 10);
  // Coherent rays should rarely want another child order than their packet's.
  EXPECT_LT(stats.left_packet, stats.rays / 10);
  EXPECT_LE(stats.traced_alone, stats.left_packet);
}

TEST(RayPacket, RaysAcrossTheSharedEdgesOfAFlatGridMatchSingleRays) {
  // 16 x 16 unit squares in z = 0, two triangles each; the rays aim at vertices and edge
  // midpoints, where two or more triangles give the same t and the first one met must win.
  const std::vector<TriangleVertices> triangles = test::flat_grid(16);
  const Bvh bvh = build_bvh(triangles);
  std::vector<Ray> rays;
  for (const glm::vec3& eye : {glm::vec3(8, 8, 10), glm::vec3(3.5f, 12, 4), glm::vec3(8, 8, 0.5f)})
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) rays.push_back({eye, glm::vec3(0.5f * x, 0.5f * y, 0) - eye});
  EXPECT_EQ(expect_packets_match_single_rays(bvh, rays, INFINITY), int(rays.size()));
}

TEST(RayPacket, APacketWhoseRaysPartWaysMatchesSingleRays) {
  // Half the packet looks along +x, half along -x, from the middle of a soup: at the root's
  // children the two halves want opposite orders, so some rays must leave the packet.
  std::mt19937 rng(13);
  const Bvh bvh = build_bvh(random_soup(4000, rng));
  std::uniform_real_distribution<float> jitter(-0.05f, 0.05f);
  std::vector<Ray> rays;
  for (int p = 0; p < 50; ++p)
    for (int k = 0; k < 16; ++k) {
      const float side = k % 2 ? 1.0f : -1.0f;
      rays.push_back({{0, 0, 0}, {side, jitter(rng), jitter(rng)}});
    }
  PacketStats& stats = packet_stats();
  stats = {};
  expect_packets_match_single_rays(bvh, rays, INFINITY);
  EXPECT_GT(stats.left_packet, 0);
  EXPECT_LE(stats.traced_alone, stats.left_packet);
}

TEST(RayPacket, RaysThatLeaveTogetherGoRoundAgainTogether) {
  // Two clusters of triangles, at x = -8 and x = +8, so that the root splits them; half the
  // packet comes from x = -20 looking along +x, half from x = +20 looking along -x. At the root
  // each half wants its own cluster first: one half leaves, and goes round again as a packet
  // of its own, whose rays now agree.
  std::mt19937 rng(15);
  std::vector<TriangleVertices> triangles;
  for (const float centre : {-8.0f, 8.0f})
    for (TriangleVertices t : random_soup(1500, rng)) {
      for (glm::vec3& p : t) p = glm::vec3(centre, 0, 0) + 0.25f * p;
      triangles.push_back(t);
    }
  const Bvh bvh = build_bvh(triangles);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  std::vector<Ray> rays;
  for (int p = 0; p < 50; ++p)
    for (int k = 0; k < 16; ++k) {
      const float side = k % 2 ? 1.0f : -1.0f;
      rays.push_back({{-20.0f * side, jitter(rng), jitter(rng)}, {side, 0.0f, 0.0f}});
    }
  PacketStats& stats = packet_stats();
  stats = {};
  expect_packets_match_single_rays(bvh, rays, INFINITY);
  EXPECT_GE(stats.left_packet, 2 * 50 * 8);  // by each method, half of every packet
  EXPECT_LT(stats.traced_alone, stats.left_packet / 4);
}

TEST(RayPacket, AnEmptySceneHasNothingToHit) {
  const Bvh bvh = build_bvh({});
  RayPacket packet;
  packet.count = 16;
  for (int k = 0; k < 16; ++k) packet.set(k, {{0, 0, 5}, {0, 0, -1}});
  for (const auto& hit : closest_hits(bvh, packet, INFINITY)) EXPECT_FALSE(hit.has_value());
  for (const auto& hit : closest_hits(bvh, packet, INFINITY, IntersectMethod::notes))
    EXPECT_FALSE(hit.has_value());
  EXPECT_EQ(any_hits(bvh, packet, INFINITY), 0u);
}

TEST(RayPacket, ShadowRaysFromScatteredPointsToOneLightMatchAnyHit) {
  // As cpu-ray casts them: from points on the bunny towards a light, t in (1e-4, 1 - 1e-4);
  // and from random points of a soup, where about half are blocked.
  const std::string bunny = PIPEDIFF_MODELS_DIR "/bunny-58k.obj";
  ASSERT_TRUE(std::filesystem::exists(bunny)) << bunny << " is missing: run scripts/setup.sh";
  const std::vector<TriangleVertices> triangles = world_triangles(load_scene(bunny));
  const Bvh bvh = build_bvh(triangles);
  const glm::vec3 light(2.0f, 3.0f, 4.0f);
  for (std::size_t i = 0; i < triangles.size(); i += 97) {
    RayPacket packet;
    for (std::size_t j = i; j < std::min(triangles.size(), i + 16 * 7); j += 7) {
      const TriangleVertices& p = triangles[j];
      const glm::vec3 point = (p[0] + p[1] + p[2]) / 3.0f;
      packet.set(packet.count++, {point, light - point});
    }
    const std::uint32_t blocked = any_hits(bvh, packet, 1.0f - 1e-4f, 1e-4f);
    for (int k = 0; k < packet.count; ++k)
      EXPECT_EQ(bool(blocked >> k & 1u), bvh.any_hit(packet.ray(k), 1.0f - 1e-4f, 1e-4f));
  }
  std::mt19937 rng(14);
  const Bvh soup = build_bvh(random_soup(3000, rng));
  std::uniform_real_distribution<float> at(-12.0f, 12.0f);
  int blocked_rays = 0, rays = 0;
  for (int p = 0; p < 100; ++p) {
    RayPacket packet;
    packet.count = 16;
    for (int k = 0; k < 16; ++k) {
      const glm::vec3 point{at(rng), at(rng), at(rng)};
      packet.set(k, {point, glm::vec3(0, 15, 0) - point});
    }
    const std::uint32_t blocked = any_hits(soup, packet, 1.0f - 1e-4f, 1e-4f);
    for (int k = 0; k < 16; ++k) {
      const bool expected = soup.any_hit(packet.ray(k), 1.0f - 1e-4f, 1e-4f);
      EXPECT_EQ(bool(blocked >> k & 1u), expected);
      blocked_rays += expected, ++rays;
    }
  }
  EXPECT_GT(blocked_rays, rays / 10);
  EXPECT_LT(blocked_rays, rays - rays / 10);
}
