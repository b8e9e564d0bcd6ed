// Predict mode in the window: the round's start (explain first, then predict.h's pixel, pinned
// in the inspector), the script's predict, answer and reveal, and the Predict tab. While a round
// is open the pictures and the inspector keep B, the cause and the trace hidden (b_hidden).
#include <imgui.h>

#include <string>

#include "base/error.h"
#include "compare/diff_pictures.h"
#include "view/view_app.h"

namespace pipediff {
namespace {

constexpr Cause asked_causes[] = {Cause::coverage, Cause::visibility, Cause::shading};
constexpr Brighter asked_brighter[] = {Brighter::a, Brighter::b, Brighter::same};

const char* brighter_label(Brighter b) {
  return b == Brighter::same ? "same" : b == Brighter::a ? "A" : "B";
}

ImVec4 colour_of(Rgba8 c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f}; }

// "right" in green or "wrong" in red, after an answer.
void mark(bool right) {
  ImGui::SameLine();
  if (right) {
    ImGui::TextColored({0.4f, 0.9f, 0.4f, 1}, "right");
  } else {
    ImGui::TextColored({1, 0.45f, 0.45f, 1}, "wrong");
  }
}

void swatch(const char* id, Rgba8 c) {
  ImGui::ColorButton(id, colour_of(c), ImGuiColorEditFlags_NoTooltip, {14, 14});
  ImGui::SameLine();
}

// The rules a round's rule answer can name: explain's steps that A drew, and none.
std::vector<std::string> rule_choices(const ExplainResult& r) {
  std::vector<std::string> names;
  for (const ExplainStep& step : r.steps) {
    if (!step.skipped) names.emplace_back(describe(step.rule).name);
  }
  names.emplace_back("none");
  return names;
}

}  // namespace

std::string ViewApp::start_predict() {
  if (!explain_ || !explain_->result || explain_->generation != generation_) {
    // The round is explain's: run it for this view first, and start when it comes.
    predict_waits_for_explain_ = true;
    request_explain();
    return {};
  }
  const std::optional<PredictTruth> truth = predict_truth(*explain_->result, predict_.rounds());
  if (!truth) return "predict: A and B do not differ at explain's start: nothing to predict";
  predict_.start(*truth);
  show_step(start_step);
  pinned_ = false;
  move_inspector(truth->pixel, true);
  tab_wanted_ = "predict";
  message_ = "predict: pixel (" + std::to_string(truth->pixel.x) + ", " +
             std::to_string(truth->pixel.y) + "): B and the cause are hidden until you reveal";
  return {};
}

void ViewApp::run_predict_command(const ScriptCommand& c) {
  if (c.name == "predict") {
    const std::string why = start_predict();
    if (!why.empty()) throw InputError(why);
    return;
  }
  if (c.name == "reveal") {
    predict_.reveal();
    return;
  }
  const std::string &what = c.args[0], &value = c.args[1];
  if (what == "brighter") {
    predict_.answer_brighter(value);
  } else if (what == "cause") {
    predict_.answer_cause(value);
  } else if (what == "rule") {
    predict_.answer_rule(value);
  } else {
    throw InputError("answer: '" + what + "': use answer brighter, answer cause or answer rule");
  }
}

void ViewApp::draw_predict() {
  ImGui::TextWrapped(
      "The window picks a pixel where A and B differ at explain's start (%s), shows A there and "
      "hides B and the cause. Guess which side is brighter, why the pixel differs and which rule "
      "makes it match B, then reveal.",
      notes_against_gl);
  auto guarded = [&](auto&& act) {
    try {
      act();
    } catch (const std::exception& e) {
      message_ = e.what();
    }
  };
  ImGui::BeginDisabled(explain_running_);
  if (ImGui::Button(predict_.active() ? "next pixel" : "predict a pixel")) {
    guarded([&] {
      const std::string why = start_predict();
      if (!why.empty()) message_ = why;
    });
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("score %d of %d", predict_.score(), predict_.asked());
  if (explain_running_) ImGui::TextDisabled("explaining the view first...");
  if (!predict_.active() || !explain_ || !explain_->result) return;

  const PredictTruth& t = predict_.truth();
  const PredictAnswers& given = predict_.answers();
  const bool revealed = predict_.revealed();
  ImGui::Separator();
  ImGui::Text("round %d: pixel (%d, %d)", predict_.rounds(), t.pixel.x, t.pixel.y);
  swatch("##a", t.a);
  ImGui::Text("A: %s   %d %d %d", sides_[0].pipeline.c_str(), t.a.r, t.a.g, t.a.b);
  if (revealed) {
    swatch("##b", t.b);
    ImGui::Text("B: %s   %d %d %d", sides_[1].pipeline.c_str(), t.b.r, t.b.g, t.b.b);
  } else {
    ImGui::TextDisabled("B: hidden until you reveal");
  }

  ImGui::BeginDisabled(revealed);
  ImGui::TextUnformatted("1. Which side is brighter here (r + g + b)?");
  for (const Brighter b : asked_brighter) {
    ImGui::SameLine();
    const std::string label = brighter_label(b) + std::string("##brighter");
    if (ImGui::RadioButton(label.c_str(), given.brighter == b)) {
      guarded([&] { predict_.answer_brighter(brighter_name(b)); });
    }
  }
  ImGui::TextUnformatted("2. Why does it differ?");
  for (const Cause cause : asked_causes) {
    ImGui::SameLine();
    const std::string label(cause_name(cause));
    if (ImGui::RadioButton(label.c_str(), given.cause == cause)) {
      guarded([&] { predict_.answer_cause(label); });
    }
  }
  ImGui::TextUnformatted("3. Which rule's step makes it match B?");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(widths_.rule_value_combo);
  if (ImGui::BeginCombo("##rule", given.rule ? given.rule->c_str() : "choose")) {
    for (const std::string& name : rule_choices(*explain_->result)) {
      if (ImGui::Selectable(name.c_str(), given.rule == name)) {
        guarded([&] { predict_.answer_rule(name); });
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button("reveal")) guarded([&] { predict_.reveal(); });
  ImGui::EndDisabled();
  if (!revealed) return;

  ImGui::Separator();
  ImGui::Text("brighter: %s (r + g + b: A %d, B %d)", brighter_label(t.brighter),
              t.a.r + t.a.g + t.a.b, t.b.r + t.b.g + t.b.b);
  mark(predict_.brighter_right());
  ImGui::TextColored(colour_of(cause_colour(t.cause)), "cause: %s",
                     std::string(cause_name(t.cause)).c_str());
  mark(predict_.cause_right());
  if (t.step > 0) {
    ImGui::Text("rule: %s (step %d: A matches B after it)", t.setting.c_str(), t.step);
  } else {
    ImGui::Text("rule: none (no step makes A match B here)");
  }
  mark(predict_.rule_right());
  ImGui::Spacing();
  ImGui::TextDisabled("trace of A at the pixel, on the notes' rules");
  ImGui::Separator();
  draw_trace();
}

}  // namespace pipediff
