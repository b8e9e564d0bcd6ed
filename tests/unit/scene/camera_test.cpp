// notes 2: rotation matrices, look-at and world-to-camera against GLM's independent versions.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/transform.hpp>

#include "scene/camera.h"

using namespace pipediff;

namespace {

void expect_near(const glm::mat3& a, const glm::mat3& b, float tolerance = 1e-5f) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

}  // namespace

TEST(Camera, RotationMatricesMatchGlmAntiClockwiseRotations) {
  for (float degrees : {-135.0f, -30.0f, 0.0f, 17.0f, 90.0f, 200.0f}) {
    const float t = glm::radians(degrees);
    expect_near(rotation_x(t), glm::mat3(glm::rotate(t, glm::vec3(1, 0, 0))));
    expect_near(rotation_y(t), glm::mat3(glm::rotate(t, glm::vec3(0, 1, 0))));
    expect_near(rotation_z(t), glm::mat3(glm::rotate(t, glm::vec3(0, 0, 1))));
  }
}

TEST(Camera, RotationOfAQuarterTurnByHand) {
  // Anti-clockwise about z: x goes to y. About x: y goes to z. About y: z goes to x.
  expect_near(rotation_z(glm::radians(90.0f)) * glm::vec3(1, 0, 0), {0, 1, 0});
  expect_near(rotation_x(glm::radians(90.0f)) * glm::vec3(0, 1, 0), {0, 0, 1});
  expect_near(rotation_y(glm::radians(90.0f)) * glm::vec3(0, 0, 1), {1, 0, 0});
}

TEST(Camera, LookAtGivesTheBasisOfGlmLookAt) {
  // glm::lookAt's rows are the camera's right, up and backward axes: the notes' r, u and f.
  const glm::vec3 targets[] = {{0, 0, 0}, {1, 2, 3}, {-4, 0.5f, 2}};
  const glm::vec3 positions[] = {{0, 0, 5}, {3, 4, -2}, {0.1f, -3, 0.2f}};
  for (glm::vec3 target : targets) {
    for (glm::vec3 position : positions) {
      const glm::mat4 view = glm::lookAt(position, target, glm::vec3(0, 1, 0));
      const glm::mat3 c = look_at_orientation(position, target);
      for (int axis = 0; axis < 3; ++axis) {
        expect_near(c[axis], glm::vec3(view[0][axis], view[1][axis], view[2][axis]));
      }
    }
  }
}

TEST(Camera, LookAtStraightDownStaysOrthonormal) {
  const glm::mat3 c = look_at_orientation({0, 5, 0}, {0, 0, 0});
  expect_near(glm::transpose(c) * c, glm::mat3(1.0f));
  expect_near(c[2], {0, 1, 0});
}

TEST(Camera, WorldToCameraMatchesGlmViewMatrix) {
  Camera camera;
  camera.position = {3, 4, -2};
  look_at(camera, {1, 2, 3});
  const glm::mat4 view = glm::lookAt(camera.position, glm::vec3(1, 2, 3), glm::vec3(0, 1, 0));
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 2, 3), glm::vec3(-5, 7, 9)}) {
    expect_near(world_to_camera(camera, p), glm::vec3(view * glm::vec4(p, 1.0f)), 1e-4f);
    expect_near(glm::vec3(world_to_camera_matrix(camera) * glm::vec4(p, 1.0f)),
                glm::vec3(view * glm::vec4(p, 1.0f)), 1e-4f);
  }
}

TEST(Camera, HomogeneousMatricesAreInverses) {
  Camera camera;
  camera.position = {1, -2, 7};
  look_at(camera, {0, 1, 0});
  const glm::mat4 to_world = camera_to_world_matrix(camera);
  // notes 2.4: [r u f | position] with a 0 0 0 1 bottom row.
  expect_near(glm::vec3(to_world[3]), camera.position);
  EXPECT_FLOAT_EQ(to_world[3][3], 1.0f);
  EXPECT_FLOAT_EQ(to_world[0][3], 0.0f);
  const glm::mat4 product = world_to_camera_matrix(camera) * to_world;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
}

TEST(Camera, CameraLooksDownMinusZ) {
  // notes 3.4.1: +z points into the camera, so the point looked at has negative z.
  Camera camera;
  camera.position = {2, 1, 5};
  look_at(camera, {0, 0, 0});
  const glm::vec3 target = world_to_camera(camera, {0, 0, 0});
  EXPECT_NEAR(target.x, 0.0f, 1e-5f);
  EXPECT_NEAR(target.y, 0.0f, 1e-5f);
  EXPECT_NEAR(target.z, -std::sqrt(30.0f), 1e-5f);
}

TEST(Camera, OrbitAQuarterTurnByHand) {
  Camera camera;
  camera.position = {0, 1, 5};
  orbit(camera, {0, 1, 0}, glm::radians(90.0f));
  // R_y(90) takes (0, 0, 5) to (5, 0, 0); the camera then faces the centre along -x.
  expect_near(camera.position, {5, 1, 0}, 1e-5f);
  expect_near(camera.orientation[2], {1, 0, 0}, 1e-5f);
}
