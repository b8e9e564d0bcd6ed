// Pixel coordinates to whole pixels as the notes' code does it: round to the nearest integer
// (halves away from zero). Clamped first so that a vertex projected absurdly far away (one just
// in front of the camera) cannot overflow the integer.
#pragma once

#include <algorithm>
#include <cmath>

namespace pipediff {

inline long long round_to_pixel(float v) {
  constexpr double limit = 1e15;
  return std::llround(std::clamp(double(v), -limit, limit));
}

}  // namespace pipediff
