// The comparison policy on the command line, shared by compare and diff.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "compare/compare.h"

namespace pipediff {

struct PolicyOptions {
  std::string kind = "threshold";
  ComparePolicy policy;
  // The options as add_policy_options declared them: make_policy refuses one that was given
  // where the policy does not read it.
  const CLI::Option *tolerance = nullptr, *max_fraction = nullptr, *hard_fail = nullptr,
                    *radius = nullptr;
};

void add_policy_options(CLI::App& command, PolicyOptions& options);

// Checks and returns the policy; throws InputError on out-of-range values and on an option the
// policy does not read (--radius under threshold, --tolerance under exact, ...).
ComparePolicy make_policy(const PolicyOptions& options);

}  // namespace pipediff
