// The comparison pictures: the colour map's published end points and order, what the heatmap
// and mask put where, the composite's layout, and the report's HTML. Small pictures are enlarged
// for eyes; their layouts are checked for words that are cut or drawn over each other.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "compare/diff_pictures.h"
#include "compare/report.h"
#include "image/colour_map.h"
#include "image/text.h"

using namespace pipediff;

namespace {

// A 4 x 2 comparison with hand-set errors and causes.
CompareResult hand_result() {
  CompareResult r;
  r.width = 4;
  r.height = 2;
  r.max_abs_overall = 200;
  r.error = {0, 0, 1, 200, 0, 10, 0, 0};
  r.cause_map = {Cause::none, Cause::none,       Cause::shading, Cause::coverage,
                 Cause::none, Cause::visibility, Cause::none,    Cause::none};
  return r;
}

float luma(Rgba8 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// The factor a picture `width` wide is enlarged by, as issue 28 asks: ceil(256 / width).
int expected_factor(int width) { return width >= 256 ? 1 : (256 + width - 1) / width; }

bool overlap(const Box& a, const Box& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool inside(const Box& box, int width, int height) {
  return box.x >= 0 && box.y >= 0 && box.x + box.width <= width && box.y + box.height <= height;
}

bool within(const Box& box, const Box& outer) {
  return box.x >= outer.x && box.y >= outer.y && box.x + box.width <= outer.x + outer.width &&
         box.y + box.height <= outer.y + outer.height;
}

std::string box_text(const Box& b) {
  return std::to_string(b.width) + "x" + std::to_string(b.height) + "+" + std::to_string(b.x) +
         "+" + std::to_string(b.y);
}

// Every box inside the picture and none over another.
void expect_apart(const std::vector<Box>& boxes, int width, int height) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(inside(boxes[i], width, height)) << box_text(boxes[i]);
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(overlap(boxes[i], boxes[j])) << box_text(boxes[i]) << " " << box_text(boxes[j]);
    }
  }
}

// The text the lines were wrapped from: the spaces and new lines the wrap took, put back.
std::string rejoined(const TextBlock& block) {
  std::string text;
  for (const TextLine& line : block.lines) {
    text += line.text;
    if (line.end == LineEnd::space) text += ' ';
    if (line.end == LineEnd::newline) text += '\n';
  }
  if (!text.empty()) text.pop_back();  // the last line's end is the text's
  return text;
}

// The whole of `text` is in `block`, each line in the block's box and as wide as its box.
void expect_whole(const TextBlock& block, const std::string& text) {
  EXPECT_EQ(rejoined(block), text);
  for (const TextLine& line : block.lines) {
    EXPECT_TRUE(within(line.box, block.box)) << line.text << " " << box_text(line.box);
    EXPECT_EQ(line.box.width, text_width(line.text, line.scale)) << line.text;
    EXPECT_EQ(line.box.height, text_height("x", line.scale)) << line.text;
  }
}

// Some ink of `colour` inside the box: its word was drawn there.
bool inked(const Image& image, const Box& box, Rgba8 colour) {
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      if (image.at(x, y) == colour) return true;
  return false;
}

// A scene's worth of comparison at any size: errors up to 219 and all three causes.
CompareResult made_result(int width, int height) {
  CompareResult r;
  r.width = width;
  r.height = height;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int e = (x * 7 + y * 13) % 220;
      r.error.push_back(std::uint8_t(e));
      r.cause_map.push_back(e == 0 ? Cause::none : Cause(1 + (x + y) % 3));
      r.max_abs_overall = std::max(r.max_abs_overall, e);
    }
  }
  return r;
}

Image gradient(int width, int height, std::uint8_t blue) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at(x, y) =
          Rgba8{std::uint8_t(x * 251 / width), std::uint8_t(y * 241 / height), blue, 255};
  return image;
}

const char* const figures_text =
    "max_abs 219  mean_abs 29.7  rmse 41.2  psnr 15.8\n"
    "pixels differing 16259 (24.8%): coverage 120, visibility 30, shading 16109";

// The pixels of panel `image` in `out` at `picture`, each a factor x factor block.
void expect_enlarged(const Image& out, const Box& picture, int factor, ImageView image) {
  int wrong = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba8 source = image.pixels[std::size_t(y) * image.width + x];
      for (int j = 0; j < factor; ++j)
        for (int k = 0; k < factor; ++k)
          wrong += out.at(picture.x + factor * x + k, picture.y + factor * y + j) != source;
    }
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace

TEST(DiffPictures, ViridisEndsWhereThePublishedMapEnds) {
  // matplotlib's viridis runs from #440154 to #fde725.
  EXPECT_EQ(viridis(0.0f), (Rgba8{0x44, 0x01, 0x54, 255}));
  EXPECT_EQ(viridis(1.0f), (Rgba8{0xfd, 0xe7, 0x25, 255}));
  EXPECT_EQ(viridis(-3.0f), viridis(0.0f));
  EXPECT_EQ(viridis(7.0f), viridis(1.0f));
}

TEST(DiffPictures, ViridisGetsLighterAllTheWay) {
  for (int i = 1; i <= 100; ++i)
    EXPECT_GT(luma(viridis(i / 100.0f)), luma(viridis((i - 1) / 100.0f))) << i;
}

TEST(DiffPictures, HeatmapPutsTheLargestErrorAtTheTopOfTheScale) {
  const Image heat = error_heatmap(hand_result());
  const int f = expected_factor(4);  // 4 x 2, enlarged to 256 wide
  EXPECT_EQ(heat.width, 4 * f);
  EXPECT_GT(heat.height, 2 * f);  // the scale is drawn under the image
  EXPECT_EQ(heat.at(0, 0), viridis(0.0f));
  EXPECT_EQ(heat.at(3 * f, 0), viridis(1.0f));
  // log scale: an error of 10 of 200 sits at log(11)/log(201) = 0.452 of the way.
  EXPECT_EQ(heat.at(f, f), viridis(std::log1p(10.0f) / std::log1p(200.0f)));
  EXPECT_GT(luma(heat.at(2 * f, 0)), luma(heat.at(0, 0)));  // an error of 1 still shows
}

TEST(DiffPictures, MaskHasOneColourPerCause) {
  const Image mask = cause_mask(hand_result());
  const int f = expected_factor(4);
  const Rgba8 same = mask.at(0, 0), shading = mask.at(2 * f, 0), coverage = mask.at(3 * f, 0),
              visibility = mask.at(f, f);
  EXPECT_EQ(mask.at(f, 0), same);
  EXPECT_NE(shading, same);
  EXPECT_NE(coverage, same);
  EXPECT_NE(visibility, same);
  EXPECT_NE(coverage, visibility);
  EXPECT_NE(coverage, shading);
  EXPECT_NE(visibility, shading);
}

TEST(DiffPictures, CompositePlacesPanelsSideBySideWithTheirLabels) {
  const Image a(40, 30, {255, 0, 0, 255}), b(40, 30, {0, 0, 255, 255});
  const Image out = composite({{&a, "A"}, {&b, "B"}}, "figures");
  const int f = expected_factor(40);
  EXPECT_EQ(out.width, 8 + 40 * f + 8 + 40 * f + 8);
  EXPECT_GT(out.height, 30 * f + text_height("A") + text_height("figures"));
  // Each panel is copied whole below the label band.
  bool red = false, blue = false;
  for (const Rgba8& p : out.pixels) {
    red = red || p == Rgba8{255, 0, 0, 255};
    blue = blue || p == Rgba8{0, 0, 255, 255};
  }
  EXPECT_TRUE(red && blue);
}

TEST(DiffPictures, TextIsDrawnWithoutFonts) {
  Image image(80, 20, {0, 0, 0, 255});
  draw_text(image, 2, 2, "pipediff", {255, 255, 255, 255}, 1);
  std::size_t lit = 0;
  for (const Rgba8& p : image.pixels) lit += p.r == 255;
  EXPECT_GT(lit, 30u);
  EXPECT_EQ(text_width("ab", 2), 2 * text_width("ab", 1));
}

// Each glyph inside the box text_width x text_height gives it, which the layouts rely on.
TEST(DiffPictures, TextStaysInTheBoxItsSizeGives) {
  for (int scale : {1, 2}) {
    for (char c = 32; c < 127; ++c) {
      const std::string text = std::string("x") + c + "Hg";
      const Box box{4, 4, text_width(text, scale), text_height(text, scale)};
      Image image(box.width + 8, box.height + 8, {0, 0, 0, 255});
      draw_text(image, box.x, box.y, text, {255, 255, 255, 255}, scale);
      for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
          if (image.at(x, y).r == 255) {
            EXPECT_TRUE(within({x, y, 1, 1}, box)) << "'" << c << "' at scale " << scale;
          }
    }
  }
}

TEST(DiffPictures, WrapKeepsEveryWordAndSpace) {
  const std::string text = "max_abs 219   mean_abs 29.7\nextraordinarilylongwordthatcannotfit end";
  const TextBlock block = wrap_text(text, 3, 5, 100);
  expect_whole(block, text);
  EXPECT_GT(block.lines.size(), 3u);
  EXPECT_EQ(block.lines[0].scale, 1);  // a word wider than 100 at scale 2, so the small font
  EXPECT_TRUE(wrap_text("", 0, 0, 100).lines.empty());
  // Words that fit keep the large font; a line breaks where the next word would not fit.
  const TextBlock two = wrap_text("causes of each difference", 0, 0, 150);
  expect_whole(two, "causes of each difference");
  EXPECT_EQ(two.lines[0].scale, 2);
  EXPECT_GT(two.lines.size(), 1u);
  for (std::size_t i = 0; i + 1 < two.lines.size(); ++i) {
    const std::string next_word = two.lines[i + 1].text.substr(0, two.lines[i + 1].text.find(' '));
    EXPECT_GT(text_width(two.lines[i].text + ' ' + next_word, 2), 150) << two.lines[i].text;
  }
}

TEST(DiffPictures, EnlargementMakesSmallPicturesReadable) {
  for (int width : {1, 4, 16, 17, 64, 100, 128, 255, 256, 300, 512, 4096}) {
    EXPECT_EQ(enlargement(width, width), expected_factor(width)) << width;
    EXPECT_GE(width * enlargement(width, width), 256) << width;
  }
  // A tall, thin picture is not enlarged past 4096 rows.
  EXPECT_EQ(enlargement(16, 1000), 4);
  EXPECT_EQ(enlargement(1, 60000), 1);
}

class CompositeAtSize : public testing::TestWithParam<std::pair<int, int>> {};

// The composite as diff draws it, with the labels of a real run: the panels enlarged, no word cut
// or drawn over another word or a picture.
TEST_P(CompositeAtSize, EveryWordWholeAndApart) {
  const auto [w, h] = GetParam();
  const Image a = gradient(w, h, 40), b = gradient(w, h, 90);
  const CompareResult result = made_result(w, h);
  const Image heat = error_heatmap(result), mask = cause_mask(result);
  const std::vector<Panel> panels = {{&a, "A: cpu-raster, rules notes"},
                                     {&b, "B: gl-shader, rules gl (llvmpipe)"},
                                     {&heat, "difference (max 219)"},
                                     {&mask, "causes"}};
  const CompositeLayout layout = composite_layout(panels, figures_text);
  const Image out = composite(panels, figures_text);
  ASSERT_EQ(out.width, layout.width);
  ASSERT_EQ(out.height, layout.height);
  const int f = expected_factor(w);
  EXPECT_EQ(layout.factor, f);
  ASSERT_EQ(layout.panels.size(), panels.size());

  std::vector<Box> boxes = {layout.figures.box};
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const CompositeLayout::PanelBoxes& p = layout.panels[i];
    SCOPED_TRACE(panels[i].label);
    EXPECT_GE(p.picture.width, 256);
    EXPECT_EQ(p.picture.width, panels[i].image.width * p.factor);
    EXPECT_EQ(p.picture.height, panels[i].image.height * p.factor);
    expect_whole(p.label, panels[i].label);
    boxes.push_back(p.picture);
    boxes.push_back(p.label.box);
    expect_enlarged(out, p.picture, p.factor, panels[i].image);
  }
  // A and B by the rule; the heatmap and mask come enlarged by it, with their scale and key.
  EXPECT_EQ(layout.panels[0].factor, f);
  EXPECT_EQ(layout.panels[1].factor, f);
  EXPECT_EQ(heat.width, std::max(256, w * f));
  EXPECT_EQ(layout.panels[2].factor, 1);
  EXPECT_EQ(layout.panels[3].factor, 1);
  expect_whole(layout.figures, figures_text);
  expect_apart(boxes, out.width, out.height);
  for (const TextLine& line : layout.figures.lines) {
    if (!line.text.empty()) EXPECT_TRUE(inked(out, line.box, Rgba8{235, 235, 235, 255}));
  }
}

INSTANTIATE_TEST_SUITE_P(TeachingSizes, CompositeAtSize,
                         testing::Values(std::pair{16, 16}, std::pair{64, 64}, std::pair{128, 128},
                                         std::pair{300, 200}, std::pair{512, 512}),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

// The words of a legend inside its picture, apart from each other, the map and the bar, and drawn.
void expect_legend_readable(const LegendLayout& layout, const Image& out,
                            const std::vector<std::string>& words) {
  ASSERT_EQ(out.width, layout.width);
  ASSERT_EQ(out.height, layout.height);
  std::vector<Box> boxes = {layout.map};
  if (layout.bar.width > 0) boxes.push_back(layout.bar);
  for (const TextLine& word : layout.words) {
    EXPECT_EQ(word.box.width, text_width(word.text, word.scale)) << word.text;
    EXPECT_TRUE(inked(out, word.box, Rgba8{235, 235, 235, 255})) << word.text;
    boxes.push_back(word.box);
  }
  expect_apart(boxes, out.width, out.height);
  for (const Swatch& mark : layout.marks) {
    EXPECT_TRUE(inside(mark.box, out.width, out.height)) << box_text(mark.box);
    for (const TextLine& word : layout.words)
      EXPECT_FALSE(overlap(mark.box, word.box)) << word.text;
  }
  for (const std::string& wanted : words) {
    bool found = false;
    for (const TextLine& word : layout.words) found = found || word.text == wanted;
    EXPECT_TRUE(found) << wanted;
  }
}

// A legend at its size: the map enlarged by the rule, pixel for pixel as `map_of` draws it, and
// the words readable.
void expect_legend(const CompareResult& result, LegendLayout (*layout_of)(const CompareResult&),
                   Image (*picture_of)(const CompareResult&), Image (*map_of)(const CompareResult&),
                   const std::vector<std::string>& words) {
  const LegendLayout layout = layout_of(result);
  const Image picture = picture_of(result);
  EXPECT_EQ(layout.factor, expected_factor(result.width));
  EXPECT_EQ(layout.map.width, result.width * layout.factor);
  expect_legend_readable(layout, picture, words);
  expect_enlarged(picture, layout.map, layout.factor, map_of(result));
}

TEST(DiffPictures, HeatmapScaleReadableAtSmallSizes) {
  for (int size : {16, 64, 128}) {
    SCOPED_TRACE(size);
    const CompareResult result = made_result(size, size);
    expect_legend(result, heatmap_layout, error_heatmap, error_map,
                  {"0", std::to_string(result.max_abs_overall)});
    EXPECT_GT(heatmap_layout(result).bar.width, 0);
  }
}

TEST(DiffPictures, MaskKeyReadableAtSmallSizes) {
  for (int size : {16, 64, 128}) {
    SCOPED_TRACE(size);
    const CompareResult result = made_result(size, size);
    expect_legend(result, cause_mask_layout, cause_mask, cause_map_picture,
                  {"coverage", "visibility", "shading"});
    // Without primitive ids the key says what white means, whole.
    CompareResult without = result;
    without.cause_map.clear();
    expect_legend(without, cause_mask_layout, cause_mask, cause_map_picture, {});
    std::string said;
    for (const TextLine& line : cause_mask_layout(without).words)
      said += line.text + (line.end == LineEnd::space ? " " : "");
    EXPECT_EQ(said, "white: differs (no primitive ids)");
  }
}
