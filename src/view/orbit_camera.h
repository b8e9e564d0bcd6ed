// The window's camera: notes 2's orbit about the look-at point (camera.h's orbit about the world
// y axis for a sideways drag; a tilt about the camera's own right axis for an upward one), pan
// and dolly, each ending in notes 2.2's look-at, and a reset to the scene's own camera.
#pragma once

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pipediff {

class OrbitCamera {
 public:
  // `target`: the point to orbit about. The scene's camera is kept as it is until the first move.
  OrbitCamera(const Camera& initial, glm::vec3 target);

  // Yaw about the world y axis through the target (anti-clockwise seen from above), then pitch
  // about the camera's right axis, held short of straight up or down (where look-at has no up).
  void orbit(float yaw_radians, float pitch_radians);
  // Moves camera and target together along the camera's right and up axes, in world units.
  void pan(float right, float up);
  // The distance to the target times `factor` (> 1 moves away), kept above a thousandth of the
  // first distance.
  void dolly(float factor);
  void reset();
  // Puts the camera at `camera`, looking at `target` (the worst-view search's views).
  void place(const Camera& camera, glm::vec3 target);

  const Camera& camera() const { return camera_; }
  glm::vec3 target() const { return target_; }
  float distance() const;
  bool moved() const { return moved_; }

  // The point a camera looks at: its view axis's closest approach to `centre`, so that orbiting
  // keeps the picture's centre where it is.
  static glm::vec3 look_at_point(const Camera& camera, glm::vec3 centre);

 private:
  void orbit_about_y(float radians);

  Camera initial_, camera_;
  glm::vec3 initial_target_, target_;
  bool moved_ = false;
};

}  // namespace pipediff
