// notes 3.1: I(x, y, s), values computed by hand from v_i = x + (i - 1)(y - x)/(s - 1).
#include <gtest/gtest.h>

#include "raster/interpolation.h"

using namespace pipediff;

TEST(Interpolation, FiveStepsFromZeroToTen) {
  const std::vector<float> v = interpolate(0.0f, 10.0f, 5);
  ASSERT_EQ(v.size(), 5u);
  const float expected[] = {0.0f, 2.5f, 5.0f, 7.5f, 10.0f};
  for (int i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(v[i], expected[i]);
}

TEST(Interpolation, DownwardsAndTwoSteps) {
  const std::vector<float> v = interpolate(3.0f, -3.0f, 4);  // steps of -2
  ASSERT_EQ(v.size(), 4u);
  EXPECT_FLOAT_EQ(v[1], 1.0f);
  EXPECT_FLOAT_EQ(v[2], -1.0f);
  const std::vector<float> two = interpolate(7.0f, 9.0f, 2);  // the endpoints only
  EXPECT_FLOAT_EQ(two[0], 7.0f);
  EXPECT_FLOAT_EQ(two[1], 9.0f);
}

TEST(Interpolation, VectorsInterpolatePerComponent) {
  // notes 3.1: w_ab is the b-th element of I(x_a, y_a, s).
  const auto v = interpolate(glm::vec3(0, 10, -4), glm::vec3(3, 4, 2), 4);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_FLOAT_EQ(v[1].x, 1.0f);
  EXPECT_FLOAT_EQ(v[1].y, 8.0f);
  EXPECT_FLOAT_EQ(v[1].z, -2.0f);
  EXPECT_FLOAT_EQ(v[3].y, 4.0f);
}

TEST(Interpolation, FewerThanTwoSteps) {
  // The notes define s >= 2; one step gives the start, none gives nothing.
  const std::vector<float> one = interpolate(5.0f, 9.0f, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_FLOAT_EQ(one[0], 5.0f);
  EXPECT_TRUE(interpolate(5.0f, 9.0f, 0).empty());
}
