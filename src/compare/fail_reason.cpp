// fail_reason: the limits of decide_pass (compare.cpp), each checked again against the figures
// and said in words.
#include "compare/fail_reason.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace pipediff {
namespace {

// 1234567 -> "1,234,567": counts of pixels are read, not parsed.
std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string pixels(std::size_t n) { return grouped(n) + (n == 1 ? " pixel" : " pixels"); }

// A fraction and its limit as percentages with two decimals, or more where two would hide what
// matters: a fraction just over its limit would print as the limit, a few pixels of a large
// image as 0.00%. A limit of none is "0%".
struct Percentages {
  std::string value, limit;
};
Percentages percentages(double fraction, double limit) {
  char value_text[48] = "", limit_text[48] = "";
  for (int decimals = 2; decimals <= 8; ++decimals) {
    std::snprintf(value_text, sizeof value_text, "%.*f%%", decimals, 100.0 * fraction);
    if (limit == 0.0)
      std::snprintf(limit_text, sizeof limit_text, "0%%");
    else
      std::snprintf(limit_text, sizeof limit_text, "%.*f%%", decimals, 100.0 * limit);
    const bool shows_value = fraction == 0.0 || std::atof(value_text) != 0.0;
    const bool shows_limit = limit == 0.0 || std::atof(limit_text) != 0.0;
    if (shows_value && shows_limit && std::string_view(value_text) != limit_text) break;
  }
  return {value_text, limit_text};
}

std::string hard_fail(const CompareResult& r, const ComparePolicy& policy) {
  if (r.max_abs_overall < policy.hard_fail) return "";
  return "hard fail: max_abs " + std::to_string(r.max_abs_overall) +
         " >= " + std::to_string(policy.hard_fail);
}

}  // namespace

std::string fail_reason(const CompareResult& result, const ComparePolicy& policy) {
  if (result.pass) return "";
  std::vector<std::string> reasons;
  switch (policy.kind) {
    case PolicyKind::exact:
      if (result.pixels_differing > 0)
        reasons.push_back("exact: " + pixels(result.pixels_differing) +
                          (result.pixels_differing == 1 ? " differs" : " differ"));
      break;
    case PolicyKind::threshold:
      if (result.fraction_over_tolerance > policy.max_fraction) {
        const Percentages p = percentages(result.fraction_over_tolerance, policy.max_fraction);
        reasons.push_back("threshold: " + p.value + " of pixels (" +
                          grouped(result.pixels_over_tolerance) + ") over tolerance " +
                          std::to_string(policy.tolerance) + " (limit " + p.limit + ")");
      }
      reasons.push_back(hard_fail(result, policy));
      break;
    case PolicyKind::position_tolerant:
      if (result.pixels_over_tolerance > 0)
        reasons.push_back("position-tolerant: " + pixels(result.pixels_over_tolerance) +
                          (result.pixels_over_tolerance == 1 ? " has" : " have") +
                          " no match within " + std::to_string(policy.radius) +
                          (policy.radius == 1 ? " pixel" : " pixels") + " at tolerance " +
                          std::to_string(policy.tolerance));
      reasons.push_back(hard_fail(result, policy));
      break;
  }
  std::string text;
  for (const std::string& reason : reasons) {
    if (reason.empty()) continue;
    text += (text.empty() ? "" : "; ") + reason;
  }
  // A result decided under another policy than the one given: say so rather than nothing.
  if (text.empty()) {
    text = std::string("fails the ") + policy_kind_name(policy.kind) + " policy";
  }
  return text;
}

}  // namespace pipediff
