// The comparer: metrics, per-pixel error and causes between two images or Frames of one size.
// All differences are absolute, per channel, in 0-255 units; pixels are row-major, top-left origin.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/named_values.h"
#include "image/colour.h"
#include "image/image.h"
#include "pipeline/frame.h"

namespace pipediff {

enum class PolicyKind {
  exact,              // pass: no compared channel differs (the other settings are not used)
  threshold,          // pass: fraction over tolerance <= max_fraction, max difference < hard_fail
  position_tolerant,  // pass: every pixel has a match within radius both ways, and hard_fail
};
// Each kind by the one name --policy, the manifest and the reports use, in the enum's order.
inline constexpr std::array<std::string_view, 3> policy_kind_names{"exact", "threshold",
                                                                   "position-tolerant"};
inline const char* policy_kind_name(PolicyKind kind) {
  return policy_kind_names[std::size_t(kind)].data();  // the literals end in a null
}
// The kind `name` names; false when it names none.
inline bool policy_kind_named(std::string_view name, PolicyKind& kind) {
  return value_named(policy_kind_names, name, kind);
}
// "unknown policy 'x'; use exact, threshold or position-tolerant"
inline std::string unknown_policy(std::string_view name) {
  return "unknown policy " + not_one_of(policy_kind_names, name);
}

// Defaults: threshold with tolerance 0, max_fraction 0 and hard_fail off, so the default
// passes only when no compared channel differs at all; radius 1 for position_tolerant.
struct ComparePolicy {
  PolicyKind kind = PolicyKind::threshold;
  // Per-channel tolerance: a pixel is "over tolerance" when any compared channel differs by more.
  int tolerance = 0;
  // The allowed fraction (0-1) of pixels over tolerance; a separate setting from tolerance.
  double max_fraction = 0.0;
  // No pixel may have a channel difference >= hard_fail (threshold and position_tolerant);
  // 256 turns it off.
  int hard_fail = 256;
  // position_tolerant: a pixel passes when some pixel of the other image within +-radius
  // (a square neighbourhood, clipped at the borders) matches it within tolerance, checked from
  // A to B and from B to A. max_fraction does not apply: every pixel must pass.
  int radius = 1;
  // Alpha joins the compared channels (max_abs_overall, mean_abs, rmse, error, pass).
  bool include_alpha = false;
};

// Why a differing pixel differs, when both sides carry primitive ids.
enum class Cause : std::uint8_t {
  none,        // the pixel does not differ
  coverage,    // exactly one side is background (Frame::no_primitive)
  visibility,  // both covered, a different primitive won
  shading,     // the same primitive (or background on both sides), a different colour
};

struct CauseCounts {
  std::size_t coverage = 0, visibility = 0, shading = 0;
};

struct CompareResult {
  bool identical = true;  // every byte equal, alpha included
  int width = 0, height = 0;
  int max_abs[4] = {0, 0, 0, 0};     // per channel r, g, b, a (alpha reported even when excluded)
  int max_abs_overall = 0;           // over the compared channels
  std::uint64_t sum_abs = 0;         // sum |d| over the pixels and the compared channels
  double mean_abs = 0.0;             // sum_abs / (3 W H) over RGB; / (4 W H) with alpha
  double rmse = 0.0;                 // sqrt(sum d^2 / (3 W H)), same channels as mean_abs
  std::optional<double> psnr;        // 20 log10(255 / rmse); nullopt when rmse is 0 (identical)
  std::size_t pixels_differing = 0;  // any compared channel differs
  // threshold and exact: pixels with a channel difference > tolerance; position_tolerant: the
  // pixels that fail the neighbourhood check.
  std::size_t pixels_over_tolerance = 0;
  double fraction_over_tolerance = 0.0;      // pixels_over_tolerance / (W H)
  std::array<std::size_t, 256> histogram{};  // of each pixel's maximum channel difference
  // The first pixel (row-major) with the largest maximum channel difference; a and b its values.
  struct {
    int x = 0, y = 0;
    Rgba8 a, b;
    int error = 0;
  } worst;
  // The k x k window (k = 16, or the smaller side of a smaller image) holding the most differing
  // pixels, over every position; x, y its top-left, the first in row-major order on ties.
  struct {
    int x = 0, y = 0, size = 0;
    std::size_t count = 0;
  } densest;
  std::optional<CauseCounts> causes;  // when both sides had primitive ids
  bool pass = true;
  std::vector<std::uint8_t> error;  // per pixel, row-major: maximum compared channel difference
  std::vector<Cause> cause_map;     // per pixel, row-major; empty without ids
};

// Throws InputError naming both sizes when they differ.
CompareResult compare(const Image& a, const Image& b, const ComparePolicy& policy);

// As for images, and classifies each differing pixel when both Frames carry primitive ids
// (primitive holds width * height entries on both sides).
CompareResult compare(const Frame& a, const Frame& b, const ComparePolicy& policy);

}  // namespace pipediff
