// report.json and report.html.
#include "compare/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/version.h"
#include "compare/fail_reason.h"
#include "compare/html_text.h"
#include "pipeline/rules.h"

namespace pipediff {
namespace {

nlohmann::json rgba(Rgba8 c) { return {c.r, c.g, c.b, c.a}; }

// Paths and messages may hold bytes that are not UTF-8: replaced, so a report is always written.
std::string dump(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json side_json(const SideInfo& side) {
  return {{"pipeline", side.pipeline},
          {"context", side.context},
          {"rules", side.rules},
          {"gl_renderer", side.device.renderer.empty() ? nlohmann::json(nullptr)
                                                       : nlohmann::json(side.device.renderer)},
          {"gl_vendor", side.device.vendor.empty() ? nlohmann::json(nullptr)
                                                   : nlohmann::json(side.device.vendor)},
          {"gl_version", side.device.version.empty() ? nlohmann::json(nullptr)
                                                     : nlohmann::json(side.device.version)},
          {"kept_rules", side.kept_rules}};
}

// The keys every comparison's JSON has: the figures, the version, and why it failed.
nlohmann::json metrics_json(const CompareResult& r, const ComparePolicy& policy) {
  nlohmann::json j = {
      {"version", pipediff_version},
      {"identical", r.identical},
      {"width", r.width},
      {"height", r.height},
      {"max_abs", r.max_abs_overall},
      {"mean_abs", r.mean_abs},
      {"rmse", r.rmse},
      {"psnr", r.psnr ? nlohmann::json(*r.psnr) : nlohmann::json(nullptr)},
      {"pixels_differing", r.pixels_differing},
      {"pixels_over_tolerance", r.pixels_over_tolerance},
      {"fraction_over_tolerance", r.fraction_over_tolerance},
      {"worst",
       {{"x", r.worst.x}, {"y", r.worst.y}, {"a", rgba(r.worst.a)}, {"b", rgba(r.worst.b)}}},
      {"pass", r.pass},
  };
  if (r.causes) {
    j["causes"] = {{"coverage", r.causes->coverage},
                   {"visibility", r.causes->visibility},
                   {"shading", r.causes->shading}};
  }
  if (!r.pass) j["reason"] = fail_reason(r, policy);
  return j;
}

nlohmann::json policy_json(const ComparePolicy& p) {
  nlohmann::json j = {
      {"kind", policy_kind_name(p.kind)},
      {"tolerance", p.tolerance},
      {"max_fraction", p.max_fraction},
      {"hard_fail", p.hard_fail > 255 ? nlohmann::json(nullptr) : nlohmann::json(p.hard_fail)},
      {"alpha", p.include_alpha}};
  if (p.kind == PolicyKind::position_tolerant) j["radius"] = p.radius;
  return j;
}

nlohmann::json diff_json(const CompareResult& result, const ComparePolicy& policy,
                         const SideInfo& a, const SideInfo& b, const std::string& scene) {
  nlohmann::json j = metrics_json(result, policy);
  j["inputs"] = {{"a", a.pipeline}, {"b", b.pipeline}, {"scene", scene}};
  j["a"] = side_json(a);
  j["b"] = side_json(b);
  j["policy"] = policy_json(policy);
  if (!a.asked_rules.empty() && !b.asked_rules.empty())
    j["comparison"] = comparison_name(a.asked_rules, b.asked_rules);
  j["rules_that_differ"] = nlohmann::json::array();
  for (const RuleDifference& d : differing_rules(a, b)) {
    j["rules_that_differ"].push_back({{"rule", d.rule}, {"a", d.a}, {"b", d.b}});
  }
  return j;
}

// The histogram of per-pixel errors as an inline SVG bar chart, bars on a log count scale.
std::string histogram_svg(const CompareResult& result) {
  std::size_t most = 1;
  for (std::size_t i = 1; i < 256; ++i) most = std::max(most, result.histogram[i]);
  std::string bars;
  for (std::size_t i = 1; i < 256; ++i) {
    if (!result.histogram[i]) continue;
    const double h = 100.0 * std::log1p(double(result.histogram[i])) / std::log1p(double(most));
    char bar[160];
    std::snprintf(
        bar, sizeof bar,
        "<rect x=\"%zu\" y=\"%.1f\" width=\"2\" height=\"%.1f\"><title>%zu: %zu</title></rect>",
        i * 2, 100.0 - h, h, i, result.histogram[i]);
    bars += bar;
  }
  return "<svg viewBox=\"0 0 512 100\" width=\"512\" height=\"100\" fill=\"#35b779\" "
         "style=\"background:#222\">" +
         bars +
         "</svg><br><small>pixels by their largest channel "
         "difference, 1 to 255 left to right (count on a log scale; 0 not drawn: " +
         std::to_string(result.histogram[0]) + " pixels equal)</small>";
}

}  // namespace

std::vector<RuleDifference> differing_rules(const SideInfo& a, const SideInfo& b) {
  std::vector<RuleDifference> differences;
  if (a.settings.size() != b.settings.size()) return differences;
  for (std::size_t i = 0; i < a.settings.size(); ++i) {
    if (a.settings[i].second != b.settings[i].second) {
      differences.push_back({a.settings[i].first, a.settings[i].second, b.settings[i].second});
    }
  }
  return differences;
}

std::string compare_report_json(const CompareResult& result, const ComparePolicy& policy,
                                const ReportInputs& inputs) {
  nlohmann::json j = metrics_json(result, policy);
  j["inputs"] = {{"a", inputs.a}, {"b", inputs.b}};
  if (!inputs.scene.empty()) j["inputs"]["scene"] = inputs.scene;
  j["policy"] = policy_json(policy);
  return dump(j);
}

std::string diff_report_json(const CompareResult& result, const ComparePolicy& policy,
                             const SideInfo& a, const SideInfo& b, const std::string& scene) {
  return dump(diff_json(result, policy, a, b, scene));
}

std::string error_report_json(const std::string& message, int exit_code) {
  return dump({{"error", message}, {"version", pipediff_version}, {"exit", exit_code}});
}

std::string diff_report_html(const CompareResult& result, const ComparePolicy& policy,
                             const SideInfo& a, const SideInfo& b, const std::string& scene,
                             const std::string& dir) {
  const nlohmann::json report = diff_json(result, policy, a, b, scene);
  auto image = [&](const char* name, const char* alt) {
    return "<img alt=\"" + std::string(alt) + "\" src=\"" + png_data_uri(dir + "/" + name) + "\">";
  };
  auto side = [&](const char* key) {
    const auto& s = report[key];
    std::string text = s["pipeline"].get<std::string>();
    if (!s["gl_renderer"].is_null())
      text += " on " + s["gl_renderer"].get<std::string>() + " (" +
              s["context"].get<std::string>() + ")";
    return escape_html(text) + "<br><small>" + escape_html(s["rules"].get<std::string>()) +
           "</small>";
  };
  std::string rows;
  for (const char* key : {"identical", "max_abs", "mean_abs", "rmse", "psnr", "pixels_differing",
                          "pixels_over_tolerance", "fraction_over_tolerance", "pass", "reason"}) {
    if (!report.contains(key)) continue;
    rows += "<tr><th>" + std::string(key) + "</th><td>" + escape_html(report[key].dump()) +
            "</td></tr>\n";
  }
  rows += "<tr><th>worst pixel</th><td>(" + std::to_string(result.worst.x) + ", " +
          std::to_string(result.worst.y) + "): " + report["worst"]["a"].dump() + " against " +
          report["worst"]["b"].dump() + "</td></tr>\n";
  rows += "<tr><th>densest window</th><td>" + std::to_string(result.densest.size) + "x" +
          std::to_string(result.densest.size) + " at (" + std::to_string(result.densest.x) + ", " +
          std::to_string(result.densest.y) + "): " + std::to_string(result.densest.count) +
          " pixels differ</td></tr>\n";
  if (report.contains("causes")) {
    const char* meanings[] = {"one side drew something here and the other nothing",
                              "both drew, but different primitives won the depth test",
                              "the same primitive won on both sides, in different colours"};
    int k = 0;
    for (const char* cause : {"coverage", "visibility", "shading"}) {
      rows += "<tr><th>cause: " + std::string(cause) + "</th><td>" +
              report["causes"][cause].dump() + " <small>(" + meanings[k++] +
              ")</small></td></tr>\n";
    }
  }
  std::string rules = "<p>A and B follow the same rules.</p>\n";
  const std::vector<RuleDifference> differences = differing_rules(a, b);
  if (!differences.empty()) {
    rules = "<table><tr><th>rule</th><th>A</th><th>B</th></tr>\n";
    for (const RuleDifference& d : differences) {
      rules += "<tr><td>" + escape_html(d.rule) + "</td><td>" + escape_html(d.a) + "</td><td>" +
               escape_html(d.b) + "</td></tr>\n";
    }
    rules += "</table>\n<p><code>pipediff explain --scene " + escape_html(scene) + " --a " +
             escape_html(a.pipeline) + " --b " + escape_html(b.pipeline) +
             " --out DIR</code> attributes the difference: it switches A from the notes' rules to "
             "GL's a rule at a time and measures each rule's share.</p>\n";
  }
  return "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>pipediff: " +
         escape_html(scene) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;background:#18181c;color:#eee;margin:2em}\n"
         "img{max-width:100%;image-rendering:pixelated;border:1px solid #444}\n"
         ".panels{display:grid;grid-template-columns:repeat(auto-fit,minmax(256px,1fr));gap:1em}\n"
         "pre{white-space:pre-wrap}table{border-collapse:collapse}th,td{padding:.2em "
         ".8em;text-align:left;border-bottom:1px solid #333}\n"
         "</style></head><body>\n<h1>pipediff: " +
         escape_html(scene) +
         "</h1>\n"
         "<p><b>A</b>: " +
         side("a") + "</p>\n<p><b>B</b>: " + side("b") +
         "</p>\n"
         "<h2>At a glance</h2>\n" +
         image("composite.png", "A, B and their difference") + "\n<h2>Figures</h2>\n<table>\n" +
         rows + "</table>\n<h2>Rules on which A and B differ</h2>\n" + rules + "<h2>Errors</h2>\n" +
         histogram_svg(result) + "\n<h2>Pictures</h2>\n<div class=\"panels\">\n<figure>" +
         image("a.png", "A") + "<figcaption>A</figcaption></figure>\n<figure>" +
         image("b.png", "B") + "<figcaption>B</figcaption></figure>\n<figure>" +
         image("heatmap.png", "error heatmap") +
         "<figcaption>per-pixel error</figcaption></figure>\n<figure>" +
         image("mask.png", "causes") +
         "<figcaption>cause of each difference</figcaption></figure>\n</div>\n"
         "<h2>report.json</h2>\n<pre>" +
         escape_html(dump(report)) + "</pre>\n</body></html>\n";
}

}  // namespace pipediff
