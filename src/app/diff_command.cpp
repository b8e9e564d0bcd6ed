// pipediff diff: one scene through two pipelines, compared; pictures and reports in --out.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "base/warnings.h"
#include "commands.h"
#include "compare/fail_reason.h"
#include "compare/report.h"
#include "session/diff_folder.h"
#include "session/phase_clock.h"
#include "session/policy_options.h"
#include "session/progress_line.h"
#include "session/render_options.h"

namespace pipediff {
namespace {

struct DiffOptions {
  RenderOptions render;
  std::string a = "cpu-raster", b = "gl-shader";
  std::string a_rules, b_rules, a_context, b_context;  // empty: --rules, --context
  std::string a_shading, b_shading;                    // empty: --shading
  std::string out;
  PolicyOptions policy;
};

RenderOptions side_options(const DiffOptions& o, const std::string& pipeline,
                           const std::string& rules, const std::string& context,
                           const std::string& shading) {
  RenderOptions side = o.render;
  side.pipeline = pipeline;
  if (!rules.empty()) side.rules = rules;
  if (!context.empty()) side.context = context;
  if (!shading.empty()) side.shading = shading;
  return side;
}

// After the comparison the pictures and reports need only a frame's colours: its depths and
// ids go, so that they are not held beside the pictures' buffers (at 4K, 133 MB for both).
void keep_colours_only(Frame& frame) {
  frame.depth = std::vector<float>();
  frame.primitive = std::vector<std::uint32_t>();
}

// The terminal's summary: the figures, what was compared (named as explain and the window name
// it), the rules the sides differ on with the commands that show them, and the verdict.
void print_diff_summary(const DiffOptions& o, const RenderOptions& a_options,
                        const RenderOptions& b_options, const PreparedSide& a,
                        const PreparedSide& b, const CompareResult& result,
                        const ComparePolicy& policy) {
  std::printf("%-26s %s\n%-26s %s\n", "A", o.a.c_str(), "B", o.b.c_str());
  // Named as explain and the window name it, and the command for the other baseline.
  const std::string comparison = comparison_name(a_options.rules, b_options.rules);
  std::printf("%-26s %s\n", "compares", comparison.c_str());
  std::printf("%-26s %d\n%-26s %.4f\n%-26s %.4f\n", "max_abs", result.max_abs_overall, "mean_abs",
              result.mean_abs, "rmse", result.rmse);
  std::printf("%-26s %zu (%.3f%%)\n", "pixels differing", result.pixels_differing,
              100.0 * double(result.pixels_differing) / double(result.width * result.height));
  if (result.causes) {
    std::printf("%-26s coverage %zu, visibility %zu, shading %zu\n", "causes",
                result.causes->coverage, result.causes->visibility, result.causes->shading);
  }
  // The rules on which the sides differ, and the command that attributes the difference.
  const std::vector<RuleDifference> differences = differing_rules(
      {.settings = rule_settings(a.request.rules)}, {.settings = rule_settings(b.request.rules)});
  std::string rules;
  for (const RuleDifference& d : differences) {
    rules += (rules.empty() ? "" : ", ") + d.rule + " " + d.a + "/" + d.b;
  }
  std::printf("%-26s %s\n", "rules that differ (A/B)", rules.empty() ? "none" : rules.c_str());
  if (comparison != notes_against_gl) {
    std::printf(
        "%-26s pipediff diff --scene %s --a %s --b %s --a-rules notes --b-rules gl "
        "--out DIR\n",
        notes_against_gl, o.render.scene.c_str(), o.a.c_str(), o.b.c_str());
  }
  // A rule flipped on one side of two pipelines also meets every rule the other cannot
  // follow: lesson flips it on one pipeline, so that nothing else differs.
  for (const std::string& rules_text : {a_options.rules, b_options.rules}) {
    std::size_t start = 0;
    while (start < rules_text.size()) {
      std::size_t end = rules_text.find(',', start);
      if (end == std::string::npos) end = rules_text.size();
      const std::string part = rules_text.substr(start, end - start);
      if (part.find('=') != std::string::npos) {
        std::printf("%-26s pipediff lesson %s --scene %s --out DIR\n", "that rule alone",
                    part.c_str(), o.render.scene.c_str());
      }
      start = end + 1;
    }
  }
  if (!differences.empty() && result.pixels_differing > 0) {
    std::printf("%-26s pipediff explain --scene %s --a %s --b %s --out DIR\n", "attribute it",
                o.render.scene.c_str(), o.a.c_str(), o.b.c_str());
  }
  const std::string verdict =
      result.pass ? "pass" : "FAIL: " + fail_reason(result, policy) + " (exit 1)";
  std::printf("%-26s %s\n", "result", verdict.c_str());
  if (!quiet()) {
    std::printf(
        "%-26s %s/: a.png, b.png, heatmap.png, mask.png, composite.png, "
        "report.json, report.html\n",
        "wrote", o.out.c_str());
  }
}

}  // namespace

Command add_diff_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "diff", "Render a scene through two pipelines and report where and why they differ");
  auto o = std::make_shared<DiffOptions>();
  add_render_options(*command, o->render, false);
  command->add_option("--a", o->a, "the first pipeline (the reference)")->capture_default_str();
  command->add_option("--b", o->b, "the second pipeline")->capture_default_str();
  command->add_option("--a-rules", o->a_rules, "rules for A only (default: --rules)");
  command->add_option("--b-rules", o->b_rules, "rules for B only (default: --rules)");
  command->add_option("--a-shading", o->a_shading,
                      "shading for A only, e.g. Gouraud against Phong (default: --shading)");
  command->add_option("--b-shading", o->b_shading, "shading for B only (default: --shading)");
  command->add_option("--a-context", o->a_context, "GL context for A only (default: --context)");
  command->add_option("--b-context", o->b_context, "GL context for B only (default: --context)");
  command
      ->add_option("--out", o->out,
                   "folder for a.png, b.png, heatmap.png, mask.png, "
                   "composite.png, report.json and report.html")
      ->required();
  add_policy_options(*command, o->policy);

  return {command, [o]() {
            PhaseClock clock(o->render.verbose);
            const ComparePolicy policy = make_policy(o->policy);
            OutputFolder out(o->out);  // before drawing, so a bad --out fails at once
            const RenderOptions a_options =
                side_options(*o, o->a, o->a_rules, o->a_context, o->a_shading);
            const RenderOptions b_options =
                side_options(*o, o->b, o->b_rules, o->b_context, o->b_shading);
            check_render_options(a_options);
            check_render_options(b_options);
            ProgressLine progress("diff");
            progress.phase("loading " + o->render.scene);
            const Scene scene = load_render_scene(o->render);
            clock.lap("scene load");
            PreparedSide a = prepare_side(a_options, scene), b = prepare_side(b_options, scene);
            a.renderer.one_frame = b.renderer.one_frame =
                true;  // one frame each, then the pictures
            Frame frame_a, frame_b;
            {
              Renderers renderers;
              progress.phase("drawing A through " + o->a);
              frame_a = render_side(renderers, a, scene, o->render.verbose, &clock, &progress);
              progress.phase("drawing B through " + o->b);
              frame_b = render_side(renderers, b, scene, o->render.verbose, &clock, &progress);
            }  // their framebuffers and buffers (at 4K, 100 MB for GL) go before the pictures come
            progress.phase("comparing and writing " + o->out);
            clock.lap("renderers released");
            if (frame_a.width != frame_b.width || frame_a.height != frame_b.height) {
              throw InputError("the two pipelines drew different sizes");
            }
            const CompareResult result = compare(frame_a, frame_b, policy);
            keep_colours_only(frame_a);
            keep_colours_only(frame_b);
            clock.lap("compare");

            write_diff_folder(out, {a_options, a, frame_a}, {b_options, b, frame_b}, result, policy,
                              o->render.scene, &clock);
            out.commit();
            clock.lap("commit " + o->out);
            clock.total();

            progress.finish();
            print_diff_summary(*o, a_options, b_options, a, b, result, policy);
            return result.pass ? 0 : 1;
          }};
}

}  // namespace pipediff
