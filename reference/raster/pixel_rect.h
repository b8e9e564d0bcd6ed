// A rectangle of pixels, [x0, x1) x [y0, y1): the part of the image a rasteriser may write (the
// whole image, or the tile a thread draws: tiles.h).
#pragma once

namespace pipediff {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(long long x, long long y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The whole of a width x height image.
inline PixelRect whole_image(int width, int height) { return {0, 0, width, height}; }

}  // namespace pipediff
