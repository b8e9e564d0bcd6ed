// fail_reason on small hand-made pairs: each limit of each policy, their joining, and the
// precision of the percentages. The expected figures are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <vector>

#include "compare/compare.h"
#include "compare/fail_reason.h"
#include "image/image.h"

namespace pipediff {
namespace {

const Rgba8 black{0, 0, 0, 255};

// A w x h black image with the pixels at `at` (row-major indices) set to grey level `value`.
Image with_pixels(int w, int h, const std::vector<int>& at, int value) {
  Image image(w, h, black);
  for (int i : at) image.pixels[i] = Rgba8{std::uint8_t(value), std::uint8_t(value), 0, 255};
  return image;
}

std::vector<int> first(int n) {
  std::vector<int> at;
  for (int i = 0; i < n; ++i) at.push_back(i);
  return at;
}

ComparePolicy policy(PolicyKind kind, int tolerance = 0, double max_fraction = 0.0,
                     int hard_fail = 256, int radius = 1) {
  ComparePolicy p;
  p.kind = kind;
  p.tolerance = tolerance;
  p.max_fraction = max_fraction;
  p.hard_fail = hard_fail;
  p.radius = radius;
  return p;
}

std::string reason(const Image& a, const Image& b, const ComparePolicy& p) {
  return fail_reason(compare(a, b, p), p);
}

TEST(FailReason, EmptyOnAPass) {
  const Image a(4, 4, black);
  const ComparePolicy exact = policy(PolicyKind::exact);
  EXPECT_EQ(reason(a, a, exact), "");
  // 2 of 16 pixels differ by 3: within tolerance 3, a pass under threshold.
  const ComparePolicy within = policy(PolicyKind::threshold, 3);
  EXPECT_TRUE(compare(a, with_pixels(4, 4, {1, 2}, 3), within).pass);
  EXPECT_EQ(reason(a, with_pixels(4, 4, {1, 2}, 3), within), "");
}

TEST(FailReason, ExactCountsDifferingPixels) {
  const ComparePolicy exact = policy(PolicyKind::exact);
  EXPECT_EQ(reason(Image(2, 2, black), with_pixels(2, 2, {3}, 1), exact), "exact: 1 pixel differs");
  EXPECT_EQ(reason(Image(2, 2, black), with_pixels(2, 2, {0, 1, 3}, 9), exact),
            "exact: 3 pixels differ");
  // 1,234 of a 40 x 40 image's 1,600 pixels: the count is grouped by thousands.
  EXPECT_EQ(reason(Image(40, 40, black), with_pixels(40, 40, first(1234), 1), exact),
            "exact: 1,234 pixels differ");
}

TEST(FailReason, ThresholdNamesTheFractionToleranceAndLimit) {
  // 10 x 10 = 100 pixels: 3 differ by 5 and 2 by 1. Tolerance 1: 3 over it, 3% > limit 1%.
  Image b = with_pixels(10, 10, {0, 1, 2}, 5);
  b.pixels[50] = b.pixels[51] = Rgba8{1, 0, 0, 255};
  EXPECT_EQ(reason(Image(10, 10, black), b, policy(PolicyKind::threshold, 1, 0.01)),
            "threshold: 3.00% of pixels (3) over tolerance 1 (limit 1.00%)");
  // The default policy: no pixel may differ at all; 5 of 100 over tolerance 0.
  EXPECT_EQ(reason(Image(10, 10, black), b, ComparePolicy{}),
            "threshold: 5.00% of pixels (5) over tolerance 0 (limit 0%)");
}

TEST(FailReason, PercentagesKeepTheDigitsThatMatter) {
  // 400 x 250 = 100,000 pixels, limit 0.1% = 100 pixels; 101 over: 0.101% against 0.100%,
  // which two decimals would both print as 0.10%.
  EXPECT_EQ(reason(Image(400, 250, black), with_pixels(400, 250, first(101), 7),
                   policy(PolicyKind::threshold, 0, 0.001)),
            "threshold: 0.101% of pixels (101) over tolerance 0 (limit 0.100%)");
  // 1 of 512 x 512 = 262,144 pixels is 0.000381%: four decimals show it (0.0004%).
  EXPECT_EQ(reason(Image(512, 512, black), with_pixels(512, 512, {7}, 7), ComparePolicy{}),
            "threshold: 0.0004% of pixels (1) over tolerance 0 (limit 0%)");
}

TEST(FailReason, HardFailAloneAndJoinedWithTheThreshold) {
  // One pixel of 100 differs by 200: max_fraction 1 lets every pixel be over tolerance, so only
  // the hard limit fails.
  const Image a(10, 10, black), b = with_pixels(10, 10, {42}, 200);
  EXPECT_EQ(reason(a, b, policy(PolicyKind::threshold, 0, 1.0, 200)),
            "hard fail: max_abs 200 >= 200");
  EXPECT_EQ(reason(a, b, policy(PolicyKind::threshold, 0, 1.0, 201)), "");
  // With no fraction allowed both limits are passed: 1% > 0%, and 200 >= 150.
  EXPECT_EQ(reason(a, b, policy(PolicyKind::threshold, 0, 0.0, 150)),
            "threshold: 1.00% of pixels (1) over tolerance 0 (limit 0%); hard fail: max_abs 200 "
            ">= 150");
}

TEST(FailReason, PositionTolerantCountsPixelsWithoutAMatch) {
  // 8 x 1: A's bright pixel at x = 1, B's at x = 5. Within radius 1 neither finds its bright
  // partner (x 0-2 of B and x 4-6 of A are black): 2 pixels have no match.
  const Image a = with_pixels(8, 1, {1}, 255), b = with_pixels(8, 1, {5}, 255);
  EXPECT_EQ(reason(a, b, policy(PolicyKind::position_tolerant, 2, 0.0, 256, 1)),
            "position-tolerant: 2 pixels have no match within 1 pixel at tolerance 2");
  // Radius 4 reaches across: a pass.
  EXPECT_EQ(reason(a, b, policy(PolicyKind::position_tolerant, 2, 0.0, 256, 4)), "");
  // Moved by one, radius 1 matches both, and only the hard limit fails (255 >= 100).
  const Image near = with_pixels(8, 1, {2}, 255);
  EXPECT_EQ(reason(a, near, policy(PolicyKind::position_tolerant, 0, 0.0, 100, 1)),
            "hard fail: max_abs 255 >= 100");
  // One pixel without a match, radius 0: singular nouns.
  const Image one = with_pixels(1, 1, {0}, 9);
  EXPECT_EQ(reason(Image(1, 1, black), one, policy(PolicyKind::position_tolerant, 2, 0.0, 256, 0)),
            "position-tolerant: 1 pixel has no match within 0 pixels at tolerance 2");
}

TEST(FailReason, AResultOfAnotherPolicySaysWhichItFails) {
  // A failure whose figures meet the policy given (decided under another): still a reason.
  CompareResult r;
  r.width = r.height = 2;
  r.pass = false;
  EXPECT_EQ(fail_reason(r, policy(PolicyKind::threshold, 5)), "fails the threshold policy");
}

}  // namespace
}  // namespace pipediff
