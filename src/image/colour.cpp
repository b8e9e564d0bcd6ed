// Float and 8-bit colour conversions (notes 1.2).
#include "image/colour.h"

#include <cmath>

namespace pipediff {

namespace {

// Clamp to [0, 1]; NaN becomes 0 rather than undefined behaviour in the conversion.
float saturate(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

}  // namespace

Rgba8 to_rgba8_truncate(glm::vec3 colour) {
  return {std::uint8_t(saturate(colour.r) * 255.0f), std::uint8_t(saturate(colour.g) * 255.0f),
          std::uint8_t(saturate(colour.b) * 255.0f), 255};
}

Rgba8 to_rgba8_round_even(glm::vec3 colour) {
  // nearbyint rounds halves to even in the default floating-point environment.
  auto channel = [](float v) { return std::uint8_t(std::nearbyint(saturate(v) * 255.0f)); };
  return {channel(colour.r), channel(colour.g), channel(colour.b), 255};
}

glm::vec3 to_float(Rgba8 c) { return glm::vec3(c.r, c.g, c.b) / 255.0f; }

}  // namespace pipediff
