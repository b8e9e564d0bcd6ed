// Heatmap, cause mask and composite, drawn with text.h's font.
#include "compare/diff_pictures.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "image/colour_map.h"
#include "image/text.h"

namespace pipediff {
namespace {

constexpr Rgba8 background{24, 24, 28, 255};
constexpr Rgba8 ink{235, 235, 235, 255};
constexpr Rgba8 cause_colours[4] = {
    {40, 40, 44, 255},    // none
    {230, 50, 50, 255},   // coverage
    {240, 210, 40, 255},  // visibility
    {60, 200, 230, 255},  // shading
};

}  // namespace

// Errors on a logarithmic scale, log(1 + e) / log(1 + max): one step of 255 stays visible
// next to an error of 200.
float heat(int error, int top) {
  return std::log1p(float(error)) / std::log1p(float(std::max(1, top)));
}

namespace {

// The error map into the first rows of `out`, which is as wide as the result and at least as
// tall: the pictures with a band below are drawn in place, not copied (at 4K, 33 MB each).
void paint_error_map(const CompareResult& result, Image& out) {
  // An error is one of 256 values: each one's colour once, then a look-up per pixel.
  std::array<Rgba8, 256> colours;
  for (int e = 0; e < 256; ++e) colours[e] = viridis(heat(e, result.max_abs_overall));
  for (std::size_t i = 0; i < result.error.size(); ++i) out.pixels[i] = colours[result.error[i]];
}

void paint_cause_map(const CompareResult& result, Image& out) {
  const bool with_causes = !result.cause_map.empty();
  for (std::size_t i = 0; i < result.error.size(); ++i) {
    if (with_causes) {
      out.pixels[i] = cause_colours[int(result.cause_map[i])];
    } else {
      out.pixels[i] = result.error[i] ? ink : cause_colours[0];
    }
  }
}

}  // namespace

Image error_map(const CompareResult& result) {
  Image map(result.width, result.height);
  paint_error_map(result, map);
  return map;
}

Image error_heatmap(const CompareResult& result) {
  const int w = result.width, h = result.height, top = result.max_abs_overall;

  // The scale: a bar from 0 to the largest error, labelled at both ends.
  const int scale = w >= 256 ? 2 : 1, band = 14 * scale + 12;
  Image out(w, h + band, background);
  paint_error_map(result, out);
  const int bar_x0 = 6, bar_x1 = std::max(bar_x0 + 2, w - 6), bar_y = h + 4;
  for (int x = bar_x0; x < bar_x1; ++x) {
    fill_rect(out, x, bar_y, x + 1, bar_y + 6 * scale,
              viridis(float(x - bar_x0) / float(bar_x1 - bar_x0 - 1)));
  }
  // Ticks at 0, 1, 10 and 100 where they fit under the largest error, and the largest.
  const int tick_y = bar_y + 6 * scale + 2, span = bar_x1 - bar_x0 - 1;
  const std::string high = std::to_string(top);
  const int high_x = bar_x1 - text_width(high, scale);
  for (int tick : {1, 10, 100}) {
    const int x = bar_x0 + int(heat(tick, top) * float(span));
    const int label_width = text_width(std::to_string(tick), scale);
    if (tick >= top || x + label_width / 2 + 4 * scale > high_x) break;
    fill_rect(out, x, bar_y, x + 1, bar_y + 6 * scale, ink);
    draw_text(out, x - label_width / 2, tick_y, std::to_string(tick), ink, scale);
  }
  draw_text(out, bar_x0, tick_y, "0", ink, scale);
  draw_text(out, high_x, tick_y, high, ink, scale);
  return out;
}

Rgba8 cause_colour(Cause cause) { return cause_colours[int(cause)]; }

Image cause_map_picture(const CompareResult& result) {
  Image mask(result.width, result.height);
  paint_cause_map(result, mask);
  return mask;
}

Image cause_mask(const CompareResult& result) {
  const int w = result.width, h = result.height;
  const bool with_causes = !result.cause_map.empty();
  const int scale = w >= 384 ? 2 : 1, band = 10 * scale + 8;
  Image out(w, h + band, background);
  paint_cause_map(result, out);
  int x = 6;
  const char* names[4] = {"same", "coverage", "visibility", "shading"};
  for (int c = with_causes ? 1 : 4; c < 4; ++c) {
    fill_rect(out, x, h + 4, x + 7 * scale, h + 4 + 7 * scale, cause_colours[c]);
    draw_text(out, x + 9 * scale, h + 4, names[c], ink, scale);
    x += 9 * scale + text_width(names[c], scale) + 8 * scale;
  }
  if (!with_causes) draw_text(out, x, h + 4, "white: differs (no primitive ids)", ink, scale);
  return out;
}

Image composite(const std::vector<Panel>& panels, const std::string& figures) {
  const int gap = 8, scale = 2;
  int width = gap, height = 0;
  for (const Panel& p : panels) {
    width += p.image.width + gap;
    height = std::max(height, p.image.height);
  }
  int label_band = 0;
  for (const Panel& p : panels) label_band = std::max(label_band, text_height(p.label, scale) + 12);
  const int figures_band = text_height(figures, scale) + 14;
  Image out(width, label_band + height + figures_band, background);
  int x = gap;
  for (const Panel& p : panels) {
    draw_text(out, x, 6, p.label, ink, scale);
    for (int y = 0; y < p.image.height; ++y) {
      std::copy_n(p.image.pixels + std::size_t(y) * p.image.width, p.image.width,
                  &out.pixels[std::size_t(label_band + y) * width + x]);
    }
    x += p.image.width + gap;
  }
  draw_text(out, gap, label_band + height + 7, figures, ink, scale);
  return out;
}

}  // namespace pipediff
