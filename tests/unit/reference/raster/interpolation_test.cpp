// notes 3.1: I(x, y, s) one step at a time, against values worked out by hand from
// v_i = x + (i - 1)(y - x)/(s - 1) and against that formula itself.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/interpolation.h"

using namespace pipediff;

TEST(Interpolation, FiveStepsFromZeroToTen) {
  const float expected[] = {0.0f, 2.5f, 5.0f, 7.5f, 10.0f};  // steps of (10 - 0) / 4
  for (int i = 1; i <= 5; ++i) {
    EXPECT_FLOAT_EQ(interpolation_step(0.0f, 10.0f, 5, i), expected[i - 1]) << i;
  }
}

TEST(Interpolation, DownwardsAndTwoSteps) {
  // I(3, -3, 4): steps of (-3 - 3) / 3 = -2.
  EXPECT_FLOAT_EQ(interpolation_step(3.0f, -3.0f, 4, 1), 3.0f);
  EXPECT_FLOAT_EQ(interpolation_step(3.0f, -3.0f, 4, 2), 1.0f);
  EXPECT_FLOAT_EQ(interpolation_step(3.0f, -3.0f, 4, 3), -1.0f);
  EXPECT_FLOAT_EQ(interpolation_step(3.0f, -3.0f, 4, 4), -3.0f);
  // I(7, 9, 2): the endpoints only.
  EXPECT_FLOAT_EQ(interpolation_step(7.0f, 9.0f, 2, 1), 7.0f);
  EXPECT_FLOAT_EQ(interpolation_step(7.0f, 9.0f, 2, 2), 9.0f);
}

TEST(Interpolation, VectorsInterpolatePerComponent) {
  // notes 3.1: w_ab is the b-th element of I(x_a, y_a, s). I((0, 10, -4), (3, 4, 2), 4) steps
  // by (1, -2, 2).
  const glm::vec3 x(0, 10, -4), y(3, 4, 2);
  const glm::vec3 second = interpolation_step(x, y, 4, 2);
  EXPECT_FLOAT_EQ(second.x, 1.0f);
  EXPECT_FLOAT_EQ(second.y, 8.0f);
  EXPECT_FLOAT_EQ(second.z, -2.0f);
  EXPECT_FLOAT_EQ(interpolation_step(x, y, 4, 4).y, 4.0f);
}

TEST(Interpolation, TheFractionIsTheNotesStep) {
  // (i - 1) / (s - 1) by hand.
  EXPECT_FLOAT_EQ(interpolation_fraction(5, 1), 0.0f);
  EXPECT_FLOAT_EQ(interpolation_fraction(5, 3), 0.5f);
  EXPECT_FLOAT_EQ(interpolation_fraction(5, 5), 1.0f);
  EXPECT_FLOAT_EQ(interpolation_fraction(4, 2), 1.0f / 3.0f);
  // The notes define s >= 2; one step gives the start.
  EXPECT_FLOAT_EQ(interpolation_fraction(1, 1), 0.0f);
  EXPECT_FLOAT_EQ(interpolation_step(5.0f, 9.0f, 1, 1), 5.0f);
}

TEST(Interpolation, FollowsTheNotesFormulaAtEveryStep) {
  // v_i = x + (i - 1)(y - x)/(s - 1), evaluated as written in double, for a spread of ranges.
  const float ranges[][2] = {{0.0f, 1.0f}, {-7.25f, 19.5f}, {100.0f, -3.0f}, {0.1f, 0.3f}};
  for (const auto& [x, y] : ranges) {
    for (long long s : {2, 3, 7, 64, 1000}) {
      for (long long i = 1; i <= s; ++i) {
        const double expected = double(x) + double(i - 1) * (double(y) - x) / double(s - 1);
        EXPECT_NEAR(interpolation_step(x, y, s, i), expected, 1e-5 * (1.0 + std::abs(expected)))
            << x << " to " << y << ", step " << i << " of " << s;
      }
    }
  }
}
