// How explain and lesson weigh a comparison: by the pixels that differ, by how much they differ
// (the summed absolute difference over pixels and channels), or by the largest difference. A
// one-step change on many pixels and a large change on a few rank differently: abs, the default,
// weighs both, and shares of it add up to the total difference as shares of pixels do.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "compare/compare.h"

namespace pipediff {

enum class Measure { pixels, abs, max };
inline constexpr std::array<Measure, 3> all_measures{Measure::pixels, Measure::abs, Measure::max};

std::string_view measure_name(Measure measure);  // "pixels", "abs", "max"
// What it counts, for a table's heading: "pixels differing", ...
std::string_view measure_meaning(Measure measure);
// Throws InputError naming the three for anything else.
Measure parse_measure(std::string_view name);

// A comparison under every measure, or the change between two comparisons.
struct Magnitudes {
  long long pixels = 0, abs = 0, max = 0;

  long long of(Measure measure) const;
  friend Magnitudes operator-(const Magnitudes& after, const Magnitudes& before) {
    return {after.pixels - before.pixels, after.abs - before.abs, after.max - before.max};
  }
  friend Magnitudes operator+(const Magnitudes& x, const Magnitudes& y) {
    return {x.pixels + y.pixels, x.abs + y.abs, x.max + y.max};
  }
  friend bool operator==(const Magnitudes&, const Magnitudes&) = default;
};

Magnitudes magnitudes(const CompareResult& result);

// A value for the terminal in its measure's units: "1,234" pixels, abs, max.
std::string format_measure(double value, bool signed_value);

}  // namespace pipediff
