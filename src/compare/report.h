// Reports of a comparison: the JSON other tools script against (its keys, listed below, are a
// contract) and a self-contained HTML page with every picture embedded.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compare/compare.h"
#include "pipeline/frame.h"

namespace pipediff {

// One side of a diff: what drew it.
struct SideInfo {
  std::string pipeline, context, rules;
  DeviceInfo device;
  std::vector<std::string> kept_rules;
  // Each rule's value, {name, value} in the rule table's order (rule_settings); empty for a side
  // no pipeline drew.
  std::vector<std::pair<std::string, std::string>> settings;
  // The rules as asked for (`--rules`: "notes", "gl", "notes,falloff=gl"); empty for a side no
  // pipeline drew. diff's report names the comparison from both (comparison_name).
  std::string asked_rules;
};

// A rule on which the two sides differ, with each side's value.
struct RuleDifference {
  std::string rule, a, b;
};
// In the rule table's order; none when either side has no settings.
std::vector<RuleDifference> differing_rules(const SideInfo& a, const SideInfo& b);

// What was compared, as the command line named it: compare's two files, or diff's two
// pipelines and its scene (scene empty for compare: left out).
struct ReportInputs {
  std::string a, b, scene;
};

// The JSON texts (indented) other tools read. Keys: version, inputs {a, b, scene (diff)},
// identical, width, height, max_abs, mean_abs, rmse, psnr, pixels_differing,
// pixels_over_tolerance, fraction_over_tolerance, worst {x, y, a, b}, causes (when known), pass,
// reason (fail_reason, only when pass is false); then `compare` adds policy, and `diff` adds a,
// b, policy, comparison (when both sides were asked for rules) and rules_that_differ
// [{rule, a, b}]. diff's inputs are a's and b's pipelines and
// `scene`.
std::string compare_report_json(const CompareResult& result, const ComparePolicy& policy,
                                const ReportInputs& inputs);
std::string diff_report_json(const CompareResult& result, const ComparePolicy& policy,
                             const SideInfo& a, const SideInfo& b, const std::string& scene = "");

// What `--json` gets when the command ends in an error: {"error": message, "version",
// "exit": exit_code}.
std::string error_report_json(const std::string& message, int exit_code);

// A page that opens from disk: the figures, both sides' descriptions, and the PNGs of `dir`
// (a.png, b.png, heatmap.png, mask.png, composite.png) embedded as data URIs, with report.json
// and what it leaves out: the densest window and the error histogram.
std::string diff_report_html(const CompareResult& result, const ComparePolicy& policy,
                             const SideInfo& a, const SideInfo& b, const std::string& scene,
                             const std::string& dir);

}  // namespace pipediff
