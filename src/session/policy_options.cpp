// --policy, --tolerance, --max-fraction, --hard-fail, --radius, --alpha.
#include "session/policy_options.h"

#include "base/error.h"

namespace pipediff {

void add_policy_options(CLI::App& command, PolicyOptions& options) {
  ComparePolicy& p = options.policy;
  command.add_option("--policy", options.kind, "exact, threshold or position-tolerant")
      ->capture_default_str();
  options.tolerance =
      command
          .add_option(
              "--tolerance", p.tolerance,
              "per-channel tolerance, 0-255: a pixel is over it when any channel differs by more")
          ->capture_default_str();
  options.max_fraction = command
                             .add_option("--max-fraction", p.max_fraction,
                                         "threshold: the fraction of pixels (0-1) allowed over the "
                                         "tolerance")
                             ->capture_default_str();
  options.hard_fail = command.add_option(
      "--hard-fail", p.hard_fail,
      "threshold and position-tolerant: no channel difference may reach this (1-255; default off)");
  options.radius = command
                       .add_option("--radius", p.radius,
                                   "position-tolerant: a match within +-radius pixels counts")
                       ->capture_default_str();
  command.add_flag("--alpha", p.include_alpha, "compare alpha too");
}

ComparePolicy make_policy(const PolicyOptions& options) {
  ComparePolicy policy = options.policy;
  if (!policy_kind_named(options.kind, policy.kind))
    throw InputError("--policy: " + unknown_policy(options.kind));
  if (policy.tolerance < 0 || policy.tolerance > 255)
    throw InputError("--tolerance must be 0 to 255");
  if (!(policy.max_fraction >= 0.0 && policy.max_fraction <= 1.0)) {
    throw InputError("--max-fraction must be 0 to 1");
  }
  if (policy.hard_fail < 1 || policy.hard_fail > 256)
    throw InputError("--hard-fail must be 1 to 255");
  if (policy.radius < 0 || policy.radius > 64) throw InputError("--radius must be 0 to 64");
  // An option the policy does not read would change nothing: say so rather than pass silently.
  auto refuse = [&](const CLI::Option* option, const char* name, const char* why) {
    if (option && option->count() > 0) {
      throw InputError(std::string(name) + " has no effect under --policy " + options.kind + ": " +
                       why);
    }
  };
  if (policy.kind == PolicyKind::exact) {
    const char* why = "every differing pixel fails it; use --policy threshold for a tolerance";
    refuse(options.tolerance, "--tolerance", why);
    refuse(options.max_fraction, "--max-fraction", why);
    refuse(options.hard_fail, "--hard-fail", why);
  }
  if (policy.kind != PolicyKind::position_tolerant) {
    refuse(options.radius, "--radius", "only --policy position-tolerant looks for a match nearby");
  }
  if (policy.kind == PolicyKind::position_tolerant) {
    refuse(options.max_fraction, "--max-fraction",
           "every pixel without a match within --radius fails it");
  }
  return policy;
}

}  // namespace pipediff
