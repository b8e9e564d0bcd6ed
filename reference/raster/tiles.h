// The raster stage's tiles, as llvmpipe bins its scenes (lp_setup_tri.c, lp_scene.c): the frame
// cut into 64 x 64 pixel tiles, and for each tile the primitives whose bounds reach it. A thread
// draws a tile at a time, every primitive of its bins in scene order, so it sets up only the
// primitives that can touch its pixels and owns those pixels: the picture is the same on any
// number of threads, bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/pixel_rect.h"
#include "raster/screen_primitive.h"

namespace pipediff {

class TileGrid {
 public:
  static constexpr int tile_size = 64;
  // `point_size`: the side of an OBJ point's square, which reaches past its corner.
  TileGrid(int width, int height, int point_size);

  int count() const { return columns_ * rows_; }
  int columns() const { return columns_; }
  PixelRect rect(int tile) const;
  // The tiles [first, last] along each axis that a pixel-space box reaches.
  struct Span {
    int column0, row0, column1, row1;
    bool empty() const { return column0 > column1 || row0 > row1; }
  };
  Span tiles_reached(const ScreenPrimitive& p) const;

 private:
  int width_, height_, columns_, rows_;
  float point_reach_;  // how far a point's square reaches from its centre, in pixels
};

// One batch of primitives (a run of them in scene order) binned by tile, in compressed rows: the
// indices in batch order of those that reach tile t are entries[starts[t] .. starts[t + 1]).
class TileBins {
 public:
  // The primitives binned afresh, in the storage the last binning left.
  void bin(const TileGrid& grid, const ScreenPrimitives& primitives);

  template <class F>
  void for_each_in(int tile, F&& f) const {
    for (std::uint32_t e = starts_[tile]; e < starts_[tile + 1]; ++e) f(entries_[e]);
  }

 private:
  std::vector<std::uint32_t> starts_;
  std::vector<std::uint32_t> entries_;
  std::vector<TileGrid::Span> spans_;  // each primitive's tiles, while binning
  std::vector<std::uint32_t> next_;    // each tile's next free entry, while binning
};

}  // namespace pipediff
