// Binning: which tiles each primitive may draw into.
#include "raster/tiles.h"

#include <algorithm>
#include <cmath>

namespace pipediff {

TileGrid::TileGrid(int width, int height, int point_size)
    : width_(width),
      height_(height),
      columns_((width + tile_size - 1) / tile_size),
      rows_((height + tile_size - 1) / tile_size),
      point_reach_(float(point_size) * 0.5f) {}

PixelRect TileGrid::rect(int tile) const {
  const int x0 = (tile % columns_) * tile_size, y0 = (tile / columns_) * tile_size;
  return {x0, y0, std::min(width_, x0 + tile_size), std::min(height_, y0 + tile_size)};
}

TileGrid::Span TileGrid::tiles_reached(const ScreenPrimitive& p) const {
  const int corners = p.kind == ScreenPrimitive::Kind::triangle ? 3
                      : p.kind == ScreenPrimitive::Kind::line   ? 2
                                                                : 1;
  // Each corner in pixel space, and again from GL's window coordinates (y up, centres at halves),
  // where GL's rules take it: the box holds both.
  float min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (int k = 0; k < corners; ++k) {
    const RasterVertex& c = p.corners[k];
    for (const float x : {c.pixel.x, c.window.x - 0.5f}) {
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
    }
    for (const float y : {c.pixel.y, float(height_) - 0.5f - c.window.y}) {
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
  }
  // Two pixels of margin: rounding to pixels, the rakes' rounded rows, GL's lines half a pixel
  // wide with ends moved by up to a pixel; and a point's half side. std::min and std::max pass over
  // a corner that is not a number (whose drawers draw nothing); with no corner a number, the box is
  // every tile.
  const float margin = 2.0f + (corners == 1 ? point_reach_ : 0.0f);
  auto column = [&](float x) { return int(std::clamp(x, 0.0f, float(width_ - 1))) / tile_size; };
  auto row = [&](float y) { return int(std::clamp(y, 0.0f, float(height_ - 1))) / tile_size; };
  if (std::isnan(min_x + max_x + min_y + max_y)) return {0, 0, columns_ - 1, rows_ - 1};
  if (max_x + margin < 0.0f || max_y + margin < 0.0f || min_x - margin > float(width_ - 1) ||
      min_y - margin > float(height_ - 1)) {
    return {0, 0, -1, -1};
  }
  return {column(min_x - margin), row(min_y - margin), column(max_x + margin), row(max_y + margin)};
}

void TileBins::bin(const TileGrid& grid, const ScreenPrimitives& primitives) {
  // Counted first, then placed: two passes over the primitives, no list per tile.
  starts_.assign(grid.count() + 1, 0);
  spans_.clear();
  for (const ScreenPrimitive& p : primitives) spans_.push_back(grid.tiles_reached(p));
  const int per_row = grid.columns();
  for (const TileGrid::Span& s : spans_) {
    for (int r = s.row0; r <= s.row1; ++r)
      for (int c = s.column0; c <= s.column1; ++c) ++starts_[r * per_row + c + 1];
  }
  for (std::size_t t = 1; t < starts_.size(); ++t) starts_[t] += starts_[t - 1];
  entries_.resize(starts_.back());
  next_.assign(starts_.begin(), starts_.end() - 1);
  for (std::uint32_t i = 0; i < spans_.size(); ++i) {
    const TileGrid::Span& s = spans_[i];
    for (int r = s.row0; r <= s.row1; ++r)
      for (int c = s.column0; c <= s.column1; ++c) entries_[next_[r * per_row + c]++] = i;
  }
}

}  // namespace pipediff
