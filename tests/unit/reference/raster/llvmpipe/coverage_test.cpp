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
  fill_triangle_pixel_centres(Point{a}, Point{b}, Point{c}, whole_image(size, size),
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

// The coverage walk finds each row's run of covered centres by the edges' crossings; the centres
// it visits must be exactly those GL's edge test accepts, tested one by one here in the notes'
// own terms (twice the signed area of each edge with the centre, snapped corners, the tie rule),
// for triangles of every size and slant, on whole images and on tiles of them.
TEST(PixelCentres, RowRunsVisitExactlyTheCentresTheEdgeTestAccepts) {
  std::mt19937 random(20261218);
  auto snap = [](float v) { return float(std::nearbyint(double(v) * 256.0) / 256.0); };
  auto area2 = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  for (int trial = 0; trial < 3000; ++trial) {
    const float spread = trial % 3 == 0 ? 3.0f : trial % 3 == 1 ? 40.0f : 400.0f;
    std::uniform_real_distribution<float> coordinate(-spread * 0.2f, spread);
    glm::vec2 p[3];
    for (glm::vec2& v : p) {
      v = {coordinate(random), coordinate(random)};
      // Some corners exactly on centres and halves, where the tie rule decides.
      if (trial % 5 == 0) v = glm::round(v * 2.0f) / 2.0f;
    }
    const int size = 48;
    const PixelRect clip = trial % 2 ? whole_image(size, size) : PixelRect{7, 3, 30, 41};
    std::map<std::pair<int, int>, int> visited;
    for_each_covered_pixel_centre(p[0], p[1], p[2], clip, [&](int x, int y) { ++visited[{x, y}]; });

    glm::dvec2 s[3];
    for (int k = 0; k < 3; ++k) s[k] = {snap(p[k].x), snap(p[k].y)};
    const double area = area2(s[0], s[1], s[2]);
    if (area < 0.0) std::swap(s[1], s[2]);
    auto owns = [](glm::dvec2 a, glm::dvec2 b) {
      return b.y - a.y < 0.0 || (b.y == a.y && b.x - a.x < 0.0);
    };
    std::map<std::pair<int, int>, int> expected;
    for (int y = clip.y0; y < clip.y1 && area != 0.0; ++y) {
      for (int x = clip.x0; x < clip.x1; ++x) {
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
          const glm::dvec2 a = s[(k + 1) % 3], b = s[(k + 2) % 3];
          const double w = area2(a, b, {x, y});
          inside = inside && (w > 0.0 || (w == 0.0 && owns(a, b)));
        }
        if (inside) expected[{x, y}] = 1;
      }
    }
    ASSERT_EQ(visited, expected) << "trial " << trial << ": (" << p[0].x << ", " << p[0].y << ") ("
                                 << p[1].x << ", " << p[1].y << ") (" << p[2].x << ", " << p[2].y
                                 << ")";
  }
}
