// Outcome names as the CTS and deqp-runner spell them.
#include <array>

#include "base/error.h"
#include "suite/suite_result.h"

namespace pipediff {
namespace {

constexpr std::array<std::string_view, 7> names = {
    "Pass", "Fail", "NotSupported", "QualityWarning", "Flake", "InternalError", "Timeout"};

}  // namespace

std::string_view outcome_name(Outcome outcome) { return names[std::size_t(outcome)]; }

Outcome parse_outcome(std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return Outcome(i);
  }
  throw InputError("unknown outcome '" + std::string(name) +
                   "': use Pass, Fail, NotSupported, QualityWarning, Flake, InternalError or "
                   "Timeout");
}

bool is_failure(Outcome outcome) {
  return outcome == Outcome::fail || outcome == Outcome::internal_error ||
         outcome == Outcome::timeout;
}

}  // namespace pipediff
