// GL's lines as llvmpipe draws them (the `gl` lines rule): the diamond-exit rule's pixels.
#include "raster/llvmpipe/lines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

using namespace pipediff;

namespace {

// The pixels (pipediff's pixel space, y down, in a 100 x 100 image) of GL's line from a to b,
// sorted.
std::vector<std::pair<int, int>> gl_plotted(glm::vec2 a, glm::vec2 b) {
  auto window = [](glm::vec2 p) { return glm::vec2(p.x + 0.5f, 100.0f - 0.5f - p.y); };
  std::vector<std::pair<int, int>> pixels;
  GlLine(window(a), window(b)).for_each_pixel(whole_image(100, 100), [&](int x, int gl_y) {
    pixels.push_back({x, 99 - gl_y});
  });
  std::sort(pixels.begin(), pixels.end());
  return pixels;
}

}  // namespace

TEST(GlLine, TheDiamondExitRuleLeavesOutTheLastPixel) {
  // Ten pixels from column 0 to column 9: the line ends inside the diamond of pixel 10 and so
  // never leaves it. (The notes' DDA fills 0 to 10 and skips 5.)
  const auto pixels = gl_plotted({0, 5}, {10, 5});
  ASSERT_EQ(pixels.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(pixels[i], std::make_pair(i, 5));
  // A diagonal: one pixel a column, on the diagonal, the last left out.
  const std::vector<std::pair<int, int>> diagonal = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_EQ(gl_plotted({0, 0}, {4, 4}), diagonal);
  // y-major, drawn upwards: one pixel a row from row 6 down to row 3, column nearest the line.
  // Row 4 crosses the line at x = 2.5, half way: the parallelogram's left edge owns the tie.
  const std::vector<std::pair<int, int>> steep = {{2, 4}, {2, 5}, {2, 6}, {3, 3}};
  EXPECT_EQ(gl_plotted({2, 6}, {3, 2}), steep);
  EXPECT_TRUE(gl_plotted({7, 7}, {7, 7}).empty());  // no length, no diamond left
}
