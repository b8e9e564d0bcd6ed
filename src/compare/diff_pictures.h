// Pictures of a comparison: the error heatmap (viridis, with its scale), the cause mask (one
// colour per cause, with a key), and the composite [A | B | heatmap] with labels and figures.
// The pictures with words (the heatmap with its scale, the mask with its key, the composite) are
// for eyes: a picture narrower than 256 pixels is enlarged by a whole factor, each pixel a block
// of factor x factor, so that a student can see single pixels and the words have room. Their
// layouts are worked out apart from the drawing and returned, so a test can check that no word
// is cut or drawn over another.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compare/compare.h"
#include "image/image.h"

namespace pipediff {

// A rectangle of a picture: [x, x + width) x [y, y + height).
struct Box {
  int x = 0, y = 0, width = 0, height = 0;
};

// What the text had where a line of wrapped text ends: a new line, a space the wrap took, or
// nothing (a word wider than the box, cut between two letters).
enum class LineEnd { newline, space, cut };

// One line of text as drawn: draw_text at the box's top left, the box text_width x text_height
// of the line at `scale`.
struct TextLine {
  std::string text;
  Box box;
  int scale = 2;
  LineEnd end = LineEnd::newline;
};

// Lines of text within `box`.
struct TextBlock {
  Box box;
  std::vector<TextLine> lines;
};

// `text` wrapped to `width` at word boundaries, its first line's top left at (x, y): at scale 2
// when every word fits the width, else at 1 (a word wider than that is cut between letters).
TextBlock wrap_text(const std::string& text, int x, int y, int width);

// The whole factor that makes a picture `width` wide at least 256 wide: ceil(256 / width), 1
// from 256 up. Capped so that the picture stays within 4096 rows (or its own height, if more):
// a tall, thin image would otherwise take gigabytes.
int enlargement(int width, int height);

// Where `error` lies on the heatmap's scale, from 0 to 1: log(1 + error) / log(1 + top), so that
// one step of 255 stays visible next to an error of 200 (the window draws its key with it).
float heat(int error, int top);

// Each pixel's largest channel difference on viridis, on a log scale from 0 to the result's
// largest error: the picture alone, pixel for pixel over A and B (the window shows it).
Image error_map(const CompareResult& result);

// A rectangle filled with one colour: a tick on the heatmap's scale, a swatch in the mask's key.
struct Swatch {
  Box box;
  Rgba8 colour;
};

// Where error_heatmap and cause_mask put things: the map, each pixel a factor x factor block, at
// the top, and under it the words (the scale's numbers, the key's names) and the marks. The
// picture is at least 256 wide, so that the words have room even under a thin map.
struct LegendLayout {
  int width = 0, height = 0;
  int factor = 1;
  Box map;
  Box bar;  // the heatmap's colour bar, 0 to the largest error (none in the mask's)
  std::vector<Swatch> marks;
  std::vector<TextLine> words;
};

// The error map, enlarged, with its scale drawn under it: a bar from 0 to the largest error,
// labelled at 0, 1, 10 and 100 where they fit, and at the largest.
Image error_heatmap(const CompareResult& result);
// Where error_heatmap puts its map, bar, ticks and numbers.
LegendLayout heatmap_layout(const CompareResult& result);

// The colour of each cause in the mask: coverage red, visibility yellow, shading cyan, equal
// pixels (Cause::none) dark grey.
Rgba8 cause_colour(Cause cause);

// Each pixel in its cause's colour, pixel for pixel over A and B. Without primitive ids every
// differing pixel is white ("differs").
Image cause_map_picture(const CompareResult& result);
// The same, enlarged, with a key under it: a swatch and a name for each cause, on as many lines
// as the width needs.
Image cause_mask(const CompareResult& result);
// Where cause_mask puts its map, swatches and names.
LegendLayout cause_mask_layout(const CompareResult& result);

struct Panel {
  ImageView image;
  std::string label;  // drawn over the panel

  Panel(ImageView panel_image, std::string panel_label)
      : image(panel_image), label(std::move(panel_label)) {}
  Panel(const Image* panel_image, std::string panel_label)
      : Panel(ImageView(*panel_image), std::move(panel_label)) {}
};

// Where composite puts things. The panels that need enlarging (narrower than 256) share one
// factor, the narrowest one's, so that A's and B's pixels show at one size; a panel that needs
// none keeps its size, as the heatmap and mask do, which come enlarged by the same rule with
// their scale and key. Each panel's column is at least 256 wide, so that its label has room.
struct CompositeLayout {
  int width = 0, height = 0;
  int factor = 1;  // the enlargement of the panels that need it
  struct PanelBoxes {
    Box picture;     // the panel, enlarged
    int factor = 1;  // each of its pixels a factor x factor block
    TextBlock label;
  };
  std::vector<PanelBoxes> panels;
  TextBlock figures;
};

// Each label wrapped to its panel's width above it, the figures wrapped to the composite's width
// below all of them; the bands grow to fit.
CompositeLayout composite_layout(const std::vector<Panel>& panels, const std::string& figures);
// Panels side by side, each label over its panel, `figures` (lines) under all of them.
Image composite(const std::vector<Panel>& panels, const std::string& figures);

}  // namespace pipediff
