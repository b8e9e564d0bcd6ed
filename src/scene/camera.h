// The camera of notes 2: rotation matrices (2.1), orientation C = [r u f] and look-at (2.2),
// world to camera space (2.3) and the homogeneous 4x4 form (2.4). Angles are in radians here;
// scene files give degrees. Camera space: +x right, +y up, +z into the camera (it looks down -z).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pipediff {

// notes 2.1: anti-clockwise rotations about the x, y and z axes.
glm::mat3 rotation_x(float radians);
glm::mat3 rotation_y(float radians);
glm::mat3 rotation_z(float radians);

// notes 2.2.1: forward = position - target (from the point to the camera), right = (0, 1, 0) x
// forward, up = forward x right, each normalised. Looking straight up or down makes the first
// cross product vanish; then right falls back to the world x axis.
glm::mat3 look_at_orientation(glm::vec3 position, glm::vec3 target);
void look_at(Camera& camera, glm::vec3 target);

// Moves the camera about `centre` by `radians` around the world y axis (anti-clockwise seen
// from above) and turns it to look at the centre again.
void orbit(Camera& camera, glm::vec3 centre, float radians);

// notes 2.3: translate by -position, then right-multiply the row vector by C.
glm::vec3 world_to_camera(const Camera& camera, glm::vec3 world);

// notes 2.4: [C | position] with a 0 0 0 1 bottom row maps camera space to world space; its
// inverse, world_to_camera_matrix, does what world_to_camera does.
glm::mat4 camera_to_world_matrix(const Camera& camera);
glm::mat4 world_to_camera_matrix(const Camera& camera);

// notes 3.5: a point at or behind the camera (z >= 0; the camera looks down -z) has no
// sensible projection. Under the notes' rule a triangle with such a vertex is dropped; every
// pipeline makes that decision with this one test.
inline bool behind_camera(glm::vec3 camera_space) { return camera_space.z >= 0.0f; }

// notes 3.4: the image plane's scale in pixels per world unit for an image `height` pixels tall.
float pixels_per_unit(const Camera& camera, int height);

}  // namespace pipediff
