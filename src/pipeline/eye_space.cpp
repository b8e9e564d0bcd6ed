// GL's eye coordinates (eye_space.h).
#include "pipeline/eye_space.h"

#include <glm/matrix.hpp>

namespace pipediff {

glm::vec3 eye_point(const glm::mat4& world_to_eye, glm::vec3 world) {
  const glm::mat4& m = world_to_eye;
  return glm::vec3(((m[0] * world.x + m[1] * world.y) + m[2] * world.z) + m[3]);
}

glm::mat3 eye_normal_matrix(const glm::mat4& world_to_eye) {
  return glm::transpose(glm::inverse(glm::mat3(world_to_eye)));
}

std::vector<Light> eye_lights(const std::vector<Light>& lights, const glm::mat4& world_to_eye) {
  std::vector<Light> eye = lights;
  for (Light& light : eye) light.position = eye_point(world_to_eye, light.position);
  return eye;
}

}  // namespace pipediff
