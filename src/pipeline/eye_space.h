// GL's eye coordinates, where fixed-function GL lights a vertex (GL 2.1, 2.14.1), for the
// `transform=matrix` rule: the model-view matrix (world_to_camera_matrix, the GL_MODELVIEW that
// world-space vertices are drawn with) takes vertices, normals and lights there, the eye sits at
// the origin. It is the notes' lighting (5) in other coordinates, the same mathematics; in float
// the product rounds each position to its magnitude, so far from the origin it rounds away what
// lighting a small model needs (a model 1e-3 across at 1e3 loses a tenth of itself), where world
// space, in which the difference of two nearby floats is exact, keeps it. GL's pictures show it,
// and so must a pipeline that follows GL.
#pragma once

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pipediff {

// Model-view times a world point as Mesa computes it, for vertices (the fixed-function program's
// MUL and MADs by column) and for lights (glLightfv's transform): x m0 + y m1 + z m2 + m3, summed
// from the left, unfused.
// Inline: the vertex stage takes every corner there.
inline glm::vec3 eye_point(const glm::mat4& world_to_eye, glm::vec3 world) {
  const glm::mat4& m = world_to_eye;
  return glm::vec3(((m[0] * world.x + m[1] * world.y) + m[2] * world.z) + m[3]);
}

// What normals are multiplied by: the inverse transpose of the model-view's 3x3.
glm::mat3 eye_normal_matrix(const glm::mat4& world_to_eye);

// The lights with their positions in eye coordinates.
std::vector<Light> eye_lights(const std::vector<Light>& lights, const glm::mat4& world_to_eye);

// One camera's eye coordinates, for what is lit there: world points and normals taken there as
// they are lit (a face's normal and centroid are made in world space first, as the GL pipelines
// make them for GL).
class EyeSpace {
 public:
  explicit EyeSpace(const glm::mat4& world_to_eye)
      : world_to_eye_(world_to_eye), normal_matrix_(eye_normal_matrix(world_to_eye)) {}
  glm::vec3 point(glm::vec3 world) const { return eye_point(world_to_eye_, world); }
  glm::vec3 normal(glm::vec3 world) const { return normal_matrix_ * world; }

 private:
  glm::mat4 world_to_eye_;
  glm::mat3 normal_matrix_;
};

}  // namespace pipediff
