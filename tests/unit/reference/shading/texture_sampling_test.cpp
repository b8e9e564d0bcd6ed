// Texture lookups, nearest and bilinear, worked by hand on 2 x 2 and 7 x 5 textures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <utility>

#include "image/colour.h"
#include "shading/texture_sampling.h"

using namespace pipediff;

namespace {

// Top row: red, green; bottom row: blue, white (row 0 is the top; v = 1 is the top).
Image two_by_two() {
  Image t(2, 2);
  t.at(0, 0) = {255, 0, 0, 255};
  t.at(1, 0) = {0, 255, 0, 255};
  t.at(0, 1) = {0, 0, 255, 255};
  t.at(1, 1) = {255, 255, 255, 255};
  return t;
}

void expect_colour(glm::vec3 got, glm::vec3 expected) {
  EXPECT_NEAR(got.r, expected.r, 1e-6f);
  EXPECT_NEAR(got.g, expected.g, 1e-6f);
  EXPECT_NEAR(got.b, expected.b, 1e-6f);
}

}  // namespace

TEST(TextureSampling, NearestTakesTheTexelUnderTheCoordinate) {
  const Image t = two_by_two();
  expect_colour(sample_nearest(t, {0.1f, 0.9f}), {1, 0, 0});   // top left
  expect_colour(sample_nearest(t, {0.9f, 0.9f}), {0, 1, 0});   // top right
  expect_colour(sample_nearest(t, {0.1f, 0.1f}), {0, 0, 1});   // bottom left
  expect_colour(sample_nearest(t, {1.9f, -0.9f}), {1, 1, 1});  // repeats: as (0.9, 0.1)
}

TEST(TextureSampling, BilinearWeighsTheFourTexelsAroundTheCentre) {
  const Image t = two_by_two();
  // Texel centres are at u = 1/4 and 3/4: there a texel is exact.
  expect_colour(sample_bilinear(t, {0.25f, 0.75f}), {1, 0, 0});
  // Midway between all four: their mean, (1 + 0 + 0 + 1, 0 + 1 + 0 + 1, 0 + 0 + 1 + 1) / 4.
  expect_colour(sample_bilinear(t, {0.5f, 0.5f}), {0.5f, 0.5f, 0.5f});
  // At u = 0 on the top row: halfway from the last texel (green, wrapped) to the first (red).
  expect_colour(sample_bilinear(t, {0.0f, 0.75f}), {0.5f, 0.5f, 0.0f});
  expect_colour(sample_texture(t, {0.5f, 0.5f}, TextureFilter::gl_bilinear), {0.5f, 0.5f, 0.5f});
  // GL's nearest at (0.5, 0.5): i = floor(0.5 * 2) = 1, j = 1 counted from the bottom: the
  // top right texel. The notes' (1 - v) H counts from the top and takes the bottom right.
  expect_colour(sample_texture(t, {0.5f, 0.5f}, TextureFilter::gl_nearest), {0, 1, 0});
  expect_colour(sample_texture(t, {0.5f, 0.5f}, TextureFilter::notes_nearest), {1, 1, 1});
}

TEST(TextureSampling, GlNearestTakesTheTexelGlNamesAtItsEdges) {
  // A 7 x 5 texture whose texel (i, j) from the bottom holds red i and green j, so that a
  // lookup names its texel. Expected: GL 4.6 section 8.14.2, i = floor(s W) mod W, worked by hand.
  Image t(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) t.at(x, 4 - y) = {std::uint8_t(x), std::uint8_t(y), 0, 255};
  auto texel_of = [&](float s, float v) {
    const glm::vec3 c = sample_gl_nearest(t, {s, v}) * 255.0f;
    return std::pair(int(std::lround(c.r)), int(std::lround(c.g)));
  };
  EXPECT_EQ(texel_of(0.0f, 0.0f), std::pair(0, 0));      // the bottom left corner
  EXPECT_EQ(texel_of(1.0f, 1.0f), std::pair(0, 0));      // floor(7) mod 7, floor(5) mod 5
  EXPECT_EQ(texel_of(0.5f, 0.5f), std::pair(3, 2));      // floor(3.5), floor(2.5)
  EXPECT_EQ(texel_of(-1e-9f, -1e-9f), std::pair(6, 4));  // floor(-7e-9) = -1: the last texel
  EXPECT_EQ(texel_of(-0.25f, 2.3f), std::pair(5, 1));    // floor(-1.75) = -2; floor(11.5) = 11
  // Below an integer by less than half an ulp of 1, s - floor(s) rounds to 1; GL still means
  // floor(s W) mod W = W - 1 there, the last texel, not the first.
  const float just_below_3 = std::nextafter(3.0f, 0.0f);
  EXPECT_EQ(texel_of(-std::ldexp(1.0f, -30), just_below_3), std::pair(6, 4));
}

TEST(TextureSampling, ClampedCoordinatesStopAtTheEdgeTexels) {
  // GL_CLAMP_TO_EDGE (GL 4.6, 8.14.2): i = floor(s W) held to [0, W - 1], by hand on 7 x 5.
  Image t(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) t.at(x, 4 - y) = {std::uint8_t(x), std::uint8_t(y), 0, 255};
  auto texel_of = [&](float s, float v) {
    const glm::vec3 c = sample_gl_nearest(t, {s, v}, TextureWrap::clamp_to_edge) * 255.0f;
    return std::pair(int(std::lround(c.r)), int(std::lround(c.g)));
  };
  EXPECT_EQ(texel_of(-0.3f, -2.0f), std::pair(0, 0));
  EXPECT_EQ(texel_of(1.7f, 1.0f), std::pair(6, 4));                     // floor(5) = 5, held to 4
  EXPECT_EQ(texel_of(0.5f, 0.5f), std::pair(3, 2));                     // inside, as repeat
  EXPECT_EQ(sample_gl_nearest(t, {1.0f, 1.0f}), to_float(t.at(0, 4)));  // repeat: back to 0
  // Bilinear at u = 0 on the 2 x 2 texture's top row: repeat blends in the wrapped texel, clamp
  // the edge texel with itself. The notes' nearest below v = 0 keeps the bottom row.
  const Image two = two_by_two();
  expect_colour(sample_bilinear(two, {0.0f, 0.75f}, TextureWrap::clamp_to_edge), {1, 0, 0});
  expect_colour(sample_nearest(two, {0.1f, -0.4f}, TextureWrap::clamp_to_edge), {0, 0, 1});
  expect_colour(sample_nearest(two, {0.1f, -0.4f}), {1, 0, 0});  // repeat: v = 0.6, top row
}
