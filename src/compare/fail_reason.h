// Why a comparison failed, in one line a person reads: each limit of the policy that the figures
// passed, with the figures. The terminal lines and JSON of compare and diff, and the suite's
// messages, all say it with this one function.
#pragma once

#include <string>

#include "compare/compare.h"

namespace pipediff {

// Empty when result.pass. Otherwise every limit that applies, joined by "; ", e.g.
//   exact: 1,234 pixels differ
//   threshold: 2.31% of pixels (1,234) over tolerance 1 (limit 0.10%)
//   hard fail: max_abs 200 >= 200
//   position-tolerant: 12 pixels have no match within 1 pixel at tolerance 2
std::string fail_reason(const CompareResult& result, const ComparePolicy& policy);

}  // namespace pipediff
