// Orbit, pan, dolly and reset, each ending in notes 2.2's look-at.
#include "view/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"

namespace pipediff {

OrbitCamera::OrbitCamera(const Camera& initial, glm::vec3 target)
    : initial_(initial), camera_(initial), initial_target_(target), target_(target) {}

float OrbitCamera::distance() const { return glm::length(camera_.position - target_); }

glm::vec3 OrbitCamera::look_at_point(const Camera& camera, glm::vec3 centre) {
  // notes 2.2: the camera looks down -forward, forward being C's third column.
  const glm::vec3 view = -camera.orientation[2];
  const float along = std::max(glm::dot(centre - camera.position, view), 1e-3f);
  return camera.position + along * view;
}

void OrbitCamera::orbit(float yaw_radians, float pitch_radians) {
  if (yaw_radians != 0.0f) orbit_about_y(yaw_radians);
  if (pitch_radians != 0.0f) {
    const glm::vec3 offset = camera_.position - target_;
    const float length = glm::length(offset);
    // The elevation of the camera above the target's horizon, kept within +-88 degrees.
    const float elevation = std::asin(std::clamp(offset.y / length, -1.0f, 1.0f));
    const float limit = glm::radians(88.0f);
    const float turn = std::clamp(elevation + pitch_radians, -limit, limit) - elevation;
    const glm::vec3 right = camera_.orientation[0];
    const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), -turn, right);
    camera_.position = target_ + glm::vec3(tilt * glm::vec4(offset, 0.0f));
    look_at(camera_, target_);
  }
  moved_ = true;
}

void OrbitCamera::orbit_about_y(float radians) { pipediff::orbit(camera_, target_, radians); }

void OrbitCamera::pan(float right, float up) {
  const glm::vec3 shift = right * camera_.orientation[0] + up * camera_.orientation[1];
  camera_.position += shift;
  target_ += shift;
  moved_ = true;
}

void OrbitCamera::dolly(float factor) {
  const glm::vec3 offset = camera_.position - target_;
  const float initial = glm::length(initial_.position - initial_target_);
  const float length = std::max(glm::length(offset) * factor, initial * 1e-3f);
  camera_.position = target_ + offset * (length / glm::length(offset));
  moved_ = true;
}

void OrbitCamera::place(const Camera& camera, glm::vec3 target) {
  camera_ = camera;
  target_ = target;
  moved_ = true;
}

void OrbitCamera::reset() {
  camera_ = initial_;
  target_ = initial_target_;
  moved_ = false;
}

}  // namespace pipediff
