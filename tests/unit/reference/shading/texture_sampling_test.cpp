// Texture lookups, nearest and bilinear, worked by hand on a 2 x 2 texture.
#include <gtest/gtest.h>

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
  expect_colour(sample_texture(t, {0.5f, 0.5f}, TextureFilter::gl_nearest), {1, 1, 1});
}
