// The `gl` lines rule for points: a point of side `size` (glPointSize) as Mesa 22.3's llvmpipe
// draws it (src/gallium/drivers/llvmpipe/lp_setup_point.c, try_setup_point, its quad path). GL
// 3.2's core profile draws every point as a square of that side centred on it (GL 4.6, section
// 14.4: the pixels whose centres lie inside); only compatibility contexts keep GL 2.1's rule of
// the pixels around the one holding the point, and gl-fixed turns GL_POINT_SPRITE on to draw
// squares too. llvmpipe snaps the square's lower left corner, (x - size/2, y - size/2) measured
// from pixel centres, to 1/256 pixel (util_iround: halves away from zero) and covers the pixels
// whose centres are at or past it and before the opposite edge: `size` of them each way. So a
// point of size 1 at x = 163.0015 lands in pixel 162: the square's left edge, 162.5015, snaps to
// 162.5, pixel 162's centre, which a left edge keeps; GL 2.1's rule takes pixel 163.
//
// Before that, the draw module drops a point whose centre is outside the view volume
// (draw_pipe_clip.c, clip_point: GL's state tracker asks for no guard band for points), even
// where its square would reach into the image.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

#include "raster/llvmpipe/lines.h"

namespace pipediff {

// The lower left pixel (x, y from GL's window origin, y up) of the size x size pixels that a point
// at `window` covers.
inline glm::ivec2 gl_point_pixel(glm::vec2 window, int size = 1) {
  using gl_lines_detail::subpixel_snap;
  constexpr std::int64_t one = 256;
  const std::int64_t half_width = one * size / 2;  // fixed_width / 2, fixed_width = size << 8
  const std::int64_t x0 = subpixel_snap(window.x - 0.5f) - half_width;
  const std::int64_t y0 = subpixel_snap(window.y - 0.5f) - half_width;
  // bbox.x0 = (x0 + FIXED_ONE - 1) >> FIXED_ORDER: the first centre at or right of the edge
  // (bottom_edge_rule is off under GL's rasteriser state, as for lines).
  return {int((x0 + one - 1) >> 8), int((y0 + one - 1) >> 8)};
}

}  // namespace pipediff
