// notes 3.3: what the rakes fill. Expected pixels are worked out by hand from the notes' steps.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include <glm/geometric.hpp>

#include "raster/rakes.h"
#include "raster_test_support.h"

using namespace pipediff;

namespace {

using test::Coverage;
using test::Point;

void fill(Coverage& coverage, glm::vec2 a, glm::vec2 b, glm::vec2 c, int size = 64) {
  fill_triangle_rakes(Point{a}, Point{b}, Point{c}, whole_image(size, size),
                      [&](int x, int y, const Point&) {
                        ++coverage[{x, y}];
                      });
}

}  // namespace

TEST(Rakes, ARightTriangleByHand) {
  // (0,0), (4,0), (0,4): v1 and v2 share row 0, so there is no top part and v' = v1. The bottom
  // part runs 4 rows: I(0, 0, 4) on the left, I(4, 0, 4) = 4, 2.67, 1.33, 0 on the right, so
  // the rakes are [0,4], [0,3], [0,1], [0,0]: 12 pixels; row 4 (v3's row) is not filled.
  Coverage coverage;
  fill(coverage, {0, 0}, {4, 0}, {0, 4});
  Coverage expected;
  const int right_end[] = {4, 3, 1, 0};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x <= right_end[y]; ++x) expected[{x, y}] = 1;
  EXPECT_EQ(coverage, expected);
}

TEST(Rakes, TwoTrianglesSharingADiagonalBothFillIt) {
  // The square (0,0)-(8,8) cut along its diagonal. Both triangles step the diagonal the same
  // way, I(0, 8, 8): x = 0, 1.14, 2.29, 3.43, 4.57, 5.71, 6.86, 8 -> 0, 1, 2, 3, 5, 6, 7, 8.
  // Each fills its side up to and including the diagonal pixel: no holes, and one pixel in
  // every row filled twice. (GL's tie rule fills each exactly once: a difference to measure.)
  Coverage coverage;
  fill(coverage, {0, 0}, {8, 0}, {8, 8});
  fill(coverage, {0, 0}, {8, 8}, {0, 8});
  const int diagonal[] = {0, 1, 2, 3, 5, 6, 7, 8};
  EXPECT_EQ(coverage.size(), 9u * 8u);  // columns 0..8, rows 0..7
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x <= 8; ++x) {
      EXPECT_EQ(coverage[std::make_pair(x, y)], x == diagonal[y] ? 2 : 1) << x << "," << y;
    }
  }
}

TEST(Rakes, AttributesAreAffineAlongEachRake) {
  // A rake from x = 0 (value 0) to x = 4 (value 8): 5 pixels, values I(0, 8, 5) = 0, 2, 4, 6, 8.
  std::map<int, float> row0;
  fill_triangle_rakes(Point{{0, 0}, 0}, Point{{4, 0}, 8}, Point{{0, 4}, 0}, whole_image(16, 16),
                      [&](int x, int y, const Point& p) {
                        if (y == 0) row0[x] = p.value;
                      });
  ASSERT_EQ(row0.size(), 5u);
  for (int x = 0; x <= 4; ++x) EXPECT_FLOAT_EQ(row0[x], 2.0f * x);
}

TEST(Rakes, ATriangleFlatInYFillsNothing) {
  Coverage coverage;
  fill(coverage, {0, 5}, {10, 5.2f}, {20, 4.9f});
  EXPECT_TRUE(coverage.empty());
}

TEST(Rakes, CoveredPixelsFollowTheArea) {
  // Each row is filled once, whole pixels from end to end: the count can differ from the area
  // by about one pixel per unit of perimeter, no more.
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    const test::RandomTriangle t = test::random_triangle(random, 2.0f, 60.0f);
    Coverage coverage;
    fill(coverage, t.a, t.b, t.c);
    for (const auto& [pixel, times] : coverage) EXPECT_EQ(times, 1);
    EXPECT_LE(std::abs(float(coverage.size()) - t.area()), t.perimeter() + 4.0f)
        << "trial " << trial;
  }
}

TEST(Rakes, OnlyPixelsInsideTheImageArePlotted) {
  Coverage coverage;
  fill(coverage, {-1e7f, -5e6f}, {1e7f, 20}, {30, 1e7f}, 32);
  EXPECT_EQ(coverage.size(), 32u * 32u);  // the triangle covers the whole image
  for (const auto& [pixel, times] : coverage) {
    EXPECT_GE(pixel.first, 0);
    EXPECT_LT(pixel.first, 32);
    EXPECT_GE(pixel.second, 0);
    EXPECT_LT(pixel.second, 32);
  }
}
