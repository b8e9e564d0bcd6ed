// The notes' projection (3.4) as GL clip coordinates, shared by both GL pipelines and by
// cpu-raster's `transform=matrix` rule. For camera-space (x, y, z):
//   w = f - z (f + |z| in front of the camera), clip x = 2 k x / W + w / W,
//   clip y = 2 k y / H - w / H with k = f * pixels_per_unit,
// which puts the notes' pixel coordinate (an integer at a pixel's centre) on GL's pixel centre
// (half-integers). Depth: clip z = a z + b of depth_range.h.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "scene/scene.h"

namespace pipediff {

struct ClipMapping {
  float focal_length, k;
  glm::vec2 viewport;
  float depth_a, depth_b;
};
ClipMapping clip_mapping(const Scene& scene, int width, int height);

// The mapping above as the matrix GL multiplies camera space by (GL_PROJECTION).
glm::mat4 projection_matrix(const ClipMapping& mapping);

// World to clip space in one matrix, projection times world-to-camera, multiplied in float as
// Mesa multiplies GL_PROJECTION by GL_MODELVIEW.
glm::mat4 model_view_projection(const Scene& scene, const ClipMapping& mapping);

}  // namespace pipediff
