// The `gl` coverage rule: pixel centres inside the triangle, each shared edge's pixels once.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

#include <glm/geometric.hpp>

#include "raster/llvmpipe/coverage.h"
#include "reference/raster/raster_test_support.h"

using namespace pipediff;

namespace {

using test::Coverage;
using test::Point;

void fill(Coverage& coverage, glm::vec2 a, glm::vec2 b, glm::vec2 c, int size = 32) {
  fill_triangle_pixel_centres(Point{a}, Point{b}, Point{c}, size, size,
                              [&](int x, int y, const Point&) {
                                ++coverage[{x, y}];
                              });
}

}  // namespace

TEST(PixelCentres, ASquareCutAlongItsDiagonalIsCoveredExactlyOnce) {
  // The square from (-0.5, -0.5) to (7.5, 7.5) holds the centres 0..7 in x and y: 64 pixels.
  // The diagonal passes exactly through the centres (x, x): the tie rule gives each to one
  // triangle. Both windings, either diagonal.
  const glm::vec2 a{-0.5f, -0.5f}, b{7.5f, -0.5f}, c{7.5f, 7.5f}, d{-0.5f, 7.5f};
  for (int variant = 0; variant < 4; ++variant) {
    Coverage coverage;
    if (variant == 0) fill(coverage, a, b, c), fill(coverage, a, c, d);
    if (variant == 1) fill(coverage, a, c, b), fill(coverage, a, d, c);
    if (variant == 2) fill(coverage, a, b, d), fill(coverage, b, c, d);
    if (variant == 3) fill(coverage, b, a, d), fill(coverage, c, b, d);
    EXPECT_EQ(coverage.size(), 64u) << "variant " << variant;
    for (const auto& [pixel, times] : coverage)
      EXPECT_EQ(times, 1) << pixel.first << "," << pixel.second;
  }
}

TEST(PixelCentres, AFanAroundACentreCoversEachPixelOnce) {
  // Eight triangles around (16, 16) (a pixel centre) out to a ring through centres: no pixel
  // twice, no hole inside the ring's convex hull.
  const glm::vec2 centre{16, 16};
  const glm::vec2 ring[8] = {{26, 16}, {23, 23}, {16, 26}, {9, 23},
                             {6, 16},  {9, 9},   {16, 6},  {23, 9}};
  Coverage coverage;
  for (int i = 0; i < 8; ++i) fill(coverage, centre, ring[i], ring[(i + 1) % 8]);
  for (const auto& [pixel, times] : coverage)
    EXPECT_EQ(times, 1) << pixel.first << "," << pixel.second;
  for (int y = 10; y <= 22; ++y)
    for (int x = 10; x <= 22; ++x) EXPECT_EQ(coverage.count({x, y}), 1u) << x << "," << y;
}

TEST(PixelCentres, CoveredPixelsFollowTheArea) {
  // Centre sampling counts the area to within about half a pixel per unit of perimeter.
  std::mt19937 random(3);
  for (int trial = 0; trial < 200; ++trial) {
    const test::RandomTriangle t = test::random_triangle(random, 1.0f, 30.0f);
    Coverage coverage;
    fill(coverage, t.a, t.b, t.c);
    EXPECT_LE(std::abs(float(coverage.size()) - t.area()), 0.5f * t.perimeter() + 2.0f) << trial;
  }
}

TEST(PixelCentres, ZeroAreaTrianglesCoverNothing) {
  Coverage coverage;
  fill(coverage, {1, 1}, {5, 5}, {9, 9});
  EXPECT_TRUE(coverage.empty());
}

TEST(PixelCentres, AWindowPositionSnapsInGlsFrameBeforeItIsFlipped) {
  // y - 1/2 = 20097.498 / 256 in GL's window frame: 20097 steps of 1/256, by hand. Flipped
  // first, 431 - y rounds to a multiple of 2^-15 (it lies in [256, 512)), which moves the
  // position onto 20097.5 steps, and half-even snapping then takes 20098: a pixel llvmpipe
  // covers on an edge through it (the sweep's cube_mtllib_after_g and sphere) was lost.
  const float y = 0.5f + 20097.498f / 256.0f;
  const glm::vec2 snapped = snapped_pixel_of_window({326.2f, y}, 431);
  EXPECT_EQ(double(snapped.y), (430.0 * 256.0 - 20097.0) / 256.0);
  EXPECT_EQ(double(snap_to_subpixel(431.0f - y - 0.5f)), (430.0 * 256.0 - 20098.0) / 256.0);
  EXPECT_EQ(double(snapped.x), std::nearbyint((326.2 - 0.5) * 256.0) / 256.0);  // 83379 steps
}
