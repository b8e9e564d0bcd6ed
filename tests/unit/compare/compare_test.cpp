// Tests of the comparer: each metric on hand-made pairs (expected values worked out by hand in
// the comments), each policy at its boundary, causes on constructed Frames, a plain reference
// loop on large threaded pairs, and agreement with ImageMagick `compare` and OpenImageIO `idiff`.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "compare/compare.h"
#include "image/image.h"
#include "pipeline/frame.h"
#include "temp_dir.h"

namespace pipediff {
namespace {

Rgba8 rgba(int r, int g, int b, int a = 255) {
  return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b), std::uint8_t(a)};
}

// Rows given top to bottom, each left to right.
Image make_image(int w, int h, std::vector<Rgba8> pixels) {
  Image image(w, h);
  image.pixels = std::move(pixels);
  return image;
}

ComparePolicy threshold(int tolerance, double max_fraction = 0.0, int hard_fail = 256) {
  ComparePolicy p;
  p.kind = PolicyKind::threshold;
  p.tolerance = tolerance;
  p.max_fraction = max_fraction;
  p.hard_fail = hard_fail;
  return p;
}

ComparePolicy position_tolerant(int radius, int tolerance = 0) {
  ComparePolicy p;
  p.kind = PolicyKind::position_tolerant;
  p.radius = radius;
  p.tolerance = tolerance;
  return p;
}

// --- Metrics on a 2x2 pair ------------------------------------------------------------------

// A = (10,20,30,255) (0,0,0,255)         B = (10,20,30,255) (3,0,4,255)
//     (100,100,100,255) (255,255,255,255)    (90,100,101,255) (255,250,255,200)
// |d| per pixel (r,g,b | a): (0,0,0|0) (3,0,4|0) (10,0,1|0) (0,5,0|55)
// RGB: max channel difference per pixel 0, 4, 10, 5; max_abs r 10, g 5, b 4, a 55; overall 10.
// sum |d| = 7 + 11 + 5 = 23, mean = 23 / (3*4) = 1.91667
// sum d^2 = (9+16) + (100+1) + 25 = 151, rmse = sqrt(151/12) = 3.54730,
// psnr = 20 log10(255 / 3.54730) = 37.13285.
Image pair_a() {
  return make_image(2, 2,
                    {rgba(10, 20, 30), rgba(0, 0, 0), rgba(100, 100, 100), rgba(255, 255, 255)});
}
Image pair_b() {
  return make_image(
      2, 2, {rgba(10, 20, 30), rgba(3, 0, 4), rgba(90, 100, 101), rgba(255, 250, 255, 200)});
}

TEST(CompareMetrics, TwoByTwoRgb) {
  const CompareResult r = compare(pair_a(), pair_b(), ComparePolicy{});
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.width, 2);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(r.max_abs[0], 10);
  EXPECT_EQ(r.max_abs[1], 5);
  EXPECT_EQ(r.max_abs[2], 4);
  EXPECT_EQ(r.max_abs[3], 55);  // reported though alpha is not compared
  EXPECT_EQ(r.max_abs_overall, 10);
  EXPECT_NEAR(r.mean_abs, 1.9166666666666667, 1e-12);
  EXPECT_NEAR(r.rmse, 3.547299442298794, 1e-12);
  ASSERT_TRUE(r.psnr.has_value());
  EXPECT_NEAR(*r.psnr, 37.132847, 1e-5);
  EXPECT_EQ(r.pixels_differing, 3u);
  // Default tolerance 0: every differing pixel is over it; 3 of 4.
  EXPECT_EQ(r.pixels_over_tolerance, 3u);
  EXPECT_DOUBLE_EQ(r.fraction_over_tolerance, 0.75);
  std::array<std::size_t, 256> histogram{};
  histogram[0] = histogram[4] = histogram[5] = histogram[10] = 1;
  EXPECT_EQ(r.histogram, histogram);
  EXPECT_EQ(r.worst.x, 0);
  EXPECT_EQ(r.worst.y, 1);
  EXPECT_EQ(r.worst.error, 10);
  EXPECT_EQ(r.worst.a, rgba(100, 100, 100));
  EXPECT_EQ(r.worst.b, rgba(90, 100, 101));
  EXPECT_EQ(r.error, (std::vector<std::uint8_t>{0, 4, 10, 5}));
  // The window is the whole 2x2 image: 3 differing pixels.
  EXPECT_EQ(r.densest.size, 2);
  EXPECT_EQ(r.densest.count, 3u);
  EXPECT_EQ(r.densest.x, 0);
  EXPECT_EQ(r.densest.y, 0);
  EXPECT_FALSE(r.causes.has_value());
  EXPECT_TRUE(r.cause_map.empty());
  EXPECT_FALSE(r.pass);
}

TEST(CompareMetrics, TwoByTwoWithAlpha) {
  // Alpha joins: the last pixel's maximum becomes 55.
  // sum |d| = 23 + 55 = 78, mean = 78 / 16 = 4.875; sum d^2 = 151 + 3025 = 3176,
  // rmse = sqrt(3176 / 16) = sqrt(198.5) = 14.08900; psnr = 20 log10(255 / 14.08900) = 25.15320.
  ComparePolicy policy;
  policy.include_alpha = true;
  const CompareResult r = compare(pair_a(), pair_b(), policy);
  EXPECT_EQ(r.max_abs_overall, 55);
  EXPECT_DOUBLE_EQ(r.mean_abs, 4.875);
  EXPECT_NEAR(r.rmse, 14.089002803605371, 1e-12);
  ASSERT_TRUE(r.psnr.has_value());
  EXPECT_NEAR(*r.psnr, 25.153198, 1e-5);
  EXPECT_EQ(r.worst.x, 1);
  EXPECT_EQ(r.worst.y, 1);
  EXPECT_EQ(r.worst.error, 55);
  EXPECT_EQ(r.histogram[5], 0u);
  EXPECT_EQ(r.histogram[55], 1u);
  EXPECT_EQ(r.error, (std::vector<std::uint8_t>{0, 4, 10, 55}));
}

TEST(CompareMetrics, ToleranceCountsPixelsOverIt) {
  // Pixel maxima 0, 4, 10, 5: over 4 are 10 and 5 (2 of 4); over 5 only 10 (1 of 4).
  EXPECT_EQ(compare(pair_a(), pair_b(), threshold(4)).pixels_over_tolerance, 2u);
  EXPECT_DOUBLE_EQ(compare(pair_a(), pair_b(), threshold(4)).fraction_over_tolerance, 0.5);
  EXPECT_EQ(compare(pair_a(), pair_b(), threshold(5)).pixels_over_tolerance, 1u);
  EXPECT_EQ(compare(pair_a(), pair_b(), threshold(10)).pixels_over_tolerance, 0u);
}

TEST(CompareMetrics, IdenticalTakesTheFastPath) {
  const Image a = pair_a();
  const CompareResult r = compare(a, a, ComparePolicy{});
  EXPECT_TRUE(r.identical);
  EXPECT_EQ(r.max_abs_overall, 0);
  EXPECT_EQ(r.mean_abs, 0.0);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_FALSE(r.psnr.has_value());
  EXPECT_EQ(r.pixels_differing, 0u);
  EXPECT_EQ(r.histogram[0], 4u);
  EXPECT_EQ(r.worst.x, 0);
  EXPECT_EQ(r.worst.y, 0);
  EXPECT_EQ(r.worst.error, 0);
  EXPECT_EQ(r.worst.a, rgba(10, 20, 30));
  EXPECT_EQ(r.error, (std::vector<std::uint8_t>(4, 0)));
  EXPECT_EQ(r.densest.count, 0u);
  EXPECT_TRUE(r.pass);
}

TEST(CompareMetrics, AlphaOnlyDifferenceIsNotIdenticalButEqualOverRgb) {
  const Image a = make_image(2, 1, {rgba(1, 2, 3, 255), rgba(4, 5, 6, 255)});
  const Image b = make_image(2, 1, {rgba(1, 2, 3, 255), rgba(4, 5, 6, 0)});
  const CompareResult r = compare(a, b, ComparePolicy{});
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.pixels_differing, 0u);
  EXPECT_EQ(r.max_abs[3], 255);
  EXPECT_EQ(r.max_abs_overall, 0);
  EXPECT_FALSE(r.psnr.has_value());  // rmse over RGB is 0
  EXPECT_EQ(r.densest.count, 0u);
  EXPECT_TRUE(r.pass);
}

TEST(CompareMetrics, WorstIsTheFirstInRowMajorOrderOnTies) {
  // Maxima: row 0: 0 7; row 1: 7 3. Both 7s tie; (1, 0) comes first.
  const Image a = make_image(2, 2, {rgba(0, 0, 0), rgba(0, 0, 0), rgba(0, 0, 0), rgba(0, 0, 0)});
  const Image b = make_image(2, 2, {rgba(0, 0, 0), rgba(0, 7, 0), rgba(7, 0, 0), rgba(0, 0, 3)});
  const CompareResult r = compare(a, b, ComparePolicy{});
  EXPECT_EQ(r.worst.x, 1);
  EXPECT_EQ(r.worst.y, 0);
  EXPECT_EQ(r.worst.b, rgba(0, 7, 0));
}

// --- Densest window ------------------------------------------------------------------------

Image with_differences(int w, int h, const std::vector<std::pair<int, int>>& where) {
  Image image(w, h, rgba(50, 50, 50));
  for (auto [x, y] : where) image.at(x, y) = rgba(50, 60, 50);
  return image;
}

TEST(CompareDensest, FirstWindowHoldingTheCluster) {
  // A 3x3 block at x 40-42, y 30-32 and two pixels at (5,5), (6,5). A 16x16 window holds the
  // block when x0 in [42-15, 40] = [27, 40] and y0 in [32-15, 30] = [17, 30]: first (27, 17).
  std::vector<std::pair<int, int>> where = {{5, 5}, {6, 5}};
  for (int y = 30; y <= 32; ++y)
    for (int x = 40; x <= 42; ++x) where.push_back({x, y});
  const CompareResult r =
      compare(Image(64, 64, rgba(50, 50, 50)), with_differences(64, 64, where), ComparePolicy{});
  EXPECT_EQ(r.densest.size, 16);
  EXPECT_EQ(r.densest.count, 9u);
  EXPECT_EQ(r.densest.x, 27);
  EXPECT_EQ(r.densest.y, 17);
}

TEST(CompareDensest, WindowSpansExactlySixteenPixels) {
  // Corners of a 16x16 square, x and y 20 and 35: only the window at (20, 20) holds all four.
  // (0,0) is more than 15 pixels from each, so no other window reaches 4.
  const auto b = with_differences(64, 64, {{0, 0}, {20, 20}, {35, 20}, {20, 35}, {35, 35}});
  const CompareResult r = compare(Image(64, 64, rgba(50, 50, 50)), b, ComparePolicy{});
  EXPECT_EQ(r.densest.count, 4u);
  EXPECT_EQ(r.densest.x, 20);
  EXPECT_EQ(r.densest.y, 20);
}

TEST(CompareDensest, SmallImageUsesItsSmallerSide) {
  // 10x5: the window is 5x5; column 9 differs in all 5 rows, so the window at x0 = 5 holds 5.
  const auto b = with_differences(10, 5, {{0, 0}, {9, 0}, {9, 1}, {9, 2}, {9, 3}, {9, 4}});
  const CompareResult r = compare(Image(10, 5, rgba(50, 50, 50)), b, ComparePolicy{});
  EXPECT_EQ(r.densest.size, 5);
  EXPECT_EQ(r.densest.count, 5u);
  EXPECT_EQ(r.densest.x, 5);
  EXPECT_EQ(r.densest.y, 0);
}

TEST(CompareDensest, TiesAcrossThreadsKeepTheFirst) {
  // 600x500 is large enough for threads, which split the rows. Two equal 4x4 blocks, at x, y
  // 100-103 and at x 300-303, y 400-403: both give windows of 16. The first in row-major order
  // holds the upper block: x0, y0 in [103 - 15, 100] = [88, 100], so (88, 88).
  std::vector<std::pair<int, int>> where;
  for (int d = 0; d < 16; ++d) {
    where.push_back({100 + d % 4, 100 + d / 4});
    where.push_back({300 + d % 4, 400 + d / 4});
  }
  const CompareResult r = compare(Image(600, 500, rgba(50, 50, 50)),
                                  with_differences(600, 500, where), ComparePolicy{});
  EXPECT_EQ(r.densest.count, 16u);
  EXPECT_EQ(r.densest.x, 88);
  EXPECT_EQ(r.densest.y, 88);
}

// --- Policies at their boundaries ----------------------------------------------------------

TEST(ComparePolicies, ToleranceEqualPassesOneLessFails) {
  // One channel of one pixel differs by 7.
  const Image a(3, 1, rgba(100, 100, 100));
  Image b = a;
  b.at(1, 0).b = 107;
  EXPECT_TRUE(compare(a, b, threshold(7)).pass);
  const CompareResult r = compare(a, b, threshold(6));
  EXPECT_EQ(r.pixels_over_tolerance, 1u);
  EXPECT_FALSE(r.pass);
}

TEST(ComparePolicies, FractionAtTheLimitPasses) {
  // One pixel of four differs: fraction 1/4 = 0.25.
  const Image a(4, 1, rgba(100, 100, 100));
  Image b = a;
  b.at(2, 0).r = 120;
  EXPECT_TRUE(compare(a, b, threshold(0, 0.25)).pass);
  EXPECT_FALSE(compare(a, b, threshold(0, 0.24)).pass);
  b.at(3, 0).r = 120;  // now 2/4 = 0.5
  EXPECT_FALSE(compare(a, b, threshold(0, 0.25)).pass);
  EXPECT_TRUE(compare(a, b, threshold(0, 0.5)).pass);
}

TEST(ComparePolicies, HardFailAtTheLevelFails) {
  // One channel differs by 9; tolerance 255 lets every pixel through the fraction test.
  const Image a(4, 1, rgba(100, 100, 100));
  Image b = a;
  b.at(0, 0).g = 91;
  EXPECT_TRUE(compare(a, b, threshold(255, 0.0, 10)).pass);
  EXPECT_FALSE(compare(a, b, threshold(255, 0.0, 9)).pass);
  EXPECT_TRUE(compare(a, b, threshold(255)).pass);  // 256: off
}

TEST(ComparePolicies, ExactNeedsEveryComparedChannelEqual) {
  ComparePolicy exact;
  exact.kind = PolicyKind::exact;
  exact.tolerance = 255;  // ignored by exact
  exact.max_fraction = 1.0;
  const Image a(2, 2, rgba(10, 10, 10));
  EXPECT_TRUE(compare(a, a, exact).pass);
  Image b = a;
  b.at(1, 1).r = 11;
  EXPECT_FALSE(compare(a, b, exact).pass);
  Image alpha_only = a;
  alpha_only.at(0, 0).a = 0;
  EXPECT_TRUE(compare(a, alpha_only, exact).pass);
  exact.include_alpha = true;
  EXPECT_FALSE(compare(a, alpha_only, exact).pass);
}

// 8x6, black left of `edge`, `white` from it on.
Image edge_image(int edge, Rgba8 white = rgba(255, 255, 255)) {
  Image image(8, 6, rgba(0, 0, 0));
  for (int y = 0; y < 6; ++y)
    for (int x = edge; x < 8; ++x) image.at(x, y) = white;
  return image;
}

TEST(ComparePolicies, PositionTolerantShiftedEdge) {
  // The edge moves from x = 4 to x = 5: column 4 (6 pixels) differs by 255. Each of those pixels
  // finds its colour one pixel away in the other image, in both directions.
  const Image a = edge_image(4), b = edge_image(5);
  for (const auto& [first, second] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const CompareResult at_1 = compare(*first, *second, position_tolerant(1));
    EXPECT_TRUE(at_1.pass);
    EXPECT_EQ(at_1.pixels_over_tolerance, 0u);
    EXPECT_EQ(at_1.pixels_differing, 6u);  // the metrics still see the difference
    EXPECT_EQ(at_1.max_abs_overall, 255);
    const CompareResult at_0 = compare(*first, *second, position_tolerant(0));
    EXPECT_FALSE(at_0.pass);
    EXPECT_EQ(at_0.pixels_over_tolerance, 6u);
    EXPECT_DOUBLE_EQ(at_0.fraction_over_tolerance, 6.0 / 48.0);
  }
  ComparePolicy with_hard_fail = position_tolerant(1);
  with_hard_fail.hard_fail = 255;  // the raw difference is 255
  EXPECT_FALSE(compare(a, b, with_hard_fail).pass);
}

TEST(ComparePolicies, PositionTolerantChecksBothWays) {
  // B has one white pixel in black. From A to B every black pixel finds black nearby, but from B
  // to A the white pixel finds no white: one failing pixel, whichever side is first.
  const Image a(5, 5, rgba(0, 0, 0));
  Image b = a;
  b.at(2, 2) = rgba(255, 255, 255);
  for (int radius : {1, 2}) {
    const CompareResult ab = compare(a, b, position_tolerant(radius));
    EXPECT_FALSE(ab.pass);
    EXPECT_EQ(ab.pixels_over_tolerance, 1u);
    const CompareResult ba = compare(b, a, position_tolerant(radius));
    EXPECT_FALSE(ba.pass);
    EXPECT_EQ(ba.pixels_over_tolerance, 1u);
  }
}

TEST(ComparePolicies, PositionTolerantUsesTheTolerance) {
  // As the shifted edge, but B's white is 250: the nearest match is 5 away in each channel.
  const Image a = edge_image(4), b = edge_image(5, rgba(250, 250, 250));
  EXPECT_TRUE(compare(a, b, position_tolerant(1, 5)).pass);
  EXPECT_FALSE(compare(a, b, position_tolerant(1, 4)).pass);
}

TEST(ComparePolicies, DefaultsAreDocumented) {
  const ComparePolicy p;
  EXPECT_EQ(p.kind, PolicyKind::threshold);
  EXPECT_EQ(p.tolerance, 0);
  EXPECT_EQ(p.max_fraction, 0.0);
  EXPECT_EQ(p.hard_fail, 256);
  EXPECT_EQ(p.radius, 1);
  EXPECT_FALSE(p.include_alpha);
}

TEST(ComparePolicies, NegativeSettingsAreInputErrors) {
  const Image a(2, 2);
  ComparePolicy p;
  p.tolerance = -1;
  EXPECT_THROW(compare(a, a, p), InputError);
  p = ComparePolicy{};
  p.radius = -1;
  EXPECT_THROW(compare(a, a, p), InputError);
  p = ComparePolicy{};
  p.max_fraction = -0.1;
  EXPECT_THROW(compare(a, a, p), InputError);
}

// --- Causes on Frames ----------------------------------------------------------------------

TEST(CompareCauses, EachDifferingPixelClassified) {
  constexpr std::uint32_t none = Frame::no_primitive;
  // pixel:  0 bg/bg same  1 bg/5 differ  2 3/7 differ  3 3/3 differ  4 3/7 same
  //         5 2/bg differ 6 bg/bg differ
  Frame a(7, 1, rgba(0, 0, 0), 0.0f), b(7, 1, rgba(0, 0, 0), 0.0f);
  a.primitive = {none, none, 3, 3, 3, 2, none};
  b.primitive = {none, 5, 7, 3, 7, none, none};
  const bool differ[7] = {false, true, true, true, false, true, true};
  for (int i = 0; i < 7; ++i)
    if (differ[i]) b.colour[i] = rgba(0, 0, 9);
  const CompareResult r = compare(a, b, ComparePolicy{});
  ASSERT_TRUE(r.causes.has_value());
  EXPECT_EQ(r.causes->coverage, 2u);    // pixels 1 and 5
  EXPECT_EQ(r.causes->visibility, 1u);  // pixel 2 (pixel 4 has other ids but equal colour)
  EXPECT_EQ(r.causes->shading, 2u);     // pixel 3, and 6: background on both sides
  EXPECT_EQ(r.cause_map,
            (std::vector<Cause>{Cause::none, Cause::coverage, Cause::visibility, Cause::shading,
                                Cause::none, Cause::coverage, Cause::shading}));
  EXPECT_EQ(r.pixels_differing, 5u);
}

TEST(CompareCauses, NoIdsNoCauses) {
  Frame a(3, 2, rgba(0, 0, 0), 0.0f), b = a;
  b.colour[0] = rgba(1, 0, 0);
  b.primitive.clear();
  const CompareResult r = compare(a, b, ComparePolicy{});
  EXPECT_FALSE(r.causes.has_value());
  EXPECT_TRUE(r.cause_map.empty());
  EXPECT_EQ(r.pixels_differing, 1u);
}

TEST(CompareCauses, IdenticalFramesCountNothing) {
  const Frame a(3, 2, rgba(0, 0, 0), 0.0f);
  const CompareResult r = compare(a, a, ComparePolicy{});
  ASSERT_TRUE(r.causes.has_value());
  EXPECT_EQ(r.causes->coverage + r.causes->visibility + r.causes->shading, 0u);
  EXPECT_EQ(r.cause_map, std::vector<Cause>(6, Cause::none));
}

// --- Errors ----------------------------------------------------------------------------------

TEST(CompareErrors, SizeMismatchNamesBothSizes) {
  try {
    compare(Image(3, 2), Image(2, 3), ComparePolicy{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("3x2"), std::string::npos) << message;
    EXPECT_NE(message.find("2x3"), std::string::npos) << message;
  }
  EXPECT_THROW(compare(Frame(4, 4, {}, 0.0f), Frame(4, 5, {}, 0.0f), ComparePolicy{}), InputError);
}

// --- A plain reference loop on large pairs (the threaded path) ----------------------------

// Noise, seeded; alpha opaque.
Image noise(int w, int h, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> channel(0, 255);
  Image image(w, h);
  for (Rgba8& p : image.pixels) p = rgba(channel(random), channel(random), channel(random));
  return image;
}

// A copy with about `fraction` of its pixels moved by up to +-spread per channel, clamped;
// alpha too when `alpha`.
Image perturb(const Image& image, double fraction, int spread, unsigned seed, bool alpha = false) {
  std::mt19937 random(seed);
  std::bernoulli_distribution pick(fraction);
  std::uniform_int_distribution<int> delta(-spread, spread);
  auto move = [&](std::uint8_t& c) { c = std::uint8_t(std::clamp(c + delta(random), 0, 255)); };
  Image out = image;
  for (Rgba8& p : out.pixels) {
    if (!pick(random)) continue;
    move(p.r);
    move(p.g);
    move(p.b);
    if (alpha) move(p.a);
  }
  return out;
}

// What the metrics mean, written as directly as possible.
struct Reference {
  int max_abs[4] = {0, 0, 0, 0};
  double sum = 0, sum_squares = 0;
  std::size_t differing = 0, over = 0;
  std::array<std::size_t, 256> histogram{};
  int worst_x = 0, worst_y = 0, worst = -1;
  int densest_x = 0, densest_y = 0;
  std::size_t densest = 0;
};

Reference reference(const Image& a, const Image& b, int tolerance, bool alpha) {
  Reference ref;
  const int w = a.width, h = a.height, channels = alpha ? 4 : 3;
  std::vector<int> differs(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = a.at(x, y), q = b.at(x, y);
      const int d[4] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                        std::abs(p.a - q.a)};
      int m = 0;
      for (int c = 0; c < 4; ++c) ref.max_abs[c] = std::max(ref.max_abs[c], d[c]);
      for (int c = 0; c < channels; ++c) {
        m = std::max(m, d[c]);
        ref.sum += d[c];
        ref.sum_squares += double(d[c]) * d[c];
      }
      ref.differing += m > 0;
      ref.over += m > tolerance;
      ++ref.histogram[m];
      if (m > ref.worst) ref.worst = m, ref.worst_x = x, ref.worst_y = y;
      differs[std::size_t(y) * w + x] = m > 0;
    }
  // Densest: every window counted from scratch.
  const int k = std::min({16, w, h});
  for (int y0 = 0; y0 + k <= h; ++y0)
    for (int x0 = 0; x0 + k <= w; ++x0) {
      std::size_t count = 0;
      for (int y = y0; y < y0 + k; ++y)
        for (int x = x0; x < x0 + k; ++x) count += differs[std::size_t(y) * w + x];
      if (count > ref.densest) ref.densest = count, ref.densest_x = x0, ref.densest_y = y0;
    }
  return ref;
}

void expect_matches_reference(const Image& a, const Image& b, int tolerance, bool alpha) {
  ComparePolicy policy = threshold(tolerance);
  policy.include_alpha = alpha;
  const CompareResult r = compare(a, b, policy);
  const Reference ref = reference(a, b, tolerance, alpha);
  const double samples = double(a.width) * a.height * (alpha ? 4 : 3);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(r.max_abs[c], ref.max_abs[c]) << "channel " << c;
  EXPECT_NEAR(r.mean_abs, ref.sum / samples, 1e-12);
  EXPECT_NEAR(r.rmse, std::sqrt(ref.sum_squares / samples), 1e-12);
  EXPECT_EQ(r.pixels_differing, ref.differing);
  EXPECT_EQ(r.pixels_over_tolerance, ref.over);
  EXPECT_EQ(r.histogram, ref.histogram);
  EXPECT_EQ(r.worst.error, ref.worst);
  EXPECT_EQ(r.worst.x, ref.worst_x);
  EXPECT_EQ(r.worst.y, ref.worst_y);
  EXPECT_EQ(r.densest.count, ref.densest);
  EXPECT_EQ(r.densest.x, ref.densest_x);
  EXPECT_EQ(r.densest.y, ref.densest_y);
}

TEST(CompareReference, LargeSparsePairAgrees) {
  // 640x480 is past the size where compare starts threads. A few scattered differences, a
  // dense cluster near the bottom (in the last thread's rows), and one worst pixel in the
  // middle row tied with one later: the first must win across the thread boundary.
  const Image a = noise(640, 480, 1);
  Image b = perturb(a, 0.002, 20, 2);
  for (int y = 450; y < 470; ++y)
    for (int x = 600; x < 630; x += 2) b.at(x, y).g ^= 1;
  b.at(3, 240) = rgba(a.at(3, 240).r ^ 255, a.at(3, 240).g, a.at(3, 240).b);
  b.at(5, 470) = rgba(a.at(5, 470).r ^ 255, a.at(5, 470).g, a.at(5, 470).b);
  expect_matches_reference(a, b, 3, false);
  expect_matches_reference(a, b, 3, true);
}

TEST(CompareReference, LargeDensePairWithAlphaAgrees) {
  const Image a = noise(700, 500, 3);
  const Image b = perturb(a, 0.5, 60, 4, true);
  expect_matches_reference(a, b, 10, false);
  expect_matches_reference(a, b, 10, true);
}

TEST(CompareReference, RowsWiderThanOneSegmentAgree) {
  // 5000 pixels a row: compare works through a row in runs of 4096 pixels, so the sums, maxima
  // and the worst pixel must carry across the join at x = 4096 (the worst sits just after it).
  const Image a = noise(5000, 60, 8);
  Image b = perturb(a, 0.05, 25, 9);
  b.at(4100, 30) = rgba(a.at(4100, 30).r ^ 255, a.at(4100, 30).g, a.at(4100, 30).b);
  expect_matches_reference(a, b, 4, false);
  expect_matches_reference(a, b, 4, true);
}

TEST(CompareReference, LargeFramesCauses) {
  // Ids in stripes; b's ids and colours disagree in known places. Counted here directly.
  const int w = 600, h = 480;
  Frame a(w, h, rgba(0, 0, 0), 0.0f);
  std::mt19937 random(5);
  std::uniform_int_distribution<int> pick(0, 9);
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    a.primitive[i] = (i / 7) % 5 == 0 ? Frame::no_primitive : std::uint32_t(i / 7 % 13);
    a.colour[i] = rgba(int(i % 256), 10, 20);
  }
  Frame b = a;
  CauseCounts expected;
  for (std::size_t i = 0; i < b.colour.size(); ++i) {
    const int choice = pick(random);
    if (choice == 0) b.primitive[i] = Frame::no_primitive;
    if (choice == 1) b.primitive[i] = 1000;
    if (choice <= 2) b.colour[i].g = 11;
    if (b.colour[i] == a.colour[i]) continue;
    const bool bg_a = a.primitive[i] == Frame::no_primitive;
    const bool bg_b = b.primitive[i] == Frame::no_primitive;
    if (a.primitive[i] == b.primitive[i])
      ++expected.shading;
    else if (bg_a != bg_b)
      ++expected.coverage;
    else
      ++expected.visibility;
  }
  const CompareResult r = compare(a, b, ComparePolicy{});
  ASSERT_TRUE(r.causes.has_value());
  EXPECT_EQ(r.causes->coverage, expected.coverage);
  EXPECT_EQ(r.causes->visibility, expected.visibility);
  EXPECT_EQ(r.causes->shading, expected.shading);
  EXPECT_GT(expected.coverage * expected.visibility * expected.shading, 0u);
}

TEST(CompareReference, LargePositionTolerantAgrees) {
  // Noise shifted right by one pixel in its lower half, plus a few changed pixels: the check,
  // written directly here, both ways over the clipped square neighbourhood.
  const int w = 640, h = 480, radius = 1, tolerance = 2;
  const Image a = noise(w, h, 6);
  Image b = a;
  for (int y = h / 2; y < h; ++y)
    for (int x = 1; x < w; ++x) b.at(x, y) = a.at(x - 1, y);
  b = perturb(b, 0.001, 30, 7);
  auto matches = [&](const Image& from, const Image& to, int x, int y) {
    for (int v = std::max(0, y - radius); v <= std::min(h - 1, y + radius); ++v)
      for (int u = std::max(0, x - radius); u <= std::min(w - 1, x + radius); ++u) {
        const Rgba8 p = from.at(x, y), q = to.at(u, v);
        if (std::abs(p.r - q.r) <= tolerance && std::abs(p.g - q.g) <= tolerance &&
            std::abs(p.b - q.b) <= tolerance)
          return true;
      }
    return false;
  };
  std::size_t failing = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) failing += !(matches(a, b, x, y) && matches(b, a, x, y));
  const CompareResult r = compare(a, b, position_tolerant(radius, tolerance));
  EXPECT_EQ(r.pixels_over_tolerance, failing);
  EXPECT_GT(failing, 0u);
  EXPECT_LT(failing, std::size_t(w) * h / 100);  // the shift itself is forgiven
}

// --- Agreement with ImageMagick and OpenImageIO --------------------------------------------

struct CommandOutput {
  int status = -1;
  std::string text;  // stdout and stderr together
};

CommandOutput run_command(const std::string& command) {
  CommandOutput out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.text.append(buffer, n);
  const int status = pclose(pipe);
  out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// The number following the first match of `pattern` (a regex whose group 1 is the number).
double parse_number(const std::string& text, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(pattern))) {
    ADD_FAILURE() << "no match for /" << pattern << "/ in:\n" << text;
    return std::nan("");
  }
  return std::stod(match[1].str());
}

const std::string number = R"(([-+0-9.eE]+))";

// ImageMagick `compare -metric M`: prints on stderr, exit 0 similar, 1 dissimilar, 2 error.
std::string imagemagick(const std::string& metric, const std::string& a, const std::string& b) {
  // -channel RGB: average over the three colour channels, as our default does.
  const CommandOutput out =
      run_command("compare -channel RGB -metric " + metric + " '" + a + "' '" + b + "' null:");
  EXPECT_TRUE(out.status == 0 || out.status == 1)
      << "ImageMagick compare (Debian package imagemagick) is required; status " << out.status
      << ":\n"
      << out.text;
  return out.text;
}

std::string idiff(const std::string& a, const std::string& b, double fail) {
  const std::string level = std::to_string(fail);
  const CommandOutput out =
      run_command("idiff -fail " + level + " -warn " + level + " '" + a + "' '" + b + "'");
  // idiff exits 0 pass, 1 warning, 2 failure; 127 from the shell when it is not installed.
  EXPECT_TRUE(out.status >= 0 && out.status <= 3)
      << "OpenImageIO idiff (Debian package openimageio-tools) is required; status " << out.status
      << ":\n"
      << out.text;
  return out.text;
}

class CompareAgainstTools : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(CompareAgainstTools, ImageMagickAndIdiffAgree) {
  const auto [w, h] = GetParam();
  TempDir dir;
  const Image a = noise(w, h, 11);
  const Image b = perturb(a, 0.3, 40, 12);
  const std::string file_a = dir.file("a.png"), file_b = dir.file("b.png");
  save_png(file_a, a);
  save_png(file_b, b);
  const CompareResult r = compare(a, b, ComparePolicy{});
  ASSERT_GT(r.pixels_differing, 0u);

  // ImageMagick, over RGB. AE: pixels differing; MAE and RMSE print "value (normalised)", the
  // normalised figure times 255 is in our units; PSNR in dB.
  EXPECT_EQ(parse_number(imagemagick("AE", file_a, file_b), "^\\s*" + number),
            double(r.pixels_differing));
  const double im_mae = parse_number(imagemagick("MAE", file_a, file_b), "\\(" + number + "\\)");
  EXPECT_NEAR(im_mae * 255, r.mean_abs, 1e-4 * r.mean_abs) << "ImageMagick MAE";
  const double im_rmse = parse_number(imagemagick("RMSE", file_a, file_b), "\\(" + number + "\\)");
  EXPECT_NEAR(im_rmse * 255, r.rmse, 1e-4 * r.rmse) << "ImageMagick RMSE";
  const double im_psnr = parse_number(imagemagick("PSNR", file_a, file_b), "^\\s*" + number);
  ASSERT_TRUE(r.psnr.has_value());
  EXPECT_NEAR(im_psnr, *r.psnr, 1e-3) << "ImageMagick PSNR";
  // Both sides' figures, for the XML report (--gtest_output=xml).
  auto record = [](const char* key, double theirs, double ours) {
    ::testing::Test::RecordProperty(key,
                                    std::to_string(theirs) + " vs ours " + std::to_string(ours));
  };
  record("imagemagick_mae", im_mae * 255, r.mean_abs);
  record("imagemagick_rmse", im_rmse * 255, r.rmse);
  record("imagemagick_psnr", im_psnr, *r.psnr);

  // idiff averages over all four channels (alpha is opaque on both sides, so it adds zeros):
  // set against our figures with alpha compared. Its values are normalised to [0, 1].
  ComparePolicy with_alpha;
  with_alpha.include_alpha = true;
  const CompareResult r4 = compare(a, b, with_alpha);
  const std::string oiio = idiff(file_a, file_b, 0.0);
  EXPECT_NEAR(parse_number(oiio, "Mean error = " + number) * 255, r4.mean_abs, 1e-4 * r4.mean_abs);
  EXPECT_NEAR(parse_number(oiio, "RMS error = " + number) * 255, r4.rmse, 1e-4 * r4.rmse);
  ASSERT_TRUE(r4.psnr.has_value());
  EXPECT_NEAR(parse_number(oiio, "Peak SNR = " + number), *r4.psnr, 1e-3);
  EXPECT_NEAR(parse_number(oiio, "Max error\\s*= " + number) * 255, r.max_abs_overall, 1e-3);
  // Where idiff found its maximum, our error image holds the maximum too.
  const int max_x = int(parse_number(oiio, "@ \\((\\d+),"));
  const int max_y = int(parse_number(oiio, "@ \\(\\d+, (\\d+)"));
  ASSERT_TRUE(max_x >= 0 && max_x < w && max_y >= 0 && max_y < h);
  EXPECT_EQ(r.error[std::size_t(max_y) * w + max_x], r.max_abs_overall);
  EXPECT_EQ(parse_number(oiio, "(\\d+) pixels \\([^)]*\\) over"), double(r.pixels_differing));
  record("idiff_mean", parse_number(oiio, "Mean error = " + number) * 255, r4.mean_abs);
  record("idiff_rms", parse_number(oiio, "RMS error = " + number) * 255, r4.rmse);
  record("idiff_psnr", parse_number(oiio, "Peak SNR = " + number), *r4.psnr);

  // A tolerance of 5: idiff fails a pixel whose difference exceeds 5.5 / 255.
  const std::string oiio_5 = idiff(file_a, file_b, 5.5 / 255);
  EXPECT_EQ(parse_number(oiio_5, "(\\d+) pixels \\([^)]*\\) over"),
            double(compare(a, b, threshold(5)).pixels_over_tolerance));
}

INSTANTIATE_TEST_SUITE_P(GeneratedPairs, CompareAgainstTools,
                         ::testing::Values(std::pair{64, 48}, std::pair{640, 480}),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

}  // namespace
}  // namespace pipediff
