// The GL clip mapping (clip_space.h) against the notes' projection (3.4) computed by hand in
// double precision: the matrix, the divide by w and the viewport land every point where the
// notes' formula does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/clip_space.h"
#include "pipeline/depth_range.h"
#include "scene/camera.h"

using namespace pipediff;

namespace {

Scene scene_with_camera(glm::vec3 position, glm::vec3 target) {
  Scene scene;
  scene.camera.position = position;
  look_at(scene.camera, target);
  scene.camera.focal_length = 2.0f;
  scene.camera.plane_height = 1.5f;
  Mesh mesh;  // corners that set the depth range: 1 and 20 units in front
  mesh.positions = {
      target + glm::normalize(position - target) * (glm::length(position - target) - 1.0f), target,
      target - glm::normalize(position - target) * 15.0f};
  mesh.triangles.push_back({{Corner{0}, Corner{1}, Corner{2}}, -1});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  return scene;
}

}  // namespace

TEST(ClipSpace, MatrixDivideAndViewportLandWhereTheNotesProjectionDoes) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
  const int width = 640, height = 480;
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 position{coordinate(random), coordinate(random), 8.0f + coordinate(random)};
    const Scene scene = scene_with_camera(position, glm::vec3(0.0f));
    const ClipMapping mapping = clip_mapping(scene, width, height);
    const glm::mat4 mvp = model_view_projection(scene, mapping);
    const glm::vec3 world{coordinate(random), coordinate(random), coordinate(random)};

    // notes 2.3 and 3.4 by hand: camera space (p - position) C, u = f x / (f + |z|), pixel =
    // centre + (height / plane height) u, y down.
    const Camera& camera = scene.camera;
    double c[3];
    for (int axis = 0; axis < 3; ++axis) {
      c[axis] = 0.0;
      for (int k = 0; k < 3; ++k)
        c[axis] += double(world[k] - camera.position[k]) * camera.orientation[axis][k];
    }
    ASSERT_LT(c[2], 0.0);  // in front
    const double f = camera.focal_length, scale = height / double(camera.plane_height);
    const double px = width / 2.0 + scale * f * c[0] / (f + std::abs(c[2]));
    const double py = height / 2.0 - scale * f * c[1] / (f + std::abs(c[2]));

    const glm::vec4 clip = mvp * glm::vec4(world, 1.0f);
    const double x_window = (clip.x / clip.w) * width / 2.0 + width / 2.0;
    const double y_window = (clip.y / clip.w) * height / 2.0 + height / 2.0;
    EXPECT_NEAR(x_window - 0.5, px, 2e-3);
    EXPECT_NEAR(height - y_window - 0.5, py, 2e-3);
    EXPECT_NEAR(clip.w, f - c[2], 1e-4);  // w = f + |z|
    const DepthMapping depth = depth_mapping(scene_depth_range(scene), camera.focal_length);
    EXPECT_NEAR(0.5 * clip.z / clip.w + 0.5, window_depth(depth, float(f), float(c[2])), 1e-5);
  }
}

TEST(DepthRange, EveryVertexDrawnSetsItLinesAndPointsToo) {
  // A camera at the origin looking down -z; vertices 3 to 12 units in front. The range is half
  // the nearest to twice the farthest: [1.5, 24] by hand, whichever primitives hold them.
  Scene scene = scene_with_camera({0, 0, 0}, {0, 0, -1});
  Mesh& mesh = scene.meshes[0];
  mesh.positions = {{0, 0, -5}, {1, 0, -5}, {0, 1, -5}, {0, 0, -3}, {2, 1, -12}, {1, 1, -7}};
  mesh.triangles = {{{Corner{0}, Corner{1}, Corner{2}}, -1}};
  auto expect_range = [&](float nearest, float farthest) {
    const DepthRange range = scene_depth_range(scene);
    EXPECT_FLOAT_EQ(range.near_distance, 0.5f * nearest);
    EXPECT_FLOAT_EQ(range.far_distance, 2.0f * farthest);
  };
  expect_range(5.0f, 5.0f * 1.001f);  // the triangle alone: no range of zero width
  mesh.lines = {{3, 4}};
  expect_range(3.0f, 12.0f);
  mesh.triangles.clear();  // lines alone
  expect_range(3.0f, 12.0f);
  mesh.lines.clear();
  mesh.points = {5};  // a point alone
  expect_range(7.0f, 7.0f * 1.001f);
}
