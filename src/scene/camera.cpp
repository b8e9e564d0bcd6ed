// notes 2: camera rotation, orientation, look-at and the world-to-camera transform.
#include "scene/camera.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace pipediff {

// glm matrices are indexed [column][row]; each matrix is written out column by column.
glm::mat3 rotation_x(float t) {
  const float c = std::cos(t), s = std::sin(t);
  return glm::mat3(1, 0, 0,  //
                   0, c, s,  //
                   0, -s, c);
}

glm::mat3 rotation_y(float t) {
  const float c = std::cos(t), s = std::sin(t);
  return glm::mat3(c, 0, -s,  //
                   0, 1, 0,   //
                   s, 0, c);
}

glm::mat3 rotation_z(float t) {
  const float c = std::cos(t), s = std::sin(t);
  return glm::mat3(c, s, 0,   //
                   -s, c, 0,  //
                   0, 0, 1);
}

glm::mat3 look_at_orientation(glm::vec3 position, glm::vec3 target) {
  const glm::vec3 forward = glm::normalize(position - target);
  glm::vec3 right = glm::cross(glm::vec3(0, 1, 0), forward);
  if (glm::length(right) < 1e-6f) right = glm::vec3(1, 0, 0);
  right = glm::normalize(right);
  const glm::vec3 up = glm::normalize(glm::cross(forward, right));
  return glm::mat3(right, up, forward);
}

void look_at(Camera& camera, glm::vec3 target) {
  camera.orientation = look_at_orientation(camera.position, target);
}

void orbit(Camera& camera, glm::vec3 centre, float radians) {
  camera.position = centre + rotation_y(radians) * (camera.position - centre);
  look_at(camera, centre);
}

glm::vec3 world_to_camera(const Camera& camera, glm::vec3 world) {
  return (world - camera.position) * camera.orientation;
}

glm::mat4 camera_to_world_matrix(const Camera& camera) {
  glm::mat4 m(camera.orientation);
  m[3] = glm::vec4(camera.position, 1.0f);
  return m;
}

glm::mat4 world_to_camera_matrix(const Camera& camera) {
  // The inverse of [C | p] for orthonormal C: [C^T | -C^T p].
  const glm::mat3 ct = glm::transpose(camera.orientation);
  glm::mat4 m(ct);
  m[3] = glm::vec4(-(ct * camera.position), 1.0f);
  return m;
}

float pixels_per_unit(const Camera& camera, int height) {
  return float(height) / camera.plane_height;
}

}  // namespace pipediff
