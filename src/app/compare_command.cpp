// pipediff compare A.png B.png: exit 0 when B matches A under the policy, 1 when not, 2 on error.
#include <cstdio>
#include <memory>

#include "base/error.h"
#include "base/output_file.h"
#include "commands.h"
#include "compare/diff_pictures.h"
#include "compare/fail_reason.h"
#include "compare/report.h"
#include "session/policy_options.h"

namespace pipediff {
namespace {

struct Options {
  std::string a, b, json, heatmap;
  PolicyOptions policy;
};

int run_compare(const Options& options) {
  const ComparePolicy policy = make_policy(options.policy);
  if (is_standard_output(options.heatmap) && is_standard_output(options.json)) {
    throw InputError("--heatmap and --json both name standard output; give one of them a file");
  }
  if (!options.heatmap.empty()) check_png_output_path(options.heatmap, "--heatmap");
  if (!options.json.empty()) check_output_path(options.json, "--json");
  // Sizes from the headers first: a mismatch is refused before either is decoded.
  const ImageSize a = read_image_size(options.a), b = read_image_size(options.b);
  if (a.width != b.width || a.height != b.height) {
    throw InputError(options.b, 0,
                     "is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " +
                         options.a + " is " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + ": only images of one size compare");
  }
  const CompareResult result = compare(load_image(options.a), load_image(options.b), policy);
  if (!options.heatmap.empty()) save_png(options.heatmap, error_map(result));  // over A and B
  const std::string report = compare_report_json(result, policy, {options.a, options.b, ""});
  if (!options.json.empty()) write_output_file(options.json, report + "\n");
  if (!is_standard_output(options.json)) {
    // The figures' line goes to standard error when the heatmap's PNG goes to standard output.
    FILE* figures = is_standard_output(options.heatmap) ? stderr : stdout;
    const std::string verdict = result.pass ? "pass" : "FAIL (" + fail_reason(result, policy) + ")";
    std::fprintf(figures,
                 "%s: max_abs %d, mean_abs %.4f, rmse %.4f, %zu pixels differ, %zu over tolerance "
                 "(%.4f%%)\n",
                 verdict.c_str(), result.max_abs_overall, result.mean_abs, result.rmse,
                 result.pixels_differing, result.pixels_over_tolerance,
                 100.0 * result.fraction_over_tolerance);
  }
  return result.pass ? 0 : 1;
}

// Under --json an error is JSON too, so a script reading it never meets a missing or half file.
// main still prints the line on stderr and exits 2. When the JSON file itself cannot be written,
// the first error is the one to tell.
void report_error_as_json(const Options& options, const std::exception& e) {
  const std::string report = error_report_json(error_line(e), 2);
  try {
    write_output_file(options.json, report + "\n");
  } catch (const InputError&) {
  }
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "compare", "Compare two images: exit 0 within the policy, 1 beyond it, 2 on an error");
  auto options = std::make_shared<Options>();
  command->add_option("A", options->a, "the reference image (PNG, JPEG or PPM)")->required();
  command->add_option("B", options->b, "the image compared with it")->required();
  add_policy_options(*command, options->policy);
  command->add_option("--json", options->json,
                      "write the figures as JSON to FILE, or - for stdout");
  command->add_option(
      "--heatmap", options->heatmap,
      "write the error heatmap to FILE (PNG, the inputs' size: viridis on a log scale)");

  return {command, [options]() {
            try {
              return run_compare(*options);
            } catch (const std::exception& e) {
              if (!options->json.empty()) report_error_as_json(*options, e);
              throw;
            }
          }};
}

}  // namespace pipediff
