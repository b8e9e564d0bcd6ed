// notes 3.4 and 3.5: camera space to pixel space, depth and culling. Pixel space has its
// origin at the top left, x to the right, y down; integer coordinates are pixel centres (a
// vertex at x = 3.4 lands in pixel 3: the notes round, they do not sample pixel centres).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/camera.h"
#include "scene/scene.h"

namespace pipediff {

struct ImagePlane {
  float focal_length = 1.0f;     // f of notes 3.4
  float pixels_per_unit = 1.0f;  // image-plane units to pixels
  glm::vec2 centre{0.0f};        // half the image's width and height
};

ImagePlane image_plane(const Camera& camera, int width, int height);

// notes 3.4: (u, v, f) = f (x, y, f + |z|) / (f + |z|); then y is inverted and the result
// moved by half the image size. The centre of projection is f behind the camera position.
glm::vec2 project_to_pixel(glm::vec3 camera_space, const ImagePlane& plane);

// notes 3.4.1: depth is 1 / |z|; larger is nearer, 0 is infinitely far.
float inverse_depth(glm::vec3 camera_space);

}  // namespace pipediff
