// The BVH against brute force: every triangle tested by the same intersection function, the
// nearest kept. Scenes are random triangle soups and a flat axis-aligned grid (boxes of zero
// thickness, where a careless slab test loses hits).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "ray_test_support.h"
#include "raytrace/bvh.h"

using namespace pipediff;
using pipediff::test::random_soup;

namespace {

// Rays from around the scene towards points inside it; a third have a finite t_max.
struct TestRay {
  Ray ray;
  float t_max;
};
std::vector<TestRay> random_rays(int count, std::mt19937& rng) {
  std::uniform_real_distribution<float> from(-16.0f, 16.0f), to(-10.0f, 10.0f), t(0.2f, 1.5f);
  std::vector<TestRay> rays;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 o{from(rng), from(rng), from(rng)}, target{to(rng), to(rng), to(rng)};
    rays.push_back({{o, target - o}, i % 3 == 0 ? t(rng) : INFINITY});
  }
  return rays;
}

std::optional<Hit> brute_force(std::span<const TriangleVertices> triangles, const Ray& ray,
                               float t_max, IntersectMethod method) {
  std::optional<Hit> best;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& [a, b, c] = triangles[i];
    const auto hit = method == IntersectMethod::notes
                         ? intersect_notes(ray, a, b, c, t_max)
                         : intersect_moller_trumbore(ray, a, b, c, t_max);
    if (hit) {
      best = hit;
      best->triangle = int(i);
      t_max = hit->t;
    }
  }
  return best;
}

void expect_same_as_brute_force(std::span<const TriangleVertices> triangles,
                                std::span<const TestRay> rays, const BvhOptions& options = {}) {
  const Bvh bvh = build_bvh(triangles, options);
  int hits = 0;
  for (const IntersectMethod method : {IntersectMethod::moller_trumbore, IntersectMethod::notes}) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const auto& [ray, t_max] = rays[i];
      SCOPED_TRACE(testing::Message()
                   << "ray " << i << (method == IntersectMethod::notes ? " notes" : " mt"));
      const auto expected = brute_force(triangles, ray, t_max, method);
      const auto got = bvh.closest_hit(ray, t_max, method);
      ASSERT_EQ(got.has_value(), expected.has_value());
      EXPECT_EQ(bvh.any_hit(ray, t_max), expected.has_value());
      if (!expected) continue;
      ++hits;
      // The same function on the same floats: the same numbers, bit for bit.
      EXPECT_EQ(got->triangle, expected->triangle);
      EXPECT_EQ(got->t, expected->t);
      EXPECT_EQ(got->u, expected->u);
      EXPECT_EQ(got->v, expected->v);
    }
  }
  if (triangles.size() >= 1000) {
    EXPECT_GT(hits, int(rays.size()) / 2);
  }
}

}  // namespace

TEST(Bvh, MatchesBruteForceOnOneTriangle) {
  std::mt19937 rng(1);
  const auto triangles = random_soup(1, rng);
  // Aim half the rays at the triangle itself so that some hit.
  auto rays = random_rays(500, rng);
  std::uniform_real_distribution<float> bary(0.0f, 0.5f);
  for (std::size_t i = 0; i < rays.size(); i += 2) {
    const auto& [a, b, c] = triangles[0];
    rays[i].ray.direction = a + bary(rng) * (b - a) + bary(rng) * (c - a) - rays[i].ray.origin;
  }
  expect_same_as_brute_force(triangles, rays);
}

TEST(Bvh, MatchesBruteForceOnTwoTriangles) {
  std::mt19937 rng(2);
  std::vector<TriangleVertices> triangles = {{{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}}},
                                             {{{-1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}}}};
  std::vector<TestRay> rays;
  std::uniform_real_distribution<float> xy(-1.5f, 1.5f);
  for (int i = 0; i < 1000; ++i)
    rays.push_back({{{xy(rng), xy(rng), i % 2 ? 3.0f : -3.0f},
                     {xy(rng) * 0.1f, xy(rng) * 0.1f, i % 2 ? -1.0f : 1.0f}},
                    INFINITY});
  expect_same_as_brute_force(triangles, rays);
}

TEST(Bvh, MatchesBruteForceOnAThousandTriangles) {
  std::mt19937 rng(3);
  const auto triangles = random_soup(1000, rng);
  expect_same_as_brute_force(triangles, random_rays(2000, rng));
}

TEST(Bvh, MatchesBruteForceOnTwentyThousandTriangles) {
  std::mt19937 rng(4);
  const auto triangles = random_soup(20000, rng);
  expect_same_as_brute_force(triangles, random_rays(300, rng));
}

TEST(Bvh, TheTwoThreadBuildMatchesBruteForceAndTheOneThreadTree) {
  std::mt19937 rng(5);
  const auto triangles = random_soup(20000, rng);
  BvhOptions parallel;
  parallel.parallel_threshold = 64;  // threads down to small subtrees
  expect_same_as_brute_force(triangles, random_rays(300, rng), parallel);
  const Bvh one = build_bvh(triangles), two = build_bvh(triangles, parallel);
  EXPECT_EQ(one.original_index, two.original_index);  // the same leaves in the same order
  EXPECT_EQ(one.stats.nodes, two.stats.nodes);
  EXPECT_EQ(one.stats.max_depth, two.stats.max_depth);
}

TEST(Bvh, MatchesBruteForceOnAFlatAxisAlignedGrid) {
  // 32 x 32 squares in z = 0, two triangles each: every box is flat in z.
  const std::vector<TriangleVertices> triangles = test::flat_grid(32);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> xy(0.01f, 31.99f), tilt(-0.5f, 0.5f);
  std::vector<TestRay> rays;
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 target(xy(rng), xy(rng), 0);
    const glm::vec3 d(tilt(rng), tilt(rng), -1);
    rays.push_back({{target - 5.0f * d, d}, INFINITY});
  }
  expect_same_as_brute_force(triangles, rays);
  const Bvh bvh = build_bvh(triangles);
  for (const TestRay& r : rays) EXPECT_TRUE(bvh.closest_hit(r.ray, INFINITY));
}

TEST(Bvh, AnEmptySceneHasNothingToHit) {
  const Bvh bvh = build_bvh({});
  const Ray ray{{0, 0, 0}, {0, 0, -1}};
  EXPECT_FALSE(bvh.closest_hit(ray, INFINITY));
  EXPECT_FALSE(bvh.any_hit(ray, INFINITY));
  EXPECT_EQ(bvh.stats.leaves, 1);
}

TEST(Bvh, IdenticalTrianglesStillBuild) {
  // Every centroid coincides, so no SAH split exists: the set is halved until leaves are small.
  const std::vector<TriangleVertices> triangles(100, {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
  const Bvh bvh = build_bvh(triangles);
  EXPECT_LE(bvh.stats.max_leaf_triangles, BvhOptions{}.max_leaf_triangles);
  const auto hit = bvh.closest_hit({{0.25f, 0.25f, 1}, {0, 0, -1}}, INFINITY);
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit->t, 1.0f);
}

TEST(Bvh, StatsDescribeTheTree) {
  std::mt19937 rng(6);
  const auto triangles = random_soup(5000, rng);
  const Bvh bvh = build_bvh(triangles);
  const BvhStats& s = bvh.stats;
  EXPECT_EQ(s.nodes, int(bvh.nodes.size()));
  EXPECT_EQ(s.nodes, 2 * s.leaves - 1);  // a full binary tree
  EXPECT_GT(s.max_depth, 0);
  EXPECT_LT(s.max_depth, 64);
  EXPECT_GE(s.build_ms, 0.0);
  EXPECT_GE(s.bytes, bvh.nodes.size() * sizeof(BvhNode) + triangles.size() * sizeof(TriangleEdges));
  std::size_t in_leaves = 0;
  int leaves = 0;
  for (const BvhNode& node : bvh.nodes)
    if (node.is_leaf()) {
      in_leaves += node.count;
      ++leaves;
      EXPECT_LE(int(node.count), s.max_leaf_triangles);
      // The leaf's box holds its triangles.
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        for (const glm::vec3& p : bvh.vertices[i])
          for (int a = 0; a < 3; ++a) {
            EXPECT_LE(node.bounds_min[a], p[a]);
            EXPECT_GE(node.bounds_max[a], p[a]);
          }
    } else {
      // Inner boxes hold their children's.
      for (const BvhNode& child : {bvh.nodes[node.first], bvh.nodes[node.first + 1]})
        for (int a = 0; a < 3; ++a) {
          EXPECT_LE(node.bounds_min[a], child.bounds_min[a]);
          EXPECT_GE(node.bounds_max[a], child.bounds_max[a]);
        }
    }
  EXPECT_EQ(in_leaves, triangles.size());
  EXPECT_EQ(leaves, s.leaves);
  // Leaf order is a permutation of the caller's triangles, each stored as given.
  std::vector<int> sorted = bvh.original_index;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(triangles.size());
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    EXPECT_EQ(bvh.vertices[i], triangles[std::size_t(bvh.original_index[i])]);
}

TEST(Bvh, ExtentsAtTheEndsOfTheFloatRangeBuildAndMatchBruteForce) {
  // Centroids 6e38 apart overflow the extent to infinity, 1e-44 apart make the bins' scale
  // infinite: (c - lo) * scale is then NaN for some centroids, which once became bin INT_MIN
  // (a crash). Each case: two triangles (the reproducer) and 200 spread from -x to x, with
  // rays that hit them a short way off. At the tiny extents the triangles nearly coincide, so
  // only the distance to the nearest hit is compared, not which of the coincident ones it is.
  // (Hits farther than about 1e29 along a ray can be lost: a ray parallel to a slab is given a
  // direction of 1e-30 there, see slab_test.h.)
  for (const float x : {3e38f, 1e30f, 1e-38f, 1e-44f}) {
    SCOPED_TRACE(x);
    std::vector<TriangleVertices> two = {{{{-x, 0, 0}, {-x, 1, 0}, {-x, 0, 1}}},
                                         {{{x, 0, 0}, {x, 1, 0}, {x, 0, 1}}}};
    std::vector<TriangleVertices> many;
    std::vector<Ray> rays;
    for (int i = 0; i < 200; ++i) {
      const float at = x * (float(i) / 99.5f - 1.0f);  // from -x to x
      many.push_back({{{at, 0, 0}, {at + 1, 0, 0}, {at, 1, 0}}});
      rays.push_back({{at + 0.25f, 0.25f, 2.0f}, {0, 0, -1}});
    }
    for (float y : {0.1f, 0.25f, 0.5f}) {  // along the row of triangles, where it is short
      if (x > 1.0f) break;
      rays.push_back({{-2 * x - 1, y, 0.25f}, {1, 0, 0}});
      rays.push_back({{x + 1, y, 0.25f}, {-1, 0, 0}});
    }
    for (const std::vector<TriangleVertices>* triangles : {&two, &many}) {
      const Bvh bvh = build_bvh(*triangles);
      for (const Ray& ray : rays) {
        const auto got = bvh.closest_hit(ray, INFINITY);
        const auto expected =
            brute_force(*triangles, ray, INFINITY, IntersectMethod::moller_trumbore);
        ASSERT_EQ(got.has_value(), expected.has_value());
        if (got) {
          EXPECT_EQ(got->t, expected->t);
        }
      }
    }
  }
}
