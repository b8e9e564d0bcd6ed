// Heatmap, cause mask and composite, drawn with text.h's font: each worked out as a layout of
// boxes first, then drawn from it.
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

// A picture for eyes is enlarged to at least this width, which is also the least room its words
// get; enlarging stops at tallest_enlarged rows.
constexpr int readable_width = 256, tallest_enlarged = 4096;
constexpr int line_height = 12;  // stb_easy_font's, in font units

int right(const Box& box) { return box.x + box.width; }
int bottom(const Box& box) { return box.y + box.height; }

// `text` cut at each `separator`, empty parts kept: joined with it again, they give `text` back.
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == separator) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

bool every_word_fits(const std::string& text, int width, int scale) {
  for (const std::string& line : split(text, '\n')) {
    for (const std::string& word : split(line, ' ')) {
      if (text_width(word, scale) > width) return false;
    }
  }
  return true;
}

// The longest start of `word` that fits `width`, one letter at least.
std::size_t letters_that_fit(const std::string& word, int width, int scale) {
  std::size_t n = 1;
  while (n < word.size() && text_width(word.substr(0, n + 1), scale) <= width) ++n;
  return n;
}

// One paragraph (no '\n') as lines at most `width` wide: words joined while they fit. A word
// wider than the width alone is cut between letters.
void wrap_paragraph(const std::string& paragraph, int width, int scale,
                    std::vector<TextLine>& lines) {
  std::string line;
  bool started = false;
  for (const std::string& word : split(paragraph, ' ')) {
    if (started && text_width(line + ' ' + word, scale) <= width) {
      line += ' ' + word;
      continue;
    }
    if (started) lines.push_back({line, {}, scale, LineEnd::space});
    line = word;
    started = true;
    while (text_width(line, scale) > width && line.size() > 1) {
      const std::size_t n = letters_that_fit(line, width, scale);
      lines.push_back({line.substr(0, n), {}, scale, LineEnd::cut});
      line.erase(0, n);
    }
  }
  lines.push_back({line, {}, scale, LineEnd::newline});
}

TextLine word_at(const std::string& text, int x, int y, int scale) {
  return {text, {x, y, text_width(text, scale), line_height * scale}, scale, LineEnd::newline};
}

void draw_lines(Image& out, const std::vector<TextLine>& lines) {
  for (const TextLine& line : lines) {
    draw_text(out, line.box.x, line.box.y, line.text, ink, line.scale);
  }
}

// Draws width x height source pixels, colour_of(i) the i-th in row order, into `out` with their
// top left at (x0, y0), each a factor x factor block: each row is enlarged once, then copied
// down. The pictures are drawn in place, not made and copied (at 4K, 33 MB each).
template <typename ColourOf>
void paint_enlarged(Image& out, int x0, int y0, int width, int height, int factor,
                    ColourOf colour_of) {
  if (width <= 0 || height <= 0) return;
  for (int y = 0; y < height; ++y) {
    Rgba8* row = &out.at(x0, y0 + y * factor);
    for (int x = 0; x < width; ++x) {
      std::fill_n(row + x * factor, factor, colour_of(std::size_t(y) * width + x));
    }
    for (int k = 1; k < factor; ++k) {
      std::copy_n(row, std::size_t(width) * factor, &out.at(x0, y0 + y * factor + k));
    }
  }
}

}  // namespace

// Errors on a logarithmic scale, log(1 + e) / log(1 + max): one step of 255 stays visible
// next to an error of 200.
float heat(int error, int top) {
  return std::log1p(float(error)) / std::log1p(float(std::max(1, top)));
}

TextBlock wrap_text(const std::string& text, int x, int y, int width) {
  TextBlock block{{x, y, width, 0}, {}};
  if (text.empty()) return block;
  // The larger font unless a word would have to be cut in it.
  const int scale = every_word_fits(text, width, 2) ? 2 : 1;
  for (const std::string& paragraph : split(text, '\n')) {
    wrap_paragraph(paragraph, width, scale, block.lines);
  }
  int line_y = y;
  for (TextLine& line : block.lines) {
    line.box = {x, line_y, text_width(line.text, scale), line_height * scale};
    line_y += line_height * scale;
  }
  block.box.height = line_y - y;
  return block;
}

int enlargement(int width, int height) {
  if (width <= 0 || width >= readable_width) return 1;
  const int wanted = (readable_width + width - 1) / width;
  return std::max(1, std::min(wanted, tallest_enlarged / std::max(1, height)));
}

namespace {

void paint_error_map(const CompareResult& result, Image& out, int factor) {
  // An error is one of 256 values: each one's colour once, then a look-up per pixel.
  std::array<Rgba8, 256> colours;
  for (int e = 0; e < 256; ++e) colours[e] = viridis(heat(e, result.max_abs_overall));
  paint_enlarged(out, 0, 0, result.width, result.height, factor,
                 [&](std::size_t i) { return colours[result.error[i]]; });
}

void paint_cause_map(const CompareResult& result, Image& out, int factor) {
  const bool with_causes = !result.cause_map.empty();
  paint_enlarged(out, 0, 0, result.width, result.height, factor, [&](std::size_t i) {
    if (with_causes) return cause_colours[int(result.cause_map[i])];
    return result.error[i] ? ink : cause_colours[0];
  });
}

// A legend's start: the map enlarged at the top, the picture at least readable_width wide so
// that the words under it have room.
LegendLayout legend_frame(const CompareResult& result) {
  LegendLayout layout;
  layout.factor = enlargement(result.width, result.height);
  layout.map = {0, 0, result.width * layout.factor, result.height * layout.factor};
  layout.width = std::max(layout.map.width, readable_width);
  return layout;
}

// The legend's height: its lowest word or mark and a margin.
void fit_height(LegendLayout& layout) {
  int lowest = bottom(layout.map);
  for (const TextLine& word : layout.words) lowest = std::max(lowest, bottom(word.box));
  for (const Swatch& mark : layout.marks) lowest = std::max(lowest, bottom(mark.box));
  layout.height = lowest + 4;
}

// A legend's picture: its map painted by `paint_map`, then its bar, marks and words.
Image legend_picture(const CompareResult& result, const LegendLayout& layout,
                     void (*paint_map)(const CompareResult&, Image&, int)) {
  Image out(layout.width, layout.height, background);
  paint_map(result, out, layout.factor);
  const Box& bar = layout.bar;
  for (int x = bar.x; x < right(bar); ++x) {
    fill_rect(out, x, bar.y, x + 1, bottom(bar), viridis(float(x - bar.x) / float(bar.width - 1)));
  }
  for (const Swatch& mark : layout.marks) {
    fill_rect(out, mark.box.x, mark.box.y, right(mark.box), bottom(mark.box), mark.colour);
  }
  draw_lines(out, layout.words);
  return out;
}

}  // namespace

Image error_map(const CompareResult& result) {
  Image map(result.width, result.height);
  paint_error_map(result, map, 1);
  return map;
}

LegendLayout heatmap_layout(const CompareResult& result) {
  LegendLayout layout = legend_frame(result);
  const int top = result.max_abs_overall, scale = 2;
  const int bar_x0 = 6, bar_x1 = layout.width - 6, bar_y = bottom(layout.map) + 4;
  layout.bar = {bar_x0, bar_y, bar_x1 - bar_x0, 6 * scale};
  // Numbers at both ends; between them ticks at 1, 10 and 100 under the largest error, each
  // where its number keeps 4 font units from its neighbours.
  const int number_y = bottom(layout.bar) + 2, span = layout.bar.width - 1;
  if (top == 0) {  // a scale from 0 to 0 says nothing
    layout.words.push_back(word_at("no difference", bar_x0, number_y, scale));
    fit_height(layout);
    return layout;
  }
  const std::string high = std::to_string(top);
  const TextLine high_word = word_at(high, bar_x1 - text_width(high, scale), number_y, scale);
  layout.words.push_back(word_at("0", bar_x0, number_y, scale));
  for (int tick : {1, 10, 100}) {
    if (tick >= top) break;
    const int x = bar_x0 + int(heat(tick, top) * float(span));
    const std::string number = std::to_string(tick);
    const TextLine word = word_at(number, x - text_width(number, scale) / 2, number_y, scale);
    if (word.box.x < right(layout.words.back().box) + 4 * scale ||
        right(word.box) + 4 * scale > high_word.box.x) {
      continue;
    }
    layout.marks.push_back({{x, bar_y, 1, layout.bar.height}, ink});
    layout.words.push_back(word);
  }
  layout.words.push_back(high_word);
  fit_height(layout);
  return layout;
}

Image error_heatmap(const CompareResult& result) {
  return legend_picture(result, heatmap_layout(result), paint_error_map);
}

Rgba8 cause_colour(Cause cause) { return cause_colours[int(cause)]; }

Image cause_map_picture(const CompareResult& result) {
  Image mask(result.width, result.height);
  paint_cause_map(result, mask, 1);
  return mask;
}

LegendLayout cause_mask_layout(const CompareResult& result) {
  LegendLayout layout = legend_frame(result);
  const int margin = 6, key_y = bottom(layout.map) + 4;
  if (result.cause_map.empty()) {
    const TextBlock note =
        wrap_text("white: differs (no primitive ids)", margin, key_y, layout.width - 2 * margin);
    layout.words = note.lines;
    fit_height(layout);
    return layout;
  }
  // A swatch and a name a cause, left to right, on a new line when the next would not fit.
  const int scale = 2, swatch = 7 * scale, name_x = 9 * scale;
  const char* names[4] = {"same", "coverage", "visibility", "shading"};
  int x = margin, y = key_y;
  for (int c = 1; c < 4; ++c) {
    const int item_width = name_x + text_width(names[c], scale);
    if (x > margin && x + item_width > layout.width - margin) {
      x = margin;
      y += (line_height + 2) * scale;
    }
    layout.marks.push_back({{x, y, swatch, swatch}, cause_colours[c]});
    layout.words.push_back(word_at(names[c], x + name_x, y, scale));
    x += item_width + 8 * scale;
  }
  fit_height(layout);
  return layout;
}

Image cause_mask(const CompareResult& result) {
  return legend_picture(result, cause_mask_layout(result), paint_cause_map);
}

namespace {

// One factor for the panels that need enlarging: the narrowest one's, within the rows that each
// of them may take.
int shared_enlargement(const std::vector<Panel>& panels) {
  int factor = 1, cap = tallest_enlarged;
  for (const Panel& p : panels) {
    const int own = enlargement(p.image.width, p.image.height);
    if (own == 1) continue;
    factor = std::max(factor, own);
    cap = std::min(cap, tallest_enlarged / p.image.height);
  }
  return std::max(1, std::min(factor, cap));
}

}  // namespace

CompositeLayout composite_layout(const std::vector<Panel>& panels, const std::string& figures) {
  constexpr int gap = 8, label_top = 6;
  CompositeLayout layout;
  layout.factor = shared_enlargement(panels);
  // A column a panel, at least readable_width wide so that its label has room.
  int x = gap, label_band = 0, tallest = 0;
  for (const Panel& p : panels) {
    CompositeLayout::PanelBoxes boxes;
    boxes.factor = enlargement(p.image.width, p.image.height) > 1 ? layout.factor : 1;
    boxes.picture = {x, 0, p.image.width * boxes.factor, p.image.height * boxes.factor};
    const int column = std::max(boxes.picture.width, readable_width);
    boxes.label = wrap_text(p.label, x, label_top, column);
    label_band = std::max(label_band, boxes.label.box.height + 2 * label_top);
    tallest = std::max(tallest, boxes.picture.height);
    layout.panels.push_back(boxes);
    x += column + gap;
  }
  for (CompositeLayout::PanelBoxes& boxes : layout.panels) boxes.picture.y = label_band;
  layout.width = std::max(x, readable_width + 2 * gap);
  layout.figures = wrap_text(figures, gap, label_band + tallest + 7, layout.width - 2 * gap);
  layout.height = bottom(layout.figures.box) + 7;
  return layout;
}

Image composite(const std::vector<Panel>& panels, const std::string& figures) {
  const CompositeLayout layout = composite_layout(panels, figures);
  Image out(layout.width, layout.height, background);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const ImageView& image = panels[i].image;
    const CompositeLayout::PanelBoxes& boxes = layout.panels[i];
    draw_lines(out, boxes.label.lines);
    paint_enlarged(out, boxes.picture.x, boxes.picture.y, image.width, image.height, boxes.factor,
                   [&](std::size_t p) { return image.pixels[p]; });
  }
  draw_lines(out, layout.figures.lines);
  return out;
}

}  // namespace pipediff
