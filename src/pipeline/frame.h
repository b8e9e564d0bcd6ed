// Frame: what every pipeline returns. RGBA8 colour with a top-left origin, the depth value the
// pipeline resolved per pixel (its own sense: 1/|z| for the notes, larger is nearer), and the
// scene-wide index of the primitive that won each pixel.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "image/colour.h"
#include "image/image.h"

namespace pipediff {

// What drew a frame: for GL pipelines the platform and the GL strings; for CPU ones the
// renderer's name only.
struct DeviceInfo {
  std::string platform;  // "cpu", "egl surfaceless", "egl device", "osmesa"
  std::string vendor, renderer, version;
};

struct Frame {
  static constexpr std::uint32_t no_primitive = std::numeric_limits<std::uint32_t>::max();

  int width = 0;
  int height = 0;
  std::vector<Rgba8> colour;
  std::vector<float> depth;
  std::vector<std::uint32_t> primitive;
  DeviceInfo device;

  Frame() = default;
  Frame(int w, int h, Rgba8 background, float far_depth)
      : width(w),
        height(h),
        colour(std::size_t(w) * h, background),
        depth(std::size_t(w) * h, far_depth),
        primitive(std::size_t(w) * h, no_primitive) {}

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  Image image() const {
    Image out;
    out.width = width;
    out.height = height;
    out.pixels = colour;
    return out;
  }
};

}  // namespace pipediff
