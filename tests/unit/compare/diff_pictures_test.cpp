// The comparison pictures: the colour map's published end points and order, what the heatmap
// and mask put where, the composite's layout, and the report's HTML.
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_EQ(heat.width, 4);
  EXPECT_GT(heat.height, 2);  // the scale is drawn under the image
  EXPECT_EQ(heat.at(0, 0), viridis(0.0f));
  EXPECT_EQ(heat.at(3, 0), viridis(1.0f));
  // log scale: an error of 10 of 200 sits at log(11)/log(201) = 0.452 of the way.
  EXPECT_EQ(heat.at(1, 1), viridis(std::log1p(10.0f) / std::log1p(200.0f)));
  EXPECT_GT(luma(heat.at(2, 0)), luma(heat.at(0, 0)));  // an error of 1 still shows
}

TEST(DiffPictures, MaskHasOneColourPerCause) {
  const Image mask = cause_mask(hand_result());
  const Rgba8 same = mask.at(0, 0), shading = mask.at(2, 0), coverage = mask.at(3, 0),
              visibility = mask.at(1, 1);
  EXPECT_EQ(mask.at(1, 0), same);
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
  EXPECT_EQ(out.width, 8 + 40 + 8 + 40 + 8);
  EXPECT_GT(out.height, 30 + text_height("A") + text_height("figures"));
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
