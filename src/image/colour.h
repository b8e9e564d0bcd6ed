// Colour representations of notes 1.2: float RGB in [0, 1] as in .mtl files, 8-bit RGBA, and
// the 32-bit ARGB packing of 1.2.1.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "base/always_inline.h"

namespace pipediff {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};
static_assert(sizeof(Rgba8) == 4, "pixels are read and written as packed RGBA bytes");

// notes 1.2.1: c = (a << 24) + (r << 16) + (g << 8) + b
constexpr std::uint32_t pack_argb(Rgba8 c) {
  return (std::uint32_t(c.a) << 24) + (std::uint32_t(c.r) << 16) + (std::uint32_t(c.g) << 8) +
         std::uint32_t(c.b);
}

constexpr Rgba8 unpack_argb(std::uint32_t c) {
  return {std::uint8_t(c >> 16), std::uint8_t(c >> 8), std::uint8_t(c), std::uint8_t(c >> 24)};
}

// Clamp to [0, 1]; NaN becomes 0 rather than undefined behaviour in the conversion.
inline float saturate(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Float colour to 8 bits the way the notes' course code does it: clamp to [0, 1], scale by
// 255 and truncate towards zero (an int conversion). The `gl` rule rounds instead. Inline: the
// rasterisers convert every pixel.
PIPEDIFF_ALWAYS_INLINE Rgba8 to_rgba8_truncate(glm::vec3 colour) {
  return {std::uint8_t(saturate(colour.r) * 255.0f), std::uint8_t(saturate(colour.g) * 255.0f),
          std::uint8_t(saturate(colour.b) * 255.0f), 255};
}

// The `gl` colour rule: clamp to [0, 1], scale by 255, round to nearest with halves to even
// (GLSL's roundEven; llvmpipe's conversion of normalised colours).
PIPEDIFF_ALWAYS_INLINE Rgba8 to_rgba8_round_even(glm::vec3 colour) {
  // nearbyint rounds halves to even in the default floating-point environment.
  auto channel = [](float v) { return std::uint8_t(std::nearbyint(saturate(v) * 255.0f)); };
  return {channel(colour.r), channel(colour.g), channel(colour.b), 255};
}

// 8 bits to float in [0, 1], as GL converts a normalised byte: c times 1/255 (llvmpipe's texel
// fetch, lp_build_unsigned_norm_to_float). c / 255 is a float step away for 126 of the 256 bytes,
// a step of 255 wherever the colour lit from it lands on a rounding tie.
PIPEDIFF_ALWAYS_INLINE glm::vec3 to_float(Rgba8 c) {
  return glm::vec3(c.r, c.g, c.b) * (1.0f / 255.0f);
}

}  // namespace pipediff
