// Texture lookups for the CPU pipelines. Texture coordinates as in OBJ: (0, 0) is the image's
// bottom left, (1, 1) its top right; outside [0, 1] they repeat.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image.h"

namespace pipediff {

// notes 3.3.1 as the course code does it: texel (floor(u W), floor((1 - v) H)), nearest.
glm::vec3 sample_nearest(const Image& texture, glm::vec2 uv);

}  // namespace pipediff
