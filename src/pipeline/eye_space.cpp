// GL's eye coordinates (eye_space.h).
#include "pipeline/eye_space.h"

#include <glm/matrix.hpp>

namespace pipediff {

glm::mat3 eye_normal_matrix(const glm::mat4& world_to_eye) {
  return glm::transpose(glm::inverse(glm::mat3(world_to_eye)));
}

std::vector<Light> eye_lights(const std::vector<Light>& lights, const glm::mat4& world_to_eye) {
  std::vector<Light> eye = lights;
  for (Light& light : eye) light.position = eye_point(world_to_eye, light.position);
  return eye;
}

}  // namespace pipediff
