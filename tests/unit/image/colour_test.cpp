// notes 1.2: colour packing and conversion.
#include <gtest/gtest.h>

#include <cmath>

#include "image/colour.h"

using namespace pipediff;

TEST(Colour, PackArgbByHand) {
  // (a << 24) + (r << 16) + (g << 8) + b with a = 0x78, r = 0x12, g = 0x34, b = 0x56.
  EXPECT_EQ(pack_argb({0x12, 0x34, 0x56, 0x78}), 0x78123456u);
  EXPECT_EQ(pack_argb({255, 0, 0, 255}), 0xFFFF0000u);
  EXPECT_EQ(unpack_argb(0x78123456u), (Rgba8{0x12, 0x34, 0x56, 0x78}));
}

TEST(Colour, FloatToEightBitsTruncatesAndClamps) {
  // 0.999 * 255 = 254.745: the notes' int conversion gives 254; 0.5 * 255 = 127.5 gives 127.
  EXPECT_EQ(to_rgba8_truncate({0.999f, 0.5f, 1.0f}), (Rgba8{254, 127, 255, 255}));
  EXPECT_EQ(to_rgba8_truncate({-1.0f, 7.0f, NAN}), (Rgba8{0, 255, 0, 255}));
}

TEST(Colour, EightBitsToFloat) {
  const glm::vec3 c = to_float({0, 51, 255, 255});
  EXPECT_FLOAT_EQ(c.r, 0.0f);
  EXPECT_FLOAT_EQ(c.g, 0.2f);
  EXPECT_FLOAT_EQ(c.b, 1.0f);
}

TEST(Colour, RoundToNearestEvenAtExactHalves) {
  // 0.5 * 255 = 127.5 exactly: truncation gives 127, rounding to even 128. 0.25 * 255 = 63.75
  // rounds to 64 and 0.75 * 255 = 191.25 to 191; 1/510 * 255 = 0.5 rounds to even, 0.
  EXPECT_EQ(to_rgba8_round_even({0.5f, 0.25f, 0.75f}), (Rgba8{128, 64, 191, 255}));
  EXPECT_EQ(to_rgba8_truncate({0.5f, 0.25f, 0.75f}), (Rgba8{127, 63, 191, 255}));
  EXPECT_EQ(to_rgba8_round_even({1.0f / 510.0f, 1.5f, -2.0f}), (Rgba8{0, 255, 0, 255}));
}
