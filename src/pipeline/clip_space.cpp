// The notes' projection as clip coordinates and as a matrix.
#include "pipeline/clip_space.h"

#include "pipeline/depth_range.h"
#include "scene/camera.h"

namespace pipediff {

ClipMapping clip_mapping(const Scene& scene, int width, int height) {
  const Camera& camera = scene.camera;
  const float f = camera.focal_length;
  const DepthMapping depth = depth_mapping(scene_depth_range(scene), f);
  return {f, f * pixels_per_unit(camera, height), glm::vec2(width, height), depth.a, depth.b};
}

glm::mat4 projection_matrix(const ClipMapping& c) {
  const float w = c.viewport.x, h = c.viewport.y, f = c.focal_length;
  glm::mat4 p(0.0f);  // [column][row]
  p[0][0] = 2.0f * c.k / w;
  p[2][0] = -1.0f / w;
  p[3][0] = f / w;  // clip x = 2k x / W + (f - z) / W
  p[1][1] = 2.0f * c.k / h;
  p[2][1] = 1.0f / h;
  p[3][1] = -f / h;  // clip y = 2k y / H - (f - z) / H
  p[2][2] = c.depth_a;
  p[3][2] = c.depth_b;
  p[2][3] = -1.0f;
  p[3][3] = f;  // w = f - z
  return p;
}

glm::mat4 model_view_projection(const Scene& scene, const ClipMapping& mapping) {
  return projection_matrix(mapping) * world_to_camera_matrix(scene.camera);
}

}  // namespace pipediff
