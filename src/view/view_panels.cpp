// The Dear ImGui panels: the figures of the comparison shown, the controls (pipelines, shading,
// every rule with the values a pipeline cannot follow shown disabled and why, each drop-down as
// wide as its longest value), explain's rules ranked by their share, saving, and the status bar
// with the last message. Also the figures' JSON for --script, built from the values the panels
// show. The inspector is in view_inspector.cpp, the Predict tab in view_predict.cpp.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "compare/diff_pictures.h"
#include "pipeline/capabilities.h"
#include "registry/registry.h"
#include "view/explain_table.h"
#include "view/view_app.h"
#include "view/view_widgets.h"

namespace pipediff {
namespace {

// Why `pipeline` cannot draw `request` with `rule` at `value`, or empty.
std::string rule_refusal(const PipelineCapabilities& pipeline, RenderRequest request, RuleId rule,
                         int value) {
  if (pipeline.rules.follows(rule, value)) return {};
  set_rule_value(request.rules, rule, value);
  for (const std::string& line : refusals(pipeline, request)) {
    if (line.find(describe(rule).name) != std::string::npos) return line;
  }
  return std::string(pipeline.pipeline) + " cannot follow " + describe(rule).setting(value);
}

nlohmann::json vec_json(glm::vec3 v) { return {v.x, v.y, v.z}; }

// Dear ImGui's sizes that widths add to their text, for `font`.
WidgetStyle widget_style(const ImFont* font) {
  const ImGuiStyle& st = ImGui::GetStyle();
  return {st.FramePadding.x, font->FontSize + 2 * st.FramePadding.y, st.CellPadding.x,
          st.WindowPadding.x, st.ScrollbarSize};
}

// A text's width as this frame draws it.
float drawn_width(std::string_view text) {
  return ImGui::CalcTextSize(text.data(), text.data() + text.size()).x;
}

}  // namespace

void ViewApp::draw_interface() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_pictures();
  draw_side_panel();
  draw_status_bar();
  ImGui::Render();
  glViewport(0, 0, window_size_.x, window_size_.y);
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

ShownView ViewApp::shown() const {
  ShownView view;
  if (!frame_) return view;
  if (explain_step_ == 0) {
    view = {&frame_->a,      &frame_->b,      &frame_->figures, sides_[0].rules,
            sides_[1].rules, sides_[0].asked, sides_[1].asked,  "live"};
    return view;
  }
  const ExplainResult& r = *explain_->result;
  view.b = &r.b_frame;
  view.b_rules = explain_sides_[1].request.rules;
  view.b_asked = "gl";
  if (explain_step_ == start_step) {
    view.a = &r.a_start_frame;
    view.figures = &r.start;
    view.a_rules = explain_sides_[0].request.rules;
    view.a_asked = "notes";
    view.name = "explain start: " + std::string(notes_against_gl);
    return view;
  }
  const ExplainStep& step = r.steps[std::size_t(explain_step_) - 1];
  view.a = &step.a_frame;
  view.figures = &step.after;
  view.a_rules = step.rules;
  // Its rules by how explain reached them: the whole list would not fit a title.
  view.a_asked =
      "notes + steps 1-" + std::to_string(explain_step_) + " at GL's (" + step.setting + ")";
  view.name = "explain step " + std::to_string(explain_step_) + ": " + step.setting;
  return view;
}

void ViewApp::show_step(int step) {
  const int before = explain_step_;
  explain_step_ = explain_ && explain_->result ? step : 0;
  if (explain_step_ != before && inspected_) {
    trace_.reset();
    trace_wanted_ = true;  // the trace follows the rules of what is shown
  }
  const ShownView view = shown();
  if (!view.a) return;
  texture_a_.upload(view.a->width, view.a->height, view.a->colour.data());
  texture_b_.upload(view.b->width, view.b->height, view.b->colour.data());
  if (explain_step_ == 0) {  // the worker drew the live view's pictures
    texture_difference_.upload(frame_->error_map);
    texture_causes_.upload(frame_->cause_map);
  } else {
    texture_difference_.upload(error_map(*view.figures));
    texture_causes_.upload(cause_map_picture(*view.figures));
  }
}

void ViewApp::update_widths() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();
  if (!io.Fonts->IsBuilt()) io.Fonts->Build();
  // Before the first frame Dear ImGui has no current font: measure with the font itself.
  const ImFont* font = io.Fonts->Fonts[0];
  const TextWidth text = [font](std::string_view s) {
    return font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, s.data(), s.data() + s.size()).x;
  };
  const WidgetStyle style = widget_style(font);
  std::vector<std::string_view> names;
  for (const PipelineCapabilities* p : pipelines()) names.push_back(p->pipeline);
  const float before = widths_.side_panel;
  widths_ = control_widths(names, text, style, min_side_panel_width,
                           (long long)width_ * (long long)height_);
  // The pictures keep at least half the window.
  widths_.side_panel =
      std::min(widths_.side_panel, std::max(min_side_panel_width, 0.5f * float(window_size_.x)));
  if (widths_.side_panel != before)
    viewport_ = fit_viewport(mode_, picture_area(), width_, height_);
}

// The widths the layout gave the controls, and each label's width as Dear ImGui draws it, so
// that a test can hold every drop-down to its longest label.
nlohmann::json ViewApp::controls_json() const {
  const ImGuiStyle& st = ImGui::GetStyle();
  nlohmann::json rules = nlohmann::json::array();
  for (const RuleDescriptor& rule : rule_descriptors()) {
    nlohmann::json labels = nlohmann::json::array();
    for (const std::string_view label : rule.values()) {
      const std::string text(label);
      labels.push_back({{"label", text}, {"text_width", ImGui::CalcTextSize(text.c_str()).x}});
    }
    rules.push_back({{"rule", std::string(rule.name)},
                     {"combo_width", widths_.rule_value_combo},
                     {"labels", labels}});
  }
  return {{"frame_padding_x", st.FramePadding.x},
          {"arrow_width", ImGui::GetFrameHeight()},
          {"rule_combos", rules},
          {"pipeline_combo_width", widths_.pipeline_combo},
          {"rules_table_width", widths_.rules_table},
          {"explain_table_width", widths_.explain_table},
          {"side_panel_width", widths_.side_panel}};
}

void ViewApp::draw_side_panel() {
  const float width = widths_.side_panel;
  ImGui::SetNextWindowPos({float(window_size_.x) - width, 0});
  ImGui::SetNextWindowSize({width, float(window_size_.y) - status_bar_height});
  ImGui::Begin("pipediff-view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  draw_figures();
  // In view_tabs' order.
  static const std::pair<const char*, void (ViewApp::*)()> tabs[] = {
      {"Inspector", &ViewApp::draw_inspector}, {"Controls", &ViewApp::draw_controls},
      {"Explain", &ViewApp::draw_explain},     {"Predict", &ViewApp::draw_predict},
      {"Save", &ViewApp::draw_save},           {"Keys", &ViewApp::draw_keys}};
  static_assert(std::size(tabs) == std::size(view_tabs));
  if (ImGui::BeginTabBar("tabs")) {
    for (std::size_t k = 0; k < std::size(tabs); ++k) {
      const bool wanted = tab_wanted_ == view_tabs[k];
      const auto [label, draw] = tabs[k];
      if (ImGui::BeginTabItem(label, nullptr, wanted ? ImGuiTabItemFlags_SetSelected : 0)) {
        (this->*draw)();
        ImGui::EndTabItem();
      }
    }
    tab_wanted_.clear();
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void ViewApp::draw_keys() { ImGui::TextUnformatted(view_keys_text); }

void ViewApp::draw_figures() {
  const ShownView view = shown();
  for (int s = 0; s < 2; ++s) {
    const bool gl = find_pipeline(sides_[s].pipeline).gl_context;
    ImGui::Text("%s: %s%s", side_letters[s], sides_[s].pipeline.c_str(),
                gl ? (" (" + sides_[s].context + ")").c_str() : "");
    ImGui::SameLine(170);
    ImGui::PushTextWrapPos(0);
    const PipelineRules& rules = !view.a ? sides_[s].rules : s == 0 ? view.a_rules : view.b_rules;
    ImGui::TextDisabled("rules %s", rule_spec(rules).c_str());
    ImGui::PopTextWrapPos();
  }
  if (!side_error_.empty()) ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s", side_error_.c_str());
  if (!view.a) return;
  const CompareResult& r = *view.figures;
  if (explain_step_ != 0) ImGui::TextColored({1, 0.8f, 0.3f, 1}, "%s", view.name.c_str());
  ImGui::Text("max_abs %d   mean_abs %.4f   rmse %.4f", r.max_abs_overall, r.mean_abs, r.rmse);
  ImGui::Text("pixels differing %zu (%.3f%%)  %s", r.pixels_differing,
              100.0 * double(r.pixels_differing) / double(std::max(1, r.width * r.height)),
              r.pass ? "PASS" : "FAIL");
  if (r.causes) {
    ImGui::TextColored(cause_ink(Cause::coverage), "coverage %zu", r.causes->coverage);
    ImGui::SameLine();
    ImGui::TextColored(cause_ink(Cause::visibility), "visibility %zu", r.causes->visibility);
    ImGui::SameLine();
    ImGui::TextColored(cause_ink(Cause::shading), "shading %zu", r.causes->shading);
  }
  ImGui::TextDisabled("A %.1f ms, B %.1f ms, compare %.1f ms", frame_->a_ms, frame_->b_ms,
                      frame_->compare_ms);
  ImGui::Separator();
}

void ViewApp::draw_controls() {
  const std::vector<const PipelineCapabilities*>& all = pipelines();
  for (int s = 0; s < 2; ++s) {
    ImGui::PushID(s);
    ImGui::SetNextItemWidth(widths_.pipeline_combo);
    if (ImGui::BeginCombo(side_letters[s], sides_[s].pipeline.c_str())) {
      for (const PipelineCapabilities* p : all) {
        const std::string name(p->pipeline);
        // A pipeline that cannot draw this view is greyed, with the command line's reason.
        const std::string refusal = pipeline_refusal(s, name);
        ImGui::BeginDisabled(!refusal.empty());
        if (ImGui::Selectable(name.c_str(), name == sides_[s].pipeline)) {
          try {
            set_pipeline(s, name);
          } catch (const std::exception& e) {
            message_ = e.what();
          }
        }
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
          ImGui::SetTooltip("%s%s%s", std::string(p->description).c_str(),
                            refusal.empty() ? "" : "\n", refusal.c_str());
        }
      }
      ImGui::EndCombo();
    }
    if (find_pipeline(sides_[s].pipeline).gl_context) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(100);
      if (ImGui::BeginCombo("context", sides_[s].context.c_str())) {
        for (const char* context : {"egl", "osmesa"}) {
          if (ImGui::Selectable(context, sides_[s].context == context)) set_context(s, context);
        }
        ImGui::EndCombo();
      }
    }
    ImGui::PopID();
  }
  const PipelineCapabilities* p[2] = {&find_pipeline(sides_[0].pipeline),
                                      &find_pipeline(sides_[1].pipeline)};
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("shading", shading_name(shading_))) {
    for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong}) {
      const bool possible = p[0]->can_shade(s) && p[1]->can_shade(s);
      ImGui::BeginDisabled(!possible);
      if (ImGui::Selectable(shading_name(s), s == shading_)) set_shading(s);
      ImGui::EndDisabled();
      if (!possible && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        const PipelineCapabilities& refuser = p[0]->can_shade(s) ? *p[1] : *p[0];
        ImGui::SetTooltip("%s", std::string(refuser.shading_limit).c_str());
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::Checkbox("wireframe", &wireframe_)) request_frame();
  const bool any_shadows = p[0]->shadows || p[1]->shadows;
  ImGui::BeginDisabled(!any_shadows);
  ImGui::SameLine();
  if (ImGui::Checkbox("shadows (cpu-ray)", &shadows_.enabled)) request_frame();
  ImGui::EndDisabled();
  if (shadows_.enabled) {
    ImGui::SetNextItemWidth(160);
    if (ImGui::SliderInt("soft samples", &shadows_.samples, 0, 256)) request_frame();
  }
  int size[2] = {width_, height_};
  ImGui::SetNextItemWidth(160);
  if (ImGui::InputInt2("size", size, ImGuiInputTextFlags_EnterReturnsTrue)) {
    try {
      set_size(size[0], size[1]);
    } catch (const std::exception& e) {
      message_ = e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("fit window")) {
    const Rect area = picture_area();
    const int n = mode_ == ViewMode::side_by_side ? 3 : 1;
    set_size(std::max(16, int((area.width - float(n - 1) * panel_gap) / float(n))),
             std::max(16, int(area.height)));
  }

  section("rules");
  if (ImGui::Button("notes")) apply_preset("notes");
  ImGui::SameLine();
  if (ImGui::Button("gl")) apply_preset("gl");
  ImGui::SameLine();
  ImGui::TextDisabled("presets, on both sides");
  // Each column as wide as its longest text: a value reads whole ("pixel-centre", not "p").
  if (ImGui::BeginTable("rules", 3, ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("rule", ImGuiTableColumnFlags_WidthFixed, widths_.rule_name);
    ImGui::TableSetupColumn("A", ImGuiTableColumnFlags_WidthFixed, widths_.rule_value_combo);
    ImGui::TableSetupColumn("B", ImGuiTableColumnFlags_WidthFixed, widths_.rule_value_combo);
    ImGui::TableHeadersRow();
    for (const RuleDescriptor& rule : rule_descriptors()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool differ = rule.get(sides_[0].rules) != rule.get(sides_[1].rules);
      if (differ) {
        ImGui::TextColored({1, 0.8f, 0.3f, 1}, "%s", std::string(rule.name).c_str());
      } else {
        ImGui::TextUnformatted(std::string(rule.name).c_str());
      }
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s\nnotes %s: %s; gl: %s", std::string(rule.meaning).c_str(),
                          std::string(rule.notes_section).c_str(),
                          std::string(rule.labels[rule.notes_value]).c_str(),
                          std::string(rule.labels[rule.gl_value]).c_str());
      }
      for (int s = 0; s < 2; ++s) {
        ImGui::TableNextColumn();
        ImGui::PushID(int(rule.id) * 2 + s);
        const int current = rule.get(sides_[s].rules);
        ImGui::SetNextItemWidth(widths_.rule_value_combo);
        if (ImGui::BeginCombo("##v", std::string(rule.labels[current]).c_str())) {
          const RenderRequest request = prepare(s).request;
          for (int v = 0; v < rule.value_count; ++v) {
            const std::string refusal = rule_refusal(*p[s], request, rule.id, v);
            ImGui::BeginDisabled(!refusal.empty());
            if (ImGui::Selectable(std::string(rule.labels[v]).c_str(), v == current)) {
              set_rule(s, rule.id, v);
            }
            ImGui::EndDisabled();
            if (!refusal.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
              ImGui::SetTooltip("%s", refusal.c_str());
            }
          }
          ImGui::EndCombo();
        }
        ImGui::PopID();
      }
    }
    ImGui::EndTable();
  }
  for (int s = 0; s < 2; ++s) {
    for (const std::string& kept : sides_[s].kept)
      ImGui::TextDisabled("%s keeps %s", side_letters[s], kept.c_str());
  }

  section("view");
  int mode = int(mode_);
  const char* labels[] = {"A | B | difference (S)", "A (A)",     "B (B)",   "difference (D)",
                          "cause mask (M)",         "blink (K)", "wipe (W)"};
  ImGui::SetNextItemWidth(220);
  if (ImGui::Combo("view", &mode, labels, IM_ARRAYSIZE(labels))) set_mode(ViewMode(mode));
  if (mode_ == ViewMode::blink) {
    ImGui::Checkbox("blink on its own (T)", &blink_auto_);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("Hz", &blink_hz_, 0.5f, 10.0f, "%.1f");
  }
  ImGui::Text("zoom %.3gx", viewport_.zoom);
  ImGui::SameLine();
  if (ImGui::Button("fit (F)")) viewport_ = fit_viewport(mode_, picture_area(), width_, height_);
  ImGui::SameLine();
  if (ImGui::Button("1:1 (1)")) on_key(GLFW_KEY_1, true, 0);
  if (ImGui::Button("reset camera (Home)")) on_key(GLFW_KEY_HOME, true, 0);

  section("worst view");
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("views", &worst_views_);
  worst_views_ = std::clamp(worst_views_, 1, 10000);
  ImGui::SameLine();
  ImGui::BeginDisabled(worst_.has_value());
  if (ImGui::Button("find the worst")) start_worst_view(worst_views_);
  ImGui::EndDisabled();
  if (worst_) ImGui::Text("view %d of %d", worst_->done + 1, worst_->views);
}

void ViewApp::draw_explain() {
  ImGui::TextWrapped(
      "A from the notes' rules to GL's, one rule at a time, against B with GL's rules, in this "
      "view (as pipediff explain). Choose a row to see its A against B.");
  ImGui::BeginDisabled(explain_running_);
  if (ImGui::Button("explain this view (E)")) request_explain();
  ImGui::EndDisabled();
  ImGui::SameLine();
  std::array<std::string_view, all_measures.size()> measures;
  for (std::size_t m = 0; m < measures.size(); ++m) measures[m] = measure_name(all_measures[m]);
  ImGui::SetNextItemWidth(combo_width(measures, drawn_width, widget_style(ImGui::GetFont())));
  if (ImGui::BeginCombo("rank by", measure_name(explain_measure_).data())) {
    for (const Measure m : all_measures) {
      if (ImGui::Selectable(measure_name(m).data(), m == explain_measure_)) explain_measure_ = m;
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "what a share counts: pixels (how many differ), abs (the summed absolute "
        "difference: how much, pipediff explain's default) or max");
  }
  if (explain_running_) {
    const WorkerProgress p = worker_->progress();
    ImGui::ProgressBar(p.total ? float(p.done) / float(p.total) : 0.0f, {-1, 0}, p.what.c_str());
    return;
  }
  if (!explain_ || !explain_->result) return;
  const ExplainResult& r = *explain_->result;
  if (ImGui::Selectable("live view", explain_step_ == 0)) show_step(0);
  draw_explain_table(r);
  ImGui::TextWrapped(
      "share: the rule's order-free share of the %s (Shapley value); pixels, abs, max: what its "
      "step (#, in explain's order) changed, on top of the steps before it (hover a rule: its "
      "effect alone). Negative brings A closer to B.",
      std::string(measure_meaning(explain_measure_)).c_str());
  ImGui::Text("%s", r.telescopes ? "the steps telescope" : "the steps do not telescope");
  ImGui::TextWrapped("notes view: B on the notes' rules where it can: %zu pixels differ",
                     r.notes_view.result.pixels_differing);
}

// explain's rules ranked by their share under the chosen measure, between the baseline and the
// final comparison; each column as wide as its longest text, figures aligned on their last digit.
void ViewApp::draw_explain_table(const ExplainResult& r) {
  const std::vector<ExplainRow> ranked = explain_rows(r, explain_measure_);
  std::vector<ExplainCells> rows = {explain_headings(explain_measure_),
                                    comparison_cells("start", notes_against_gl, r.start)};
  std::vector<int> steps = {0, start_step};  // what choosing each row shows (the headings: none)
  for (const ExplainRow& rule : ranked) {
    rows.push_back(explain_cells(rule));
    steps.push_back(rule.step);
  }
  rows.push_back(comparison_cells("final", "gl", r.final_result));
  steps.push_back(0);
  const auto widths = explain_column_widths(rows, drawn_width, widget_style(ImGui::GetFont()));
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("explain", int(explain_column_count), flags)) return;
  for (std::size_t c = 0; c < explain_column_count; ++c) {
    const float inner = widths[c] - 2 * ImGui::GetStyle().CellPadding.x;
    ImGui::TableSetupColumn(rows[0][c].c_str(), ImGuiTableColumnFlags_WidthFixed, inner);
  }
  ImGui::TableHeadersRow();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const bool last = k + 1 == rows.size();
    ImGui::TableNextRow();
    for (std::size_t c = 0; c < explain_column_count; ++c) {
      ImGui::TableNextColumn();
      const std::string& cell = rows[k][c];
      if (c == 0 && !last) {  // the row chooses what the pictures show
        const std::string id = cell + "##" + std::to_string(k);
        if (ImGui::Selectable(id.c_str(), explain_step_ == steps[k],
                              ImGuiSelectableFlags_SpanAllColumns)) {
          show_step(steps[k]);
        }
        const std::size_t rule = k - 2;  // rows after the start's are the ranked rules
        if (ImGui::IsItemHovered() && k >= 2 && rule < ranked.size()) {
          ImGui::SetTooltip("%s", alone_text(ranked[rule], explain_measure_).c_str());
        }
        continue;
      }
      if (c >= 2) {
        ImGui::SetCursorPosX(ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x -
                             drawn_width(cell));
      }
      ImGui::TextUnformatted(cell.c_str());
    }
  }
  for (const ExplainStep& step : r.steps) {
    if (!step.skipped) continue;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s skipped: %s", step.setting.c_str(), step.skip_reason.c_str());
  }
  ImGui::EndTable();
}

void ViewApp::draw_save() {
  char folder[512];
  std::snprintf(folder, sizeof folder, "%s", save_folder_.c_str());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##folder", folder, sizeof folder)) save_folder_ = folder;
  ImGui::TextDisabled("the folder for what is saved");
  auto guarded = [&](auto&& save) {
    try {
      std::filesystem::create_directories(save_folder_);
      message_ = save();
    } catch (const std::exception& e) {
      message_ = e.what();
    }
  };
  if (ImGui::Button("save scene + diff folder")) {
    guarded([&] { return save_diff(save_folder_ + "/diff"); });
  }
  ImGui::SameLine();
  if (ImGui::Button("screenshot (P)")) on_key(GLFW_KEY_P, true, 0);
  section("the command that draws this view again");
  std::string command = diff_command(save_folder_ + "/diff.json", save_folder_ + "/diff");
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(command.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("copy")) ImGui::SetClipboardText(command.c_str());
  ImGui::TextDisabled("(the scene file is written by \"save scene + diff folder\")");
  if (!message_.empty()) {
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(message_.c_str());
    ImGui::PopTextWrapPos();
  }
}

void ViewApp::draw_status_bar() {
  ImGui::SetNextWindowPos({0, float(window_size_.y) - status_bar_height});
  ImGui::SetNextWindowSize({float(window_size_.x), status_bar_height});
  ImGui::Begin(
      "status", nullptr,
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const WorkerProgress p = worker_->progress();
  if (p.busy) {
    static const char spinner[] = "|/-\\";
    ImGui::Text("%c %s (%d of %d, %.1f s)", spinner[int(glfwGetTime() * 8) % 4], p.what.c_str(),
                p.done + 1, std::max(1, p.total), p.seconds);
  } else {
    ImGui::TextDisabled("ready");
  }
  ImGui::SameLine(380);
  // The last message (a save, a refusal, what predict asks) where it is seen, else the hints.
  if (!message_.empty()) {
    ImGui::TextColored({1, 0.8f, 0.3f, 1}, "%s", message_.c_str());
  } else {
    ImGui::TextDisabled("frames %d drawn, %d dropped as stale   %s", worker_->frames_drawn(),
                        worker_->frames_dropped(),
                        "drag: orbit  right-drag: pan  wheel: zoom  ctrl-wheel: dolly  "
                        "S A B D M K W: views");
  }
  ImGui::End();
}

std::string ViewApp::figures_json() const {
  const ShownView view = shown();
  if (!view.a) return "{}\n";
  const CompareResult& r = *view.figures;
  nlohmann::json titles;
  static const char* contents[] = {"a", "b", "difference", "causes", "wipe"};
  for (const PanelContent c : {PanelContent::a, PanelContent::b, PanelContent::difference,
                               PanelContent::causes, PanelContent::wipe}) {
    titles[contents[int(c)]] = panel_title(c, view);
  }
  nlohmann::json j = {
      {"shown", view.name},
      {"max_abs", r.max_abs_overall},
      {"mean_abs", r.mean_abs},
      {"rmse", r.rmse},
      {"pixels_differing", r.pixels_differing},
      {"pass", r.pass},
      {"a", {{"pipeline", sides_[0].pipeline}, {"rules", describe_rules(view.a_rules)}}},
      {"b", {{"pipeline", sides_[1].pipeline}, {"rules", describe_rules(view.b_rules)}}},
      {"titles", titles},
      {"message", message_},
      {"size", {width_, height_}},
      {"view", view_mode_names[int(mode_)]},
      {"camera",
       {{"position", vec_json(camera_.camera().position)},
        {"target", vec_json(camera_.target())}}}};
  if (r.causes) {
    j["causes"] = {{"coverage", r.causes->coverage},
                   {"visibility", r.causes->visibility},
                   {"shading", r.causes->shading}};
  }
  return j.dump(2) + "\n";
}

}  // namespace pipediff
