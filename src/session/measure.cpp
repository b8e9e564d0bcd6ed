#include "session/measure.h"

#include <cmath>
#include <cstdio>

#include "base/error.h"

namespace pipediff {

std::string_view measure_name(Measure measure) {
  switch (measure) {
    case Measure::pixels: return "pixels";
    case Measure::abs: return "abs";
    case Measure::max: return "max";
  }
  return "?";
}

std::string_view measure_meaning(Measure measure) {
  switch (measure) {
    case Measure::pixels: return "pixels differing";
    case Measure::abs: return "summed absolute difference";
    case Measure::max: return "largest channel difference";
  }
  return "?";
}

Measure parse_measure(std::string_view name) {
  for (const Measure measure : all_measures) {
    if (name == measure_name(measure)) return measure;
  }
  throw InputError("--measure: '" + std::string(name) +
                   "' is not a measure; use pixels (how many differ), abs (the summed absolute "
                   "difference) or max (the largest difference)");
}

long long Magnitudes::of(Measure measure) const {
  switch (measure) {
    case Measure::pixels: return pixels;
    case Measure::abs: return abs;
    case Measure::max: return max;
  }
  return 0;
}

Magnitudes magnitudes(const CompareResult& result) {
  return {(long long)result.pixels_differing, (long long)result.sum_abs,
          (long long)result.max_abs_overall};
}

std::string format_measure(double value, bool signed_value) {
  // Thousands separated, so that 16259 and 162590 read apart; a fraction only where shares have
  // one.
  const double rounded = std::round(value * 10.0) / 10.0;
  const bool whole = rounded == std::round(rounded);
  char digits[64];
  std::snprintf(digits, sizeof digits, whole ? "%.0f" : "%.1f", std::fabs(rounded));
  std::string text(digits);
  const std::size_t point = text.find('.');
  for (long long k = (long long)(point == std::string::npos ? text.size() : point) - 3; k > 0;
       k -= 3) {
    text.insert(std::size_t(k), ",");
  }
  if (rounded < 0) return "-" + text;
  return (signed_value && rounded > 0 ? "+" : "") + text;
}

}  // namespace pipediff
