// pipediff explain: from cpu-raster with the notes' rules against gl-shader with GL's, switch
// the CPU side one rule at a time from the notes' value to GL's and measure what each step
// changes. The steps telescope: the first comparison's figures plus every step's change are
// the last comparison's. Also each rule's effect alone, and a second view with both sides on
// the notes' values wherever the GL side can follow them.

#include <cstdio>
#include <memory>
#include <string_view>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "base/warnings.h"
#include "commands.h"
#include "compare/diff_pictures.h"
#include "compare/html_text.h"
#include "compare/report.h"
#include "session/explain.h"
#include "session/policy_options.h"
#include "session/progress_line.h"
#include "session/render_options.h"

namespace pipediff {
namespace {

struct ExplainOptions {
  RenderOptions render;
  std::string a = "cpu-raster", b = "gl-shader";
  std::string out;
  int share_orders = 16;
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
  command
      ->add_option("--share-orders", o->share_orders,
                   "orders that estimate the order-free shares when more than 8 rules change A's "
                   "picture (fewer are shared exactly); 0: no shares, for a scene whose renders "
                   "are slow")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();

  return {command, [o]() {
            OutputFolder out(o->out);  // before drawing, so a bad --out fails at once
            RenderOptions a_options = o->render, b_options = o->render;
            a_options.pipeline = o->a;
            b_options.pipeline = o->b;
            b_options.rules = "gl";
            check_render_options(a_options);
            check_render_options(b_options);
            // On a terminal, once the work passes two seconds, a line of the renders done of
            // all (progress_line.h); nothing in a log.
            ProgressLine progress("explain");
            progress.phase("loading " + o->render.scene);
            const Scene scene = load_render_scene(o->render);
            const PreparedSide b = prepare_side(b_options, scene);
            const PreparedSide a = prepare_side(a_options, scene);
            Renderers renderers;
            const ExplainResult explained = explain_rules(
                scene, renderers, a, b,
                [&progress](int done, int total, std::string_view what) {
                  progress.phase(std::to_string(done) + " of " + std::to_string(total) +
                                 " renders: " + std::string(what));
                },
                nullptr, o->share_orders);
            progress.finish();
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
              // Before and after can look alike: the pixels the step changed, by how much.
              const Image changed = error_map(change);
              save_png(out, name,
                       composite({{&before_image, "before\n" + setting},
                                  {&after_image, "after"},
                                  {&changed, "the " + std::to_string(change.pixels_differing) +
                                                 " pixels it changed"},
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

            // Each rule alone, from the notes' values, and its order-free share.
            for (const ExplainSolo& alone : explained.solo) {
              solo.push_back({{"rule", alone.setting},
                              {"differing", alone.differing},
                              {"change_in_differing", alone.change_in_differing}});
            }
            const ExplainShares& shares = explained.shares;
            nlohmann::json share_rows = nlohmann::json::array();
            double share_sum = 0.0;
            for (const ExplainShare& share : shares.rules) {
              share_rows.push_back(
                  {{"rule", share.setting}, {"change_in_differing", share.change_in_differing}});
              share_sum += share.change_in_differing;
            }
            const std::string players = std::to_string(shares.players.size()) + " of the " +
                                        std::to_string(shares.rules.size()) + " rules";
            const std::string share_method =
                (shares.exact
                     ? "exact: every one of the " + std::to_string(shares.orders) + " orders of "
                     : "estimated from " + std::to_string(shares.orders) +
                           " sampled orders (each with its reverse) of ") +
                players + ", those that changed " + o->a +
                "'s picture alone or at their step; the rest share 0";
            for (auto& step : steps) {
              for (std::size_t k = 0; k < shares.rules.size(); ++k) {
                if (step["rule"] != shares.rules[k].setting) continue;
                step["alone"] = explained.solo[k].change_in_differing;
                step["share"] = shares.rules[k].change_in_differing;
              }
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
                {"shares",
                 {{"players", shares.players},
                  {"method",
                   "Shapley value: a rule's change to the differing pixels when it joins "
                   "the rules before it, averaged over the orders"},
                  {"exact", shares.exact},
                  {"orders", shares.orders},
                  {"renders", shares.renders},
                  {"rules", share_rows},
                  {"sum", share_sum},
                  {"final_less_start",
                   (long long)final_result.pixels_differing - (long long)start.pixels_differing}}},
                {"baselines",
                 {{"explain", "A on the notes' rules against B on GL's"},
                  {"explain_differing", start.pixels_differing},
                  {"diff",
                   "pipediff diff: A on the notes' rules against B on them where it can "
                   "(the notes view)"},
                  {"diff_differing", notes_view.pixels_differing}}},
                {"notes_view",
                 {{"b_rules", explained.notes_view.b_rules},
                  {"rules_only_the_cpu_side_follows", explained.notes_view.kept_rules},
                  {"figures", figures(notes_view)}}}};
            out.write("report.json", report.dump(2) + "\n");

            std::string html =
                "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<title>pipediff explain</title><style>body{font-family:sans-serif;"
                "background:#18181c;color:#eee;margin:2em}img{max-width:100%}"
                "td,th{padding:.2em .8em;text-align:right}</style></head><body>\n"
                "<h1>pipediff explain: " +
                o->render.scene + "</h1>\n<p>" + o->a +
                " from the notes' rules to GL's, one rule at a time, against " + o->b +
                " with GL's rules" +
                (gl.device.renderer.empty() ? "" : " (" + escape_html(gl.device.renderer) + ")") +
                ".</p>\n<p>Each rule's effect three ways, as the change in pixels differing from " +
                o->b +
                ": <b>step</b>, switched on top of the rules above it (the order matters: a "
                "rule can matter only once another is switched); <b>alone</b>, switched by itself "
                "from the notes' rules; <b>share</b>, its order-free share (Shapley value, " +
                share_method +
                "), which adds up over the rules to the final figure less the start's.</p>\n"
                "<table><tr><th>step</th><th>pixels changed</th><th>differing after</th>"
                "<th>step</th><th>alone</th><th>share</th></tr>\n";
            html += "<tr><td>start</td><td></td><td>" + std::to_string(start.pixels_differing) +
                    "</td><td></td><td></td><td></td></tr>\n";
            for (const auto& step : steps) {
              if (!step.contains("picture")) {
                html += "<tr><td>" + step["rule"].get<std::string>() + "</td><td colspan=3>" +
                        step["skipped"].get<std::string>() + "</td></tr>\n";
                continue;
              }
              char share_text[32] = "";
              if (step.contains("share"))
                std::snprintf(share_text, sizeof share_text, "%.1f", step["share"].get<double>());
              html += "<tr><td>" + step["rule"].get<std::string>() + "</td><td>" +
                      step["pixels_changed"].dump() + "</td><td>" +
                      step["after"]["pixels_differing"].dump() + "</td><td>" +
                      step["change_in_differing"].dump() + "</td><td>" +
                      step.value("alone", nlohmann::json()).dump() + "</td><td>" + share_text +
                      "</td></tr>\n";
            }
            char sum_text[64];
            std::snprintf(sum_text, sizeof sum_text, "%.1f", share_sum);
            html += "<tr><td>final</td><td></td><td>" +
                    std::to_string(final_result.pixels_differing) + "</td><td>" +
                    std::to_string(sum) + "</td><td></td><td>" + sum_text + "</td></tr>\n";
            html += "</table>\n<p>Baselines: explain starts from " + o->a +
                    " on the notes' rules against " + o->b + " on GL's (" +
                    std::to_string(start.pixels_differing) +
                    " pixels differ); <code>pipediff diff</code> draws " + o->b +
                    " on the notes' rules where it can (" +
                    std::to_string(notes_view.pixels_differing) + " differ).</p>\n";
            for (const auto& step : steps) {
              if (!step.contains("picture")) continue;
              html += "<h2>" + step["rule"].get<std::string>() + "</h2>\n<img alt=\"step\" src=\"" +
                      step["picture"].get<std::string>() + "\">\n";
            }
            html += "<h2>report.json</h2><pre>" + report.dump(2) + "</pre></body></html>\n";
            out.write("report.html", html);
            out.commit();

            std::printf("%-28s %10s %10zu   (start %zu %+lld over the steps; %s)\n", "final: gl",
                        "", final_result.pixels_differing, start.pixels_differing, sum,
                        report["telescopes"].get<bool>() ? "telescopes" : "DOES NOT TELESCOPE");
            // Each rule three ways: in the steps' order, alone, and order-free.
            std::printf("\n%-28s %10s %10s %12s   change in pixels differing from %s\n", "rule",
                        "step", "alone", "share", o->b.c_str());
            const bool shared = !shares.rules.empty();
            for (std::size_t k = 0; k < explained.solo.size(); ++k) {
              long long in_step = 0;
              for (const ExplainStep& step : explained.steps) {
                if (!step.skipped && step.rule == explained.solo[k].rule)
                  in_step = step.change_in_differing;
              }
              char share[32] = "           -";
              if (shared)
                std::snprintf(share, sizeof share, "%+12.1f", shares.rules[k].change_in_differing);
              std::printf("%-28s %+10lld %+10lld %s\n", explained.solo[k].setting.c_str(), in_step,
                          explained.solo[k].change_in_differing, share);
            }
            char share_total[32] = "           -";
            if (shared) std::snprintf(share_total, sizeof share_total, "%+12.1f", share_sum);
            std::printf("%-28s %+10lld %10s %s   = final %zu - start %zu\n", "sum", sum, "",
                        share_total, final_result.pixels_differing, start.pixels_differing);
            if (shared) {
              std::printf(
                  "step: on top of the rules above it; alone: from the notes' rules; share: the "
                  "Shapley value, %s (%d more renders)\n",
                  share_method.c_str(), shares.renders);
            } else {
              std::printf(
                  "step: on top of the rules above it; alone: from the notes' rules; share: not "
                  "worked out (--share-orders 0)\n");
            }
            std::printf(
                "baselines: explain starts from %s on the notes' rules against %s on GL's (%zu "
                "differ); pipediff diff draws %s on the notes' rules where it can (the notes "
                "view: %zu differ; rules only %s follows: %zu)\n",
                o->a.c_str(), o->b.c_str(), start.pixels_differing, o->b.c_str(),
                notes_view.pixels_differing, o->a.c_str(), explained.notes_view.kept_rules.size());
            if (!quiet()) std::printf("wrote %s/report.html\n", o->out.c_str());
            return 0;
          }};
}

}  // namespace pipediff
