// The straight line from x to y: x + t (y - x), for the values a surface carries (floats and glm
// vectors). notes 3.1's interpolation steps along it (raster/interpolation.h), and the fragment
// stage mixes whole sets of attributes with it (surface_shading.h), so it sits below both.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace pipediff {

inline float lerp(float x, float y, float t) { return x + t * (y - x); }
inline glm::vec2 lerp(glm::vec2 x, glm::vec2 y, float t) { return x + t * (y - x); }
inline glm::vec3 lerp(glm::vec3 x, glm::vec3 y, float t) { return x + t * (y - x); }

}  // namespace pipediff
