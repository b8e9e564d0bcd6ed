// A baseline of expected failures, as deqp-runner's failures file: one `case name,Outcome` a
// line (# starts a comment). A run fails only on failures it does not list; a listed case that
// no longer fails is reported as fixed, so that the line can go.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "suite/suite_result.h"

namespace pipediff {

// Case name to the outcome it is expected to have. Throws InputError naming the file and line.
std::map<std::string, Outcome> load_baseline(const std::string& path);

// Each case's status against the baseline, parallel to `cases`.
std::vector<BaselineStatus> against_baseline(const std::vector<CaseResult>& cases,
                                             const std::map<std::string, Outcome>& baseline);

// The baseline's text for the failures of `cases`: what a new baseline would hold.
std::string baseline_text(const std::vector<CaseResult>& cases);

}  // namespace pipediff
