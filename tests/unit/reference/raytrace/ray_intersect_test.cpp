// notes 4: ray/triangle intersection. Hand cases use the triangle (0,0,0), (2,0,0), (0,2,0) in
// z = 0, so e1 = (2,0,0), e2 = (0,2,0) and a point (x, y, 0) has u = x / 2, v = y / 2.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "raytrace/intersect.h"

using namespace pipediff;

namespace {

const glm::vec3 p1{0, 0, 0}, p2{2, 0, 0}, p3{0, 2, 0};

std::optional<Hit> intersect(IntersectMethod method, const Ray& ray, glm::vec3 a, glm::vec3 b,
                             glm::vec3 c, float t_max = INFINITY) {
  return method == IntersectMethod::notes ? intersect_notes(ray, a, b, c, t_max)
                                          : intersect_moller_trumbore(ray, a, b, c, t_max);
}

double frobenius(const glm::dmat3& m) {
  double sum = 0.0;
  for (int c = 0; c < 3; ++c) sum += glm::dot(m[c], m[c]);
  return std::sqrt(sum);
}

class RayIntersect : public testing::TestWithParam<IntersectMethod> {
 protected:
  std::optional<Hit> hit(glm::vec3 origin, glm::vec3 direction, float t_max = INFINITY) {
    return intersect(GetParam(), Ray{origin, direction}, p1, p2, p3, t_max);
  }
};

}  // namespace

TEST_P(RayIntersect, AnObliqueRayByHand) {
  // s + 2 d = (1 - 0.5, 0 + 0.5, 2 - 2) = (0.5, 0.5, 0) = p1 + 0.25 e1 + 0.25 e2.
  const auto h = hit({1, 0, 2}, {-0.25f, 0.25f, -1});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 2.0f);
  EXPECT_FLOAT_EQ(h->u, 0.25f);
  EXPECT_FLOAT_EQ(h->v, 0.25f);
}

TEST_P(RayIntersect, TIsInUnitsOfTheDirectionsLength) {
  // The plane is 3 away; d has length 2, so t = 1.5.
  const auto h = hit({0.5f, 1.0f, 3}, {0, 0, -2});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 1.5f);
  EXPECT_FLOAT_EQ(h->u, 0.25f);
  EXPECT_FLOAT_EQ(h->v, 0.5f);
}

TEST_P(RayIntersect, ARayParallelToThePlaneMisses) {
  EXPECT_FALSE(hit({0.5f, 0.5f, 1}, {1, 0, 0}));
  // Within the plane the system is singular too: a ray along the triangle is no hit.
  EXPECT_FALSE(hit({-1, 0.5f, 0}, {1, 0, 0}));
}

TEST_P(RayIntersect, EdgesAreInside) {
  // Edge p1 p3 (u = 0), edge p1 p2 (v = 0), edge p2 p3 (u + v = 1).
  auto h = hit({0, 0.5f, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->u, 0.0f);
  EXPECT_FLOAT_EQ(h->v, 0.25f);
  EXPECT_FLOAT_EQ(h->t, 1.0f);
  h = hit({1.5f, 0, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->u, 0.75f);
  EXPECT_EQ(h->v, 0.0f);
  h = hit({1, 1, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->u, 0.5f);
  EXPECT_FLOAT_EQ(h->v, 0.5f);
  // Just across the hypotenuse.
  EXPECT_FALSE(hit({1.01f, 1.0f, 1}, {0, 0, -1}));
  EXPECT_FALSE(hit({-0.01f, 1.0f, 1}, {0, 0, -1}));
}

TEST_P(RayIntersect, VerticesAreInside) {
  auto h = hit({0, 0, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->u, 0.0f);
  EXPECT_EQ(h->v, 0.0f);
  h = hit({2, 0, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->u, 1.0f);
  EXPECT_EQ(h->v, 0.0f);
  h = hit({0, 2, 1}, {0, 0, -1});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->u, 0.0f);
  EXPECT_FLOAT_EQ(h->v, 1.0f);
}

TEST_P(RayIntersect, ATriangleBehindTheOriginMisses) {
  // The line meets the plane at t = -1.
  EXPECT_FALSE(hit({0.5f, 0.5f, -1}, {0, 0, -1}));
}

TEST_P(RayIntersect, OnlyTBetweenTMinAndTMaxCounts) {
  EXPECT_FALSE(hit({0.5f, 0.5f, 3}, {0, 0, -1}, 2.0f));
  EXPECT_FALSE(hit({0.5f, 0.5f, 3}, {0, 0, -1}, 3.0f));  // t < t_max, strictly
  EXPECT_TRUE(hit({0.5f, 0.5f, 3}, {0, 0, -1}, 3.5f));
  // A ray leaving the surface (t = 0) does not hit it again.
  EXPECT_FALSE(hit({0.5f, 0.5f, 0}, {0, 0, 1}));
  EXPECT_FALSE(hit({0.5f, 0.5f, 0}, {0, 0, -1}));
  EXPECT_FALSE(hit({0.5f, 0.5f, 0.5f * default_t_min}, {0, 0, -1}));
  EXPECT_TRUE(hit({0.5f, 0.5f, 2.0f * default_t_min}, {0, 0, -1}));
}

TEST_P(RayIntersect, AZeroAreaTriangleMisses) {
  const Ray down{{1, 1, 1}, {0, 0, -1}};
  EXPECT_FALSE(intersect(GetParam(), down, {0, 0, 0}, {1, 1, 0}, {2, 2, 0}));  // collinear
  EXPECT_FALSE(intersect(GetParam(), down, {1, 1, 0}, {1, 1, 0}, {2, 0, 0}));  // p1 = p2
  EXPECT_FALSE(intersect(GetParam(), down, {1, 1, 0}, {1, 1, 0}, {1, 1, 0}));  // a point
}

INSTANTIATE_TEST_SUITE_P(BothMethods, RayIntersect,
                         testing::Values(IntersectMethod::notes, IntersectMethod::moller_trumbore),
                         [](const auto& info) {
                           return info.param == IntersectMethod::notes ? "notes"
                                                                       : "moller_trumbore";
                         });

TEST(RayIntersectAgreement, NotesAndMollerTrumboreAgreeOnRandomRays) {
  // Rays aimed at points in and around each triangle (barycentrics in [-0.1, 1.1], folded
  // back across u + v = 1) so that most hit, many near an edge. Where only one method hits, the hit
  // must be on the boundary to within rounding.
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f), origin(-4.0f, 4.0f), bary(-0.1f, 1.1f);
  int both = 0, boundary_disagreements = 0;
  for (int i = 0; i < 10000; ++i) {
    const glm::vec3 a{coord(rng), coord(rng), coord(rng)}, b{coord(rng), coord(rng), coord(rng)},
        c{coord(rng), coord(rng), coord(rng)};
    float u = bary(rng), v = bary(rng);
    if (u + v > 1.1f) u = 1.0f - u, v = 1.0f - v;
    const glm::vec3 target = a + u * (b - a) + v * (c - a);
    const Ray ray{{origin(rng), origin(rng), origin(rng)}, {}};
    const Ray aimed{ray.origin, target - ray.origin};
    const auto notes = intersect_notes(aimed, a, b, c, INFINITY);
    const auto mt = intersect_moller_trumbore(aimed, a, b, c, INFINITY);
    SCOPED_TRACE(testing::Message() << "case " << i);
    if (notes && mt) {
      ++both;
      // Rounding in either solve is about float epsilon times the condition number of
      // [-d e1 e2] (Frobenius norms, in double): thin triangles and grazing rays lose digits.
      const glm::dmat3 m(-glm::dvec3(aimed.direction), glm::dvec3(b - a), glm::dvec3(c - a));
      const double condition = frobenius(m) * frobenius(glm::inverse(m));
      const float tolerance = float(8.0 * FLT_EPSILON * condition);
      EXPECT_NEAR(notes->t, mt->t, tolerance * std::max(1.0f, mt->t));
      EXPECT_NEAR(notes->u, mt->u, tolerance);
      EXPECT_NEAR(notes->v, mt->v, tolerance);
    } else if (notes || mt) {
      ++boundary_disagreements;
      const Hit& h = notes ? *notes : *mt;
      const float margin = std::min({h.u, h.v, 1.0f - h.u - h.v});
      EXPECT_LT(margin, 1e-4f);
    }
  }
  EXPECT_GT(both, 6000);
  EXPECT_LT(boundary_disagreements, 20);
}
