// The `depth=window-z24` rule's store: window z to 2^24 - 1 steps, rounded to nearest even.
#include "raster/llvmpipe/depth.h"

#include <gtest/gtest.h>

using namespace pipediff;

TEST(Z24Depth, TheEndsAndClamping) {
  EXPECT_EQ(z24_depth(0.0f), 0.0f);
  EXPECT_EQ(z24_depth(1.0f), 1.0f);
  EXPECT_EQ(z24_depth(-0.25f), 0.0f);
  EXPECT_EQ(z24_depth(3.0f), 1.0f);
}

TEST(Z24Depth, AHalfStepRoundsToEven) {
  // 1/2 (2^24 - 1) = 2^23 - 1/2, exact in float: a tie, which goes to the even step 2^23.
  const double steps = 16777215.0;
  EXPECT_EQ(z24_depth(0.5f), float(8388608.0 / steps));
  // Step 3 lies within a quarter step of 3 / steps: it is stored as step 3 exactly.
  EXPECT_EQ(z24_depth(float(3.2 / steps)), float(3.0 / steps));
  EXPECT_EQ(z24_depth(float(2.8 / steps)), float(3.0 / steps));
}
