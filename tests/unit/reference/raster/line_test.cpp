// notes 3.2: lines by two interpolations in s = max(2, |dx|, |dy|) steps.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "raster/line.h"
#include "raster_test_support.h"

using namespace pipediff;

namespace {

using test::Point;

std::vector<std::pair<int, int>> plotted(glm::vec2 a, glm::vec2 b, int width = 100,
                                         int height = 100) {
  std::vector<std::pair<int, int>> pixels;
  draw_line(Point{a}, Point{b}, whole_image(width, height), [&](int x, int y, const Point&) {
    pixels.push_back({x, y});
  });
  return pixels;
}

}  // namespace

TEST(Line, StepCountsByHand) {
  EXPECT_EQ(line_steps({0, 0}, {10, 3}), 10);
  EXPECT_EQ(line_steps({0, 0}, {3, -12}), 12);
  EXPECT_EQ(line_steps({5, 5}, {6, 5}), 2);  // the floor of 2
  EXPECT_EQ(line_steps({5, 5}, {5, 5}), 2);
  EXPECT_EQ(line_steps({0.2f, 0}, {7.9f, 0}), 8);  // |dx| = 7.7 rounds to 8
}

TEST(Line, AHorizontalLineOfTenSkipsOnePixel) {
  // s = 10 steps over 11 pixels: x_i = (i - 1) * 10 / 9 = 0, 1.11, 2.22, 3.33, 4.44, 5.56,
  // 6.67, 7.78, 8.89, 10, which round to every pixel but 5. The notes' line leaves a gap.
  const auto pixels = plotted({0, 20}, {10, 20});
  std::set<int> xs;
  for (auto [x, y] : pixels) {
    EXPECT_EQ(y, 20);
    xs.insert(x);
  }
  EXPECT_EQ(xs, (std::set<int>{0, 1, 2, 3, 4, 6, 7, 8, 9, 10}));
}

TEST(Line, ADiagonalVisitsEachStepInOrder) {
  const auto pixels = plotted({2, 3}, {6, 7});  // s = 4: steps of 4/3 in x and y
  const std::vector<std::pair<int, int>> expected = {{2, 3}, {3, 4}, {5, 6}, {6, 7}};
  EXPECT_EQ(pixels, expected);
}

TEST(Line, ALongLineCostsOnlyItsVisiblePart) {
  // Far beyond the screen both ways: 200,000 steps, of which about 100 are visited.
  const auto pixels = plotted({-1e5f, 50}, {1e5f, 50});
  EXPECT_GE(pixels.size(), 99u);
  EXPECT_LE(pixels.size(), 101u);
  // A line of two billion steps returns at once too (float steps are too coarse there to hit
  // every pixel, but nothing hangs).
  EXPECT_LE(plotted({-1e9f, 50}, {1e9f, 50}).size(), 101u);
}

TEST(Line, ClippedStepsMatchWalkingEveryStep) {
  // The same pixels as the plain loop over all s steps of notes 3.2, done here by hand.
  const glm::vec2 a{-37.3f, 12.6f}, b{141.8f, 88.1f};
  const long long s = line_steps(a, b);
  std::vector<std::pair<int, int>> expected;
  for (long long i = 1; i <= s; ++i) {
    const float t = float(i - 1) / float(s - 1);
    const long long x = std::llround(a.x + t * (b.x - a.x)),
                    y = std::llround(a.y + t * (b.y - a.y));
    if (x >= 0 && x < 100 && y >= 0 && y < 100) expected.push_back({int(x), int(y)});
  }
  EXPECT_EQ(plotted(a, b), expected);
}
