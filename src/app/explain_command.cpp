// pipediff explain: from cpu-raster with the notes' rules against gl-shader with GL's, switch
// the CPU side one rule at a time from the notes' value to GL's and measure what each step
// changes. The steps telescope: the first comparison's figures plus every step's change are
// the last comparison's. Also each rule's effect alone, and a second view with both sides on
// the notes' values wherever the GL side can follow them.
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string_view>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "commands.h"
#include "compare/diff_pictures.h"
#include "compare/report.h"
#include "session/explain.h"
#include "session/policy_options.h"
#include "session/render_options.h"

namespace pipediff {
namespace {

struct ExplainOptions {
  RenderOptions render;
  std::string a = "cpu-raster", b = "gl-shader";
  std::string out;
};

nlohmann::json figures(const CompareResult& r) {
  return {{"pixels_differing", r.pixels_differing},
          {"max_abs", r.max_abs_overall},
          {"mean_abs", r.mean_abs},
          {"causes",
           {{"coverage", r.causes->coverage},
            {"visibility", r.causes->visibility},
            {"shading", r.causes->shading}}}};
}

}  // namespace

Command add_explain_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "explain",
      "Switch cpu-raster from the notes' rules to GL's one rule at a time and measure "
      "each rule's share of the difference from gl-shader");
  auto o = std::make_shared<ExplainOptions>();
  add_render_options(*command, o->render, false);
  command->add_option("--a", o->a, "the pipeline whose rules are switched")->capture_default_str();
  command->add_option("--b", o->b, "the GL pipeline it is measured against")->capture_default_str();
  command->add_option("--out", o->out, "folder for the step pictures, report.json and report.html")
      ->required();

  return {command, [o]() {
            OutputFolder out(o->out);  // before drawing, so a bad --out fails at once
            RenderOptions a_options = o->render, b_options = o->render;
            a_options.pipeline = o->a;
            b_options.pipeline = o->b;
            b_options.rules = "gl";
            check_render_options(a_options);
            check_render_options(b_options);
            const Scene scene = load_render_scene(o->render);
            const PreparedSide b = prepare_side(b_options, scene);
            const PreparedSide a = prepare_side(a_options, scene);
            Renderers renderers;
            // On a terminal, one live line of progress (renders done of all); nothing in a log.
            const bool terminal = isatty(fileno(stderr));
            const ExplainResult explained = explain_rules(
                scene, renderers, a, b, [terminal](int done, int total, std::string_view what) {
                  if (!terminal) return;
                  std::fprintf(stderr, "\rexplain: %d of %d renders: %-40.*s", done, total,
                               int(what.size()), what.data());
                  if (done == total) std::fprintf(stderr, "\r%*s\r", 80, "");
                });
            // The second view's B, prepared as the other sides are only so that prepare_side says
            // on stderr which rules it keeps: explain_rules drew it with the same rules.
            RenderOptions b_notes = b_options;
            b_notes.rules = "notes";
            prepare_side(b_notes, scene);
            const Frame& gl = explained.b_frame;
            const CompareResult& start = explained.start;
            const CompareResult& final_result = explained.final_result;
            const CompareResult& notes_view = explained.notes_view.result;

            // The steps, in the rule table's order.
            nlohmann::json steps = nlohmann::json::array(), solo = nlohmann::json::array();
            const std::string heading = "step (A: " + o->a + ")";
            std::printf("%-28s %10s %10s %10s %10s %10s\n", heading.c_str(), "changed", "differing",
                        "coverage", "visibility", "shading");
            std::printf("%-28s %10s %10zu %10zu %10zu %10zu\n", "start: notes", "",
                        start.pixels_differing, start.causes->coverage, start.causes->visibility,
                        start.causes->shading);
            const Frame* previous = &explained.a_start_frame;
            const CompareResult* before = &start;
            int step_number = 0;
            for (const ExplainStep& step : explained.steps) {
              const std::string& setting = step.setting;
              if (step.skipped) {
                steps.push_back({{"rule", setting}, {"skipped", step.skip_reason}});
                std::printf("%-28s %s\n", setting.c_str(), step.skip_reason.c_str());
                continue;
              }
              const CompareResult& after = step.after;
              const CompareResult& change = step.change;
              char name[64];
              std::snprintf(name, sizeof name, "step-%02d-%s.png", ++step_number,
                            std::string(describe(step.rule).name).c_str());
              const Image before_image = previous->image(), after_image = step.a_frame.image();
              const Image heat = error_heatmap(after);
              save_png(out.file(name),
                       composite({{&before_image, "before\n" + setting},
                                  {&after_image, "after"},
                                  {&heat, "after against " + o->b}},
                                 "changed " + std::to_string(change.pixels_differing) +
                                     " pixels; differing from " + o->b + ": " +
                                     std::to_string(before->pixels_differing) + " -> " +
                                     std::to_string(after.pixels_differing)));
              steps.push_back({{"rule", setting},
                               {"pixels_changed", change.pixels_differing},
                               {"before", figures(*before)},
                               {"after", figures(after)},
                               {"change_in_differing", step.change_in_differing},
                               {"picture", name}});
              std::printf("%-28s %10zu %10zu %10zu %10zu %10zu\n", setting.c_str(),
                          change.pixels_differing, after.pixels_differing, after.causes->coverage,
                          after.causes->visibility, after.causes->shading);
              previous = &step.a_frame;
              before = &after;
            }

            // Each rule alone, from the notes' values.
            for (const ExplainSolo& alone : explained.solo) {
              solo.push_back({{"rule", alone.setting},
                              {"differing", alone.differing},
                              {"change_in_differing", alone.change_in_differing}});
            }

            const long long sum = explained.sum_of_changes;
            const nlohmann::json report = {
                {"scene", o->render.scene},
                {"a", o->a},
                {"b",
                 {{"pipeline", o->b},
                  {"rules", describe_rules(b.request.rules)},
                  {"gl_renderer", gl.device.renderer},
                  {"gl_version", gl.device.version}}},
                {"start", figures(start)},
                {"steps", steps},
                {"final", figures(final_result)},
                {"residual", final_result.pixels_differing},
                {"telescopes", explained.telescopes},
                {"solo", solo},
                {"notes_view",
                 {{"b_rules", explained.notes_view.b_rules},
                  {"rules_only_the_cpu_side_follows", explained.notes_view.kept_rules},
                  {"figures", figures(notes_view)}}}};
            write_file_atomically(out.file("report.json"), report.dump(2) + "\n");

            std::string html =
                "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<title>pipediff explain</title><style>body{font-family:sans-serif;"
                "background:#18181c;color:#eee;margin:2em}img{max-width:100%}"
                "td,th{padding:.2em .8em;text-align:right}</style></head><body>\n"
                "<h1>pipediff explain: " +
                o->render.scene + "</h1>\n<p>" + o->a +
                " from the notes' rules to GL's, one rule at a time, against " + o->b +
                " with GL's rules (" + gl.device.renderer +
                ").</p>\n<table><tr><th>step"
                "</th><th>pixels changed</th><th>differing after</th><th>change</th></tr>\n";
            html += "<tr><td>start</td><td></td><td>" + std::to_string(start.pixels_differing) +
                    "</td><td></td></tr>\n";
            for (const auto& step : steps) {
              if (!step.contains("picture")) {
                html += "<tr><td>" + step["rule"].get<std::string>() + "</td><td colspan=3>" +
                        step["skipped"].get<std::string>() + "</td></tr>\n";
                continue;
              }
              html += "<tr><td>" + step["rule"].get<std::string>() + "</td><td>" +
                      step["pixels_changed"].dump() + "</td><td>" +
                      step["after"]["pixels_differing"].dump() + "</td><td>" +
                      step["change_in_differing"].dump() + "</td></tr>\n";
            }
            html += "</table>\n";
            for (const auto& step : steps) {
              if (!step.contains("picture")) continue;
              html += "<h2>" + step["rule"].get<std::string>() + "</h2>\n<img alt=\"step\" src=\"" +
                      step["picture"].get<std::string>() + "\">\n";
            }
            html += "<h2>report.json</h2><pre>" + report.dump(2) + "</pre></body></html>\n";
            write_file_atomically(out.file("report.html"), html);
            out.commit();

            std::printf("%-28s %10s %10zu   (start %zu %+lld over the steps; %s)\n", "final: gl",
                        "", final_result.pixels_differing, start.pixels_differing, sum,
                        report["telescopes"].get<bool>() ? "telescopes" : "DOES NOT TELESCOPE");
            std::printf(
                "notes view: %s on the notes' rules where it can: %zu pixels differ; rules only "
                "%s follows: %zu\nwrote %s/report.html\n",
                o->b.c_str(), notes_view.pixels_differing, o->a.c_str(),
                explained.notes_view.kept_rules.size(), o->out.c_str());
            return 0;
          }};
}

}  // namespace pipediff
