// The comparison policy on the command line, shared by compare and diff.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "compare/compare.h"

namespace pipediff {

struct PolicyOptions {
  std::string kind = "threshold";
  ComparePolicy policy;
};

void add_policy_options(CLI::App& command, PolicyOptions& options);

// Checks and returns the policy; throws InputError on out-of-range values.
ComparePolicy make_policy(const PolicyOptions& options);

}  // namespace pipediff
