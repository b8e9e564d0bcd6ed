// pipediff explain: from cpu-raster with the notes' rules against gl-shader with GL's ("the notes
// against GL"), switch the CPU side one rule at a time from the notes' value to GL's and measure
// what each step changes. The steps telescope: the first comparison's figures plus every step's
// change are the last comparison's. Also each rule's effect alone, its order-free share, ranked by
// the chosen measure (abs by default: how much, not how many), and a second view with both sides
// on the notes' values wherever the GL side can follow them.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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
#include "session/lesson.h"
#include "session/measure.h"
#include "session/policy_options.h"
#include "session/progress_line.h"
#include "session/render_options.h"

namespace pipediff {
namespace {

struct ExplainOptions {
  RenderOptions render;
  std::string a = "cpu-raster", b = "gl-shader";
  std::string out;
  std::string measure = "abs";
  int share_orders = 16;
};

nlohmann::json figures(const CompareResult& r) {
  return {{"pixels_differing", r.pixels_differing},
          {"sum_abs", r.sum_abs},
          {"max_abs", r.max_abs_overall},
          {"mean_abs", r.mean_abs},
          {"causes",
           {{"coverage", r.causes->coverage},
            {"visibility", r.causes->visibility},
            {"shading", r.causes->shading}}}};
}

nlohmann::json by_measure(const Magnitudes& m) {
  return {{"pixels", m.pixels}, {"abs", m.abs}, {"max", m.max}};
}

nlohmann::json by_measure(const ExplainShare& share) {
  nlohmann::json values;
  for (const Measure measure : all_measures) values[measure_name(measure)] = share.of(measure);
  return values;
}

// A rule's three figures side by side: at its step, alone from the notes' rules, its share.
struct RuleRow {
  std::string setting;
  const ExplainStep* step = nullptr;    // null when A cannot follow it
  const ExplainSolo* alone = nullptr;   // null when A cannot follow it
  const ExplainShare* share = nullptr;  // null without shares
};

// Every step's rule, ranked by the size of its share (or, without shares, of its step) under
// `measure`, largest first; the table's order among equals.
std::vector<RuleRow> ranked_rules(const ExplainResult& explained, Measure measure) {
  std::vector<RuleRow> rows;
  for (const ExplainStep& step : explained.steps) {
    if (step.skipped) continue;
    RuleRow row{step.setting, &step};
    for (const ExplainSolo& solo : explained.solo) {
      if (solo.rule == step.rule) row.alone = &solo;
    }
    for (const ExplainShare& share : explained.shares.rules) {
      if (share.rule == step.rule) row.share = &share;
    }
    rows.push_back(row);
  }
  auto size = [measure](const RuleRow& row) {
    return std::fabs(row.share ? row.share->of(measure) : double(row.step->change_in.of(measure)));
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const RuleRow& x, const RuleRow& y) { return size(x) > size(y); });
  return rows;
}

// For each step that changed A's picture nowhere (at its step and alone): why, from what the
// scene holds (lesson.h), so that a zero is read as "cannot act here", not "does not matter".
std::map<std::string, std::vector<std::string>> why_unchanged(const ExplainResult& explained,
                                                              const Scene& scene,
                                                              const PreparedSide& a) {
  std::map<std::string, std::vector<std::string>> why;
  for (const ExplainStep& step : explained.steps) {
    if (step.skipped || step.change.pixels_differing > 0) continue;
    bool alone_changes = false;
    for (const ExplainSolo& solo : explained.solo) {
      if (solo.rule == step.rule) alone_changes = solo.changes_a;
    }
    if (alone_changes) continue;
    std::vector<std::string> reasons =
        reasons_rule_cannot_act(describe(step.rule), scene, a.request, a.pipeline->pipeline);
    if (reasons.empty()) reasons.push_back("its two values draw the same bytes on this view");
    why[step.setting] = reasons;
  }
  return why;
}

std::string share_method(const ExplainShares& shares, const std::string& a) {
  const std::string players = std::to_string(shares.players.size()) + " of the " +
                              std::to_string(shares.rules.size()) + " rules";
  return (shares.exact ? "exact: every one of the " + std::to_string(shares.orders) + " orders of "
                       : "estimated from " + std::to_string(shares.orders) +
                             " sampled orders (each with its reverse) of ") +
         players + ", those that changed " + a +
         "'s picture alone or at their step; the rest share 0";
}

// Each step's picture: before, after, the pixels it changed, and after against B. Returns the
// file names, one per step ("" for a skipped step).
std::vector<std::string> write_step_pictures(OutputFolder& out, const ExplainResult& explained,
                                             const std::string& b_name) {
  std::vector<std::string> names;
  const Frame* previous = &explained.a_start_frame;
  const CompareResult* before = &explained.start;
  int step_number = 0;
  for (const ExplainStep& step : explained.steps) {
    if (step.skipped) {
      names.emplace_back();
      continue;
    }
    char name[64];
    std::snprintf(name, sizeof name, "step-%02d-%s.png", ++step_number,
                  std::string(describe(step.rule).name).c_str());
    const Image before_image = previous->image(), after_image = step.a_frame.image();
    const Image heat = error_heatmap(step.after);
    // Before and after can look alike: the pixels the step changed, by how much, on its own scale.
    const Image changed = error_heatmap(step.change);
    const std::string changed_text = std::to_string(step.change.pixels_differing);
    save_png(out, name,
             composite({{&before_image, "before\n" + step.setting},
                        {&after_image, "after"},
                        {&changed, "the " + changed_text + " pixels it changed"},
                        {&heat, "after against " + b_name}},
                       "changed " + changed_text + " pixels (max " +
                           std::to_string(step.change.max_abs_overall) + ")\ndiffering from " +
                           b_name + ": " + std::to_string(before->pixels_differing) + " -> " +
                           std::to_string(step.after.pixels_differing) + " pixels, mean_abs " +
                           format_measure(before->mean_abs, false) + " -> " +
                           format_measure(step.after.mean_abs, false)));
    names.push_back(name);
    previous = &step.a_frame;
    before = &step.after;
  }
  return names;
}

nlohmann::json explain_report(const ExplainOptions& o, const PreparedSide& b,
                              const ExplainResult& explained,
                              const std::vector<std::string>& pictures, Measure measure,
                              const std::map<std::string, std::vector<std::string>>& why) {
  nlohmann::json steps = nlohmann::json::array(), solo = nlohmann::json::array();
  for (std::size_t k = 0; k < explained.steps.size(); ++k) {
    const ExplainStep& step = explained.steps[k];
    if (step.skipped) {
      steps.push_back({{"rule", step.setting}, {"skipped", step.skip_reason}});
      continue;
    }
    nlohmann::json row = {{"rule", step.setting},
                          {"pixels_changed", step.change.pixels_differing},
                          {"max_changed", step.change.max_abs_overall},
                          {"after", figures(step.after)},
                          {"change", by_measure(step.change_in)},
                          {"picture", pictures[k]}};
    for (const ExplainSolo& alone : explained.solo) {
      if (alone.rule == step.rule) row["alone"] = by_measure(alone.change_in);
    }
    for (const ExplainShare& share : explained.shares.rules) {
      if (share.rule == step.rule) row["share"] = by_measure(share);
    }
    if (const auto it = why.find(step.setting); it != why.end()) row["why_unchanged"] = it->second;
    steps.push_back(row);
  }
  for (const ExplainSolo& alone : explained.solo) {
    solo.push_back({{"rule", alone.setting},
                    {"against_b", by_measure(alone.against_b)},
                    {"change", by_measure(alone.change_in)}});
  }
  const ExplainShares& shares = explained.shares;
  nlohmann::json share_rows = nlohmann::json::array(), ranking = nlohmann::json::array();
  nlohmann::json share_sum = {{"pixels", 0.0}, {"abs", 0.0}, {"max", 0.0}};
  for (const ExplainShare& share : shares.rules) {
    share_rows.push_back({{"rule", share.setting}, {"share", by_measure(share)}});
    for (const Measure m : all_measures)
      share_sum[measure_name(m)] = share_sum[measure_name(m)].get<double>() + share.of(m);
  }
  for (const RuleRow& row : ranked_rules(explained, measure)) ranking.push_back(row.setting);
  const CompareResult& start = explained.start;
  const CompareResult& notes_view = explained.notes_view.result;
  return {
      {"scene", o.render.scene},
      {"a", o.a},
      {"b",
       {{"pipeline", o.b},
        {"rules", describe_rules(b.request.rules)},
        {"gl_renderer", explained.b_frame.device.renderer},
        {"gl_version", explained.b_frame.device.version}}},
      {"measure", measure_name(measure)},
      {"start", figures(start)},
      {"steps", steps},
      {"final", figures(explained.final_result)},
      {"sum_of_changes", by_measure(explained.sum_of_changes)},
      {"telescopes", explained.telescopes},
      {"solo", solo},
      {"ranking", ranking},
      {"shares",
       {{"players", shares.players},
        {"method",
         "Shapley value: a rule's change to the measure when it joins the rules before it, "
         "averaged over the orders"},
        {"exact", shares.exact},
        {"orders", shares.orders},
        {"renders", shares.renders},
        {"rules", share_rows},
        {"sum", share_sum},
        {"final_less_start", by_measure(magnitudes(explained.final_result) - magnitudes(start))}}},
      {"baselines",
       {{"explain", std::string(notes_against_gl) + ": A on the notes' rules against B on GL's"},
        {"explain_differing", start.pixels_differing},
        {"diff",
         "both on the notes' rules: pipediff diff's default, B as far as it can follow them (the "
         "notes view)"},
        {"diff_differing", notes_view.pixels_differing}}},
      {"notes_view",
       {{"b_rules", explained.notes_view.b_rules},
        {"rules_only_the_cpu_side_follows", explained.notes_view.kept_rules},
        {"figures", figures(notes_view)}}}};
}

std::string td(const std::string& text) { return "<td>" + escape_html(text) + "</td>"; }

std::string explain_html(const ExplainOptions& o, const ExplainResult& explained,
                         const std::vector<std::string>& pictures, const nlohmann::json& report,
                         Measure measure) {
  const std::string m(measure_name(measure));
  const Frame& gl = explained.b_frame;
  std::string html =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>pipediff explain</title><style>body{font-family:sans-serif;"
      "background:#18181c;color:#eee;margin:2em}img{max-width:100%}"
      "td,th{padding:.2em .8em;text-align:right}td:first-child{text-align:left}</style></head>"
      "<body>\n<h1>pipediff explain: " +
      escape_html(o.render.scene) + "</h1>\n<p>" + escape_html(o.a) +
      " from the notes' rules to GL's, one rule at a time, against " + escape_html(o.b) +
      " with GL's rules" +
      (gl.device.renderer.empty() ? "" : " (" + escape_html(gl.device.renderer) + ")") +
      ". The start is <b>" + notes_against_gl + "</b>.</p>\n";
  html +=
      "<h2>Each step</h2>\n<table><tr><th>step</th><th>pixels differing</th><th>mean_abs</th>"
      "<th>max_abs</th><th>pixels it changed</th><th>change in " +
      m + "</th></tr>\n";
  auto figure_cells = [](const CompareResult& r) {
    return td(std::to_string(r.pixels_differing)) + td(format_measure(r.mean_abs, false)) +
           td(std::to_string(r.max_abs_overall));
  };
  html += "<tr>" + td("start: " + std::string(notes_against_gl)) + figure_cells(explained.start) +
          "<td></td><td></td></tr>\n";
  for (const ExplainStep& step : explained.steps) {
    if (step.skipped) {
      html += "<tr>" + td(step.setting) + "<td colspan=5>" + escape_html(step.skip_reason) +
              "</td></tr>\n";
      continue;
    }
    html += "<tr>" + td(step.setting) + figure_cells(step.after) +
            td(std::to_string(step.change.pixels_differing)) +
            td(format_measure(double(step.change_in.of(measure)), true)) + "</tr>\n";
  }
  html += "<tr>" + td("final: gl") + figure_cells(explained.final_result) + "<td></td>" +
          td(format_measure(double(explained.sum_of_changes.of(measure)), true)) + "</tr>\n";
  html += "</table>\n<h2>The rules, largest share of " + m +
          " first</h2>\n<p>Each rule's effect on the " + std::string(measure_meaning(measure)) +
          " three ways: <b>share</b>, its order-free share (Shapley value, " +
          escape_html(share_method(explained.shares, o.a)) +
          "), which adds up over the rules to the final figure less the start's; <b>step</b>, "
          "switched on top of the rules above it in the table (the order matters: a rule can "
          "matter only once another is switched); <b>alone</b>, switched by itself from the "
          "notes' rules. Negative: the rule brings " +
          escape_html(o.a) + " closer to " + escape_html(o.b) + ".</p>\n";
  html += "<table><tr><th>rule</th><th>share</th><th>step</th><th>alone</th></tr>\n";
  for (const RuleRow& row : ranked_rules(explained, measure)) {
    html += "<tr>" + td(row.setting) +
            td(row.share ? format_measure(row.share->of(measure), true) : "-") +
            td(format_measure(double(row.step->change_in.of(measure)), true)) +
            td(row.alone ? format_measure(double(row.alone->change_in.of(measure)), true) : "-") +
            "</tr>\n";
  }
  html +=
      "</table>\n<p>Baselines: explain starts from " + std::string(notes_against_gl) + " (" +
      escape_html(o.a) + " on the notes' rules against " + escape_html(o.b) +
      " on GL's: " + std::to_string(explained.start.pixels_differing) +
      " pixels differ); <code>pipediff diff</code> by default draws both on the notes' rules, " +
      escape_html(o.b) + " as far as it can (" +
      std::to_string(explained.notes_view.result.pixels_differing) + " differ).</p>\n";
  for (std::size_t k = 0; k < explained.steps.size(); ++k) {
    if (pictures[k].empty()) continue;
    html += "<h2>" + escape_html(explained.steps[k].setting) + "</h2>\n<img alt=\"step\" src=\"" +
            pictures[k] + "\">\n";
  }
  html += "<h2>report.json</h2><pre>" + escape_html(report.dump(2)) + "</pre></body></html>\n";
  return html;
}

// The terminal: each step's figures side by side, then the rules ranked by their share.
void print_explain(const ExplainOptions& o, const ExplainResult& explained, Measure measure,
                   const std::map<std::string, std::vector<std::string>>& why) {
  const std::string m(measure_name(measure));
  const std::string heading = "step (A: " + o.a + ")";
  std::printf("%-30s %10s %10s %8s %10s %14s\n", heading.c_str(), "differing", "mean_abs",
              "max_abs", "changed", ("change " + m).c_str());
  auto print_row = [](const std::string& name, const CompareResult& r, const std::string& changed,
                      const std::string& change) {
    std::printf("%-30s %10zu %10.4f %8d %10s %14s\n", name.c_str(), r.pixels_differing, r.mean_abs,
                r.max_abs_overall, changed.c_str(), change.c_str());
  };
  print_row("start: " + std::string(notes_against_gl), explained.start, "", "");
  for (const ExplainStep& step : explained.steps) {
    if (step.skipped) {
      std::printf("%-30s %s\n", step.setting.c_str(), step.skip_reason.c_str());
      continue;
    }
    print_row(step.setting, step.after, std::to_string(step.change.pixels_differing),
              format_measure(double(step.change_in.of(measure)), true));
  }
  print_row("final: gl", explained.final_result, "",
            format_measure(double(explained.sum_of_changes.of(measure)), true));
  std::printf("(start %s %s over the steps = final %s: %s)\n",
              format_measure(double(magnitudes(explained.start).of(measure)), false).c_str(),
              format_measure(double(explained.sum_of_changes.of(measure)), true).c_str(),
              format_measure(double(magnitudes(explained.final_result).of(measure)), false).c_str(),
              explained.telescopes ? "the steps telescope" : "DOES NOT TELESCOPE");

  const ExplainShares& shares = explained.shares;
  const bool shared = !shares.rules.empty();
  std::printf("\nrules by %s of %s (%s), largest first; negative brings %s closer to %s\n",
              shared ? "share" : "step", m.c_str(), std::string(measure_meaning(measure)).c_str(),
              o.a.c_str(), o.b.c_str());
  std::printf("%-30s %14s %14s %14s\n", "rule", "share", "step", "alone");
  double share_sum = 0.0;
  for (const RuleRow& row : ranked_rules(explained, measure)) {
    const double share = row.share ? row.share->of(measure) : 0.0;
    share_sum += share;
    std::printf(
        "%-30s %14s %14s %14s\n", row.setting.c_str(),
        row.share ? format_measure(share, true).c_str() : "-",
        format_measure(double(row.step->change_in.of(measure)), true).c_str(),
        row.alone ? format_measure(double(row.alone->change_in.of(measure)), true).c_str() : "-");
  }
  const Magnitudes whole = magnitudes(explained.final_result) - magnitudes(explained.start);
  std::printf("%-30s %14s %14s %14s   = final - start: %s\n", "sum",
              shared ? format_measure(share_sum, true).c_str() : "-",
              format_measure(double(explained.sum_of_changes.of(measure)), true).c_str(), "",
              format_measure(double(whole.of(measure)), true).c_str());
  for (const auto& [setting, reasons] : why) {
    std::string text;
    for (const std::string& reason : reasons) text += (text.empty() ? "" : "; ") + reason;
    std::printf("%s changes nothing here: %s (pipediff lesson %s shows it)\n", setting.c_str(),
                text.c_str(), setting.substr(0, setting.find('=')).c_str());
  }
  if (shared) {
    std::printf(
        "share: the Shapley value, %s (%d more renders); step: on top of the rules above it in "
        "the steps' table; alone: from the notes' rules\n",
        share_method(shares, o.a).c_str(), shares.renders);
  } else {
    std::printf(
        "share: not worked out (--share-orders 0); step: on top of the rules above it; alone: "
        "from the notes' rules\n");
  }
  std::printf(
      "baselines: explain starts from %s (%s on the notes' rules against %s on GL's: %zu "
      "differ); pipediff diff by default draws both on the notes' rules, %s as far as it can "
      "(%zu differ; rules only %s follows: %zu)\n",
      notes_against_gl, o.a.c_str(), o.b.c_str(), explained.start.pixels_differing, o.b.c_str(),
      explained.notes_view.result.pixels_differing, o.a.c_str(),
      explained.notes_view.kept_rules.size());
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
      ->add_option("--measure", o->measure,
                   "what a share counts: abs (the summed absolute difference over pixels and "
                   "channels: how much), pixels (how many differ) or max (the largest difference)")
      ->capture_default_str();
  command
      ->add_option("--share-orders", o->share_orders,
                   "orders that estimate the order-free shares when more than 8 rules change A's "
                   "picture (fewer are shared exactly); 0: no shares, for a scene whose renders "
                   "are slow")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();

  return {command, [o]() {
            const Measure measure = parse_measure(o->measure);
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

            const std::vector<std::string> pictures = write_step_pictures(out, explained, o->b);
            const auto why = why_unchanged(explained, scene, a);
            const nlohmann::json report = explain_report(*o, b, explained, pictures, measure, why);
            out.write("report.json", report.dump(2) + "\n");
            out.write("report.html", explain_html(*o, explained, pictures, report, measure));
            out.commit();
            print_explain(*o, explained, measure, why);
            if (!quiet()) std::printf("wrote %s/report.html\n", o->out.c_str());
            return 0;
          }};
}

}  // namespace pipediff
