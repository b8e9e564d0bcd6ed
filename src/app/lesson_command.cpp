// pipediff lesson RULE: one pipeline drawn on the notes' rules and with one rule flipped, the
// pixels the flip changes and by how much, enlarged pictures of them, what the docs say of the
// rule and which section of the notes it departs from; where it changes nothing, why.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "base/output_folder.h"
#include "base/warnings.h"
#include "commands.h"
#include "session/diff_folder.h"
#include "session/lesson.h"
#include "session/measure.h"
#include "session/rule_docs.h"

namespace pipediff {
namespace {

struct LessonOptions {
  std::string rule;
  RenderOptions render;
  std::string pipeline;  // empty: the first that follows both values
  std::string out;
};

// Words to lines of at most `width` characters, each after `indent`.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width = 96) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

// The lesson as the terminal shows it, and lesson.txt holds.
std::string lesson_text(const LessonPlan& plan, const LessonResult& result,
                        const std::string& out) {
  const RuleDescriptor& rule = *plan.rule;
  const std::string section(rule.notes_section);
  const CompareResult& change = result.change;
  const long long pixels = (long long)change.width * change.height;
  char line[512];
  std::string text =
      "lesson: " + std::string(rule.name) + ", one rule flipped on " + plan.notes.pipeline + "\n";
  std::snprintf(line, sizeof line, "  %-9s %s%s, %dx%d, %s%s\n", "scene", plan.notes.scene.c_str(),
                plan.own_scene ? " (the rule's own)" : "", change.width, change.height,
                shading_name(result.notes_side.request.shading),
                plan.notes.wireframe ? ", wireframe" : "");
  text += line;
  const std::string heading = notes_heading(section);
  text += "  notes     " + rule.setting(plan.from) + "   (Wright, notes " + section +
          (heading.empty() ? "" : ": " + heading.substr(heading.find(' ') + 1)) + "; " +
          notes_link(section) + ")\n";
  text += "  flipped   " + rule.setting(plan.to) + "\n";
  text += wrapped("meaning: " + std::string(rule.meaning), "  ");
  text += "\nwhat the docs say (docs/pipelines.md, \"" + rule_heading(rule.name) + "\"):\n";
  // The first two paragraphs, where each section says what the notes and GL do; lesson.json and
  // docs/pipelines.md hold the rest.
  const std::vector<std::string> paragraphs = rule_paragraphs(rule.name);
  for (std::size_t k = 0; k < paragraphs.size() && k < 2; ++k) text += wrapped(paragraphs[k], "  ");
  if (paragraphs.size() > 2) text += "  (more in docs/pipelines.md)\n";
  text += "\n";
  if (change.pixels_differing == 0) {
    text += "changed   no pixel. Why:\n";
    for (const std::string& reason : result.why_unchanged) text += wrapped("- " + reason, "  ");
    return text;
  }
  text += wrapped("look for: " + std::string(lesson_scene(rule.id).look_for), "");
  std::snprintf(line, sizeof line,
                "changed   %s of %s pixels (%.2f%%), by up to %d of 255; mean_abs %.4f, abs %s\n",
                format_measure(double(change.pixels_differing), false).c_str(),
                format_measure(double(pixels), false).c_str(),
                100.0 * double(change.pixels_differing) / double(pixels), change.max_abs_overall,
                change.mean_abs, format_measure(double(change.sum_abs), false).c_str());
  text += line;
  if (change.causes) {
    std::snprintf(line, sizeof line,
                  "causes    coverage %zu (drawn on one side only), visibility %zu (another "
                  "triangle in front), shading %zu (same triangle, another colour)\n",
                  change.causes->coverage, change.causes->visibility, change.causes->shading);
    text += line;
  }
  text += "pictures  " + out + "/composite.png: the notes' rules | flipped | the difference\n";
  return text;
}

nlohmann::json lesson_json(const LessonPlan& plan, const LessonResult& result) {
  const RuleDescriptor& rule = *plan.rule;
  const CompareResult& change = result.change;
  nlohmann::json j = {{"rule", rule.name},
                      {"from", rule.setting(plan.from)},
                      {"to", rule.setting(plan.to)},
                      {"pipeline", plan.notes.pipeline},
                      {"scene", plan.notes.scene},
                      {"own_scene", plan.own_scene},
                      {"width", change.width},
                      {"height", change.height},
                      {"notes_section", rule.notes_section},
                      {"notes_link", notes_link(rule.notes_section)},
                      {"docs", rule_paragraphs(rule.name)},
                      {"look_for", lesson_scene(rule.id).look_for},
                      {"pixels_changed", change.pixels_differing},
                      {"max_abs", change.max_abs_overall},
                      {"mean_abs", change.mean_abs},
                      {"sum_abs", change.sum_abs},
                      {"why_unchanged", result.why_unchanged}};
  if (change.causes) {
    j["causes"] = {{"coverage", change.causes->coverage},
                   {"visibility", change.causes->visibility},
                   {"shading", change.causes->shading}};
  }
  return j;
}

std::string rule_list() {
  std::string names;
  for (const RuleDescriptor& rule : rule_descriptors())
    names += (names.empty() ? "" : ", ") + std::string(rule.name);
  return names;
}

}  // namespace

Command add_lesson_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "lesson",
      "One rule at a time: the same pipeline on the notes' rules and with RULE flipped, the "
      "pixels it changes, enlarged, and what the docs and the notes say of it");
  auto o = std::make_shared<LessonOptions>();
  command
      ->add_option("rule", o->rule,
                   "a rule (falloff) or a rule and the value to flip to (texture=gl-bilinear): " +
                       rule_list())
      ->required();
  add_render_options(*command, o->render, false);
  // Lesson sets the rules itself: the notes' on one side, one rule flipped on the other.
  command->remove_option(command->get_option("--rules"));
  command->get_option("--scene")->required(false)->description(
      "the scene to flip it on (default: the rule's own built-in lesson scene)");
  command->add_option("--pipeline", o->pipeline,
                      "the pipeline to draw both with (default: the first that follows both "
                      "values, cpu-raster for most rules)");
  command
      ->add_option("--out", o->out,
                   "folder for a.png (notes), b.png (flipped), heatmap.png, mask.png, "
                   "composite.png, report.json, report.html, lesson.json and lesson.txt")
      ->required();

  return {command, [o]() {
            OutputFolder out(o->out);  // before drawing, so a bad --out fails at once
            RenderOptions options = o->render;
            options.pipeline = o->pipeline;
            const LessonPlan plan = plan_lesson(o->rule, options);
            check_render_options(plan.notes);
            check_render_options(plan.flipped);
            const Scene scene = load_render_scene(plan.notes);
            const LessonResult result = run_lesson(plan, scene);
            // The folder diff writes, A the notes' side and B the flipped one.
            write_diff_folder(out, {plan.notes, result.notes_side, result.notes_frame},
                              {plan.flipped, result.flipped_side, result.flipped_frame},
                              result.change, ComparePolicy{}, plan.notes.scene, nullptr, false);
            const std::string text = lesson_text(plan, result, o->out);
            out.write("lesson.json", lesson_json(plan, result).dump(2) + "\n");
            out.write("lesson.txt", text);
            out.commit();
            std::fputs(text.c_str(), stdout);
            return 0;
          }};
}

}  // namespace pipediff
