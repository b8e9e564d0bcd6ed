// GL's point of size 1 as llvmpipe draws it, worked by hand: the square of side 1 around the
// point covers the pixel whose centre (a half-integer) it holds, its lower left corner first
// snapped to 1/256 pixel.
#include "raster/llvmpipe/points.h"

#include <gtest/gtest.h>

#include <glm/vec2.hpp>

using namespace pipediff;

TEST(GlPoint, TheSquareAroundThePointCoversThePixelWhoseCentreItHolds) {
  // [9.7, 10.7) x [3.2, 4.2) holds the centre (10.5, 3.5): pixel (10, 3).
  EXPECT_EQ(gl_point_pixel({10.2f, 3.7f}), glm::ivec2(10, 3));
  // Away from the edges, the pixel that holds the point: [10.4, 11.4) holds 10.5.
  EXPECT_EQ(gl_point_pixel({10.9f, 3.7f}), glm::ivec2(10, 3));
  EXPECT_EQ(gl_point_pixel({9.9f, 3.7f}), glm::ivec2(9, 3));
  // A left or bottom edge on a centre keeps it: [9.5, 10.5) holds 9.5.
  EXPECT_EQ(gl_point_pixel({10.0f, 4.0f}), glm::ivec2(9, 3));
}

TEST(GlPoint, TheCornerSnapsToA256thOfAPixelFirst) {
  // x = 163.0015: the square [162.5015, 163.5015) holds 163.5 (pixel 163) by GL's words, but
  // its edge snaps to round(162.5015 * 256) / 256 = 162.5, pixel 162's centre, which it keeps.
  EXPECT_EQ(gl_point_pixel({163.0015f, 0.5f}).x, 162);
  // 0.003 past the centre snaps to 1/256 past it (0.768 of a step rounds up): pixel 163.
  EXPECT_EQ(gl_point_pixel({163.003f, 0.5f}).x, 163);
  // Half a step rounds away from zero (util_iround), not to even: 162.5 + 0.5 / 256 becomes
  // 162.5 + 1 / 256, past pixel 162's centre.
  EXPECT_EQ(gl_point_pixel({163.0f + 0.5f / 256.0f, 0.5f}).x, 163);
  EXPECT_EQ(gl_point_pixel({163.0f + 0.49f / 256.0f, 0.5f}).x, 162);
}
