// notes 3.4, 3.4.1 and 3.5.
#include "pipeline/projection.h"

#include <cmath>

#include "scene/camera.h"

namespace pipediff {

ImagePlane image_plane(const Camera& camera, int width, int height) {
  return {camera.focal_length, pixels_per_unit(camera, height),
          glm::vec2(float(width) / 2.0f, float(height) / 2.0f)};
}

glm::vec2 project_to_pixel(glm::vec3 p, const ImagePlane& plane) {
  const float f = plane.focal_length;
  const float u = f * p.x / (f + std::abs(p.z));
  const float v = f * p.y / (f + std::abs(p.z));
  return {plane.centre.x + plane.pixels_per_unit * u, plane.centre.y - plane.pixels_per_unit * v};
}

float inverse_depth(glm::vec3 p) { return 1.0f / std::abs(p.z); }

}  // namespace pipediff
