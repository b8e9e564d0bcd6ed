// notes 3.4, 3.4.1, 3.5: projection of known points, depth and culling, by hand.
#include <gtest/gtest.h>

#include "pipeline/projection.h"

using namespace pipediff;

namespace {

// f = 2, 100 pixels per unit, a 200 x 100 image: the centre is (100, 50).
ImagePlane plane() {
  Camera camera;
  camera.focal_length = 2.0f;
  camera.plane_height = 1.0f;
  return image_plane(camera, 200, 100);
}

}  // namespace

TEST(Projection, KnownPointsByHand) {
  // (1, 0.5, -2): f + |z| = 4, u = 2 * 1 / 4 = 0.5, v = 2 * 0.5 / 4 = 0.25;
  // pixel x = 100 + 100 * 0.5 = 150, y = 50 - 100 * 0.25 = 25 (y inverted).
  const glm::vec2 p = project_to_pixel({1, 0.5f, -2}, plane());
  EXPECT_FLOAT_EQ(p.x, 150.0f);
  EXPECT_FLOAT_EQ(p.y, 25.0f);
  // On the axis: the image centre, whatever the depth.
  const glm::vec2 c = project_to_pixel({0, 0, -17}, plane());
  EXPECT_FLOAT_EQ(c.x, 100.0f);
  EXPECT_FLOAT_EQ(c.y, 50.0f);
  // (-3, -1, -10): f + |z| = 12, u = -0.5, v = -1/6: x = 50, y = 50 + 16.667.
  const glm::vec2 q = project_to_pixel({-3, -1, -10}, plane());
  EXPECT_FLOAT_EQ(q.x, 50.0f);
  EXPECT_NEAR(q.y, 50.0f + 100.0f / 6.0f, 1e-4f);
}

TEST(Projection, FartherPointsMoveTowardsTheCentre) {
  const float near_x = project_to_pixel({1, 0, -1}, plane()).x;
  const float far_x = project_to_pixel({1, 0, -5}, plane()).x;
  EXPECT_GT(near_x, far_x);
  EXPECT_GT(far_x, 100.0f);
}

TEST(Projection, InverseDepthOrdersNearerLarger) {
  EXPECT_FLOAT_EQ(inverse_depth({0, 0, -4}), 0.25f);
  EXPECT_FLOAT_EQ(inverse_depth({3, 1, -0.5f}), 2.0f);
  EXPECT_GT(inverse_depth({0, 0, -1}), inverse_depth({0, 0, -2}));
}

TEST(Projection, BehindTheCamera) {
  EXPECT_TRUE(behind_camera({0, 0, 0.1f}));
  EXPECT_TRUE(behind_camera({0, 0, 0.0f}));  // on the camera's plane: no finite 1/|z|
  EXPECT_FALSE(behind_camera({5, 5, -0.1f}));
}
