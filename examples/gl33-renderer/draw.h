// Drawing the geometry with OpenGL 3.3 core into a framebuffer object and reading it back: the
// colour, and the primitive id of every pixel (an integer attachment).
#pragma once

#include <cstdint>
#include <vector>

#include "export_file.h"
#include "geometry.h"
#include "images.h"

namespace gl33 {

struct Drawn {
  Picture colour;                  // rows from the top
  std::vector<std::uint32_t> ids;  // rows from the top; no_id where nothing was drawn
  static constexpr std::uint32_t no_id = 0xFFFFFFFFu;
};

// Needs a current GL 3.3 core context. Throws Failure on a GL error or a shader that fails.
Drawn draw(const Export& scene, const Geometry& geometry);

}  // namespace gl33
