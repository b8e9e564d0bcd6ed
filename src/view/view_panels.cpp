// The Dear ImGui panels: the live figures, the controls (pipelines, shading, every rule with the
// values a pipeline cannot follow shown disabled and why), the pixel inspector with the CPU
// side's trace, explain's steps, saving, and the status bar. Also the inspector's and the
// figures' JSON for --script, built from the same values the panels show.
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
#include "pipeline/primitive_ids.h"
#include "registry/registry.h"
#include "view/view_app.h"

namespace pipediff {
namespace {

constexpr const char* cause_names[] = {"same", "coverage", "visibility", "shading"};
constexpr const char* side_names[] = {"A", "B"};

ImVec4 cause_ink(Cause cause) {
  const Rgba8 c = cause_colour(cause);
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
}

std::string vec3_text(glm::vec3 v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4g %.4g %.4g", v.x, v.y, v.z);
  return text;
}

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

// A heading between groups of controls.
void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextDisabled("%s", title);
  ImGui::Separator();
}

nlohmann::json rgba_json(Rgba8 c) { return {c.r, c.g, c.b, c.a}; }
nlohmann::json vec_json(glm::vec3 v) { return {v.x, v.y, v.z}; }

nlohmann::json trace_json(const PixelTrace& t) {
  static const char* kinds[] = {"none", "triangle", "edge", "line", "point"};
  nlohmann::json lights = nlohmann::json::array();
  for (const TracedLight& l : t.lights) {
    lights.push_back({{"light", l.light},
                      {"distance", l.distance},
                      {"falloff", l.falloff},
                      {"incidence", l.incidence},
                      {"specular_factor", l.specular_factor},
                      {"diffuse", vec_json(l.diffuse)},
                      {"specular", vec_json(l.specular)}});
  }
  nlohmann::json history = nlohmann::json::array();
  for (const TracedFragment& f : t.history) {
    history.push_back(
        {{"primitive", f.primitive}, {"depth", f.depth}, {"passed", f.passed_depth_test}});
  }
  const TracedAttributes& a = t.attributes;
  return {{"kind", kinds[int(t.kind)]},
          {"primitive", t.primitive},
          {"barycentric", vec_json(t.barycentric)},
          {"sample", {t.sample.x, t.sample.y}},
          {"attributes",
           {{"inverse_depth", a.inverse_depth},
            {"world", vec_json(a.world)},
            {"normal", vec_json(a.normal)},
            {"uv", {a.uv.x, a.uv.y}},
            {"base", vec_json(a.base)},
            {"diffuse_light", vec_json(a.diffuse_light)},
            {"specular_light", vec_json(a.specular_light)},
            {"one_over_w", a.one_over_w}}},
          {"material", t.material},
          {"lit_per_pixel", t.lit_per_pixel},
          {"lights", lights},
          {"ambient", t.ambient},
          {"diffuse_light", vec_json(t.diffuse_light)},
          {"specular_light", vec_json(t.specular_light)},
          {"colour", vec_json(t.colour)},
          {"rgba", rgba_json(t.rgba)},
          {"depth", t.depth},
          {"rules", t.rules},
          {"history", history}};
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

void ViewApp::show_step(int step) {
  explain_step_ = step;
  const bool live = step == 0 || !explain_ || !explain_->result;
  if (live) {
    explain_step_ = 0;
    if (!frame_) return;
    texture_a_.upload(frame_->a.width, frame_->a.height, frame_->a.colour.data());
    texture_b_.upload(frame_->b.width, frame_->b.height, frame_->b.colour.data());
    texture_difference_.upload(frame_->error_map);
    texture_causes_.upload(frame_->cause_map);
    return;
  }
  const ExplainResult& r = *explain_->result;
  const ExplainStep& s = r.steps[step - 1];
  texture_a_.upload(s.a_frame.width, s.a_frame.height, s.a_frame.colour.data());
  texture_b_.upload(r.b_frame.width, r.b_frame.height, r.b_frame.colour.data());
  texture_difference_.upload(error_map(s.after));
  texture_causes_.upload(cause_map_picture(s.after));
}

void ViewApp::draw_side_panel() {
  const float x = float(window_size_.x) - side_panel_width;
  ImGui::SetNextWindowPos({x, 0});
  ImGui::SetNextWindowSize({side_panel_width, float(window_size_.y) - status_bar_height});
  ImGui::Begin("pipediff-view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  draw_figures();
  if (ImGui::BeginTabBar("tabs")) {
    if (ImGui::BeginTabItem("Inspector")) {
      draw_inspector();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Controls")) {
      draw_controls();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Explain")) {
      draw_explain();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Save")) {
      draw_save();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Keys")) {
      ImGui::TextUnformatted(view_keys_text);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void ViewApp::draw_figures() {
  for (int s = 0; s < 2; ++s) {
    ImGui::Text("%s: %s%s", side_names[s], sides_[s].pipeline.c_str(),
                find_pipeline(sides_[s].pipeline).gl_context
                    ? (" (" + sides_[s].context + ")").c_str()
                    : "");
    ImGui::SameLine(170);
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("rules %s", rule_spec(sides_[s].rules).c_str());
    ImGui::PopTextWrapPos();
  }
  if (!side_error_.empty()) ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s", side_error_.c_str());
  if (!frame_) return;
  const bool step = explain_step_ > 0;
  const CompareResult& r =
      step ? explain_->result->steps[explain_step_ - 1].after : frame_->figures;
  if (step) {
    ImGui::TextColored({1, 0.8f, 0.3f, 1}, "explain step %d: %s (A) against B", explain_step_,
                       explain_->result->steps[explain_step_ - 1].setting.c_str());
  }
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
    ImGui::SetNextItemWidth(160);
    if (ImGui::BeginCombo(side_names[s], sides_[s].pipeline.c_str())) {
      for (const PipelineCapabilities* p : all) {
        const std::string name(p->pipeline);
        if (ImGui::Selectable(name.c_str(), name == sides_[s].pipeline)) set_pipeline(s, name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(p->description).c_str());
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
  if (ImGui::BeginTable("rules", 3, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("rule");
    ImGui::TableSetupColumn("A");
    ImGui::TableSetupColumn("B");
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
        ImGui::SetNextItemWidth(-1);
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
      ImGui::TextDisabled("%s keeps %s", side_names[s], kept.c_str());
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

void ViewApp::draw_inspector() {
  if (!inspected_ || !frame_) {
    ImGui::TextWrapped("Hover a pixel to inspect it; click to pin it; the arrow keys move it.");
    if (frame_ && ImGui::Button("the pixel that differs most (G)")) on_key(GLFW_KEY_G, true, 0);
    return;
  }
  const Frame* frames[2] = {shown_a(), explain_step_ > 0 ? &explain_->result->b_frame : &frame_->b};
  const CompareResult& r =
      explain_step_ > 0 ? explain_->result->steps[explain_step_ - 1].after : frame_->figures;
  const int x = inspected_->x, y = inspected_->y;
  if (x >= frames[0]->width || y >= frames[0]->height) return;  // a new size is on its way
  const std::size_t i = frames[0]->index(x, y);
  ImGui::Text("pixel (%d, %d)%s", x, y, pinned_ ? "  pinned (Esc lets go)" : "");
  const Rgba8 ca = frames[0]->colour[i], cb = frames[1]->colour[i];
  if (ImGui::BeginTable("pixel", 4, ImGuiTableFlags_Borders)) {
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("A");
    ImGui::TableSetupColumn("B");
    ImGui::TableSetupColumn("|A-B|");
    ImGui::TableHeadersRow();
    const char* channels[] = {"r", "g", "b", "a"};
    const int va[] = {ca.r, ca.g, ca.b, ca.a}, vb[] = {cb.r, cb.g, cb.b, cb.a};
    for (int c = 0; c < 4; ++c) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(channels[c]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", va[c]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", vb[c]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", std::abs(va[c] - vb[c]));
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("depth");
    for (int s = 0; s < 2; ++s) {
      ImGui::TableNextColumn();
      ImGui::Text("%.7g", frames[s]->depth[i]);
    }
    ImGui::EndTable();
  }
  const Cause cause = r.cause_map.empty() ? Cause::none : r.cause_map[i];
  ImGui::TextColored(cause_ink(cause), "cause: %s", cause_names[int(cause)]);
  for (int s = 0; s < 2; ++s) {
    const std::uint32_t id = frames[s]->primitive[i];
    const auto origin = describe_primitive(scene_, id);
    ImGui::TextWrapped(
        "%s: %s", side_names[s],
        origin
            ? ("primitive " + std::to_string(id) + ": " + primitive_label(scene_, *origin)).c_str()
            : "background");
  }
  section("trace (CPU side)");
  if (!trace_ || trace_->x != x || trace_->y != y) {
    ImGui::TextDisabled(sides_[0].pipeline == "cpu-raster" || sides_[1].pipeline == "cpu-raster"
                            ? "tracing..."
                            : "only cpu-raster can trace a pixel: choose it for A or B");
    return;
  }
  if (!trace_->error.empty()) {
    ImGui::TextWrapped("%s", trace_->error.c_str());
    return;
  }
  if (!trace_->trace) return;
  const PixelTrace& t = *trace_->trace;
  static const char* kinds[] = {"background", "triangle", "triangle edge", "line", "point"};
  ImGui::Text("%s %s", kinds[int(t.kind)],
              t.primitive == Frame::no_primitive ? "" : std::to_string(t.primitive).c_str());
  if (t.kind == PixelTrace::Kind::none) return;
  ImGui::Text("sample (%.3f, %.3f)", t.sample.x, t.sample.y);
  if (t.kind == PixelTrace::Kind::triangle || t.kind == PixelTrace::Kind::edge) {
    ImGui::Text("barycentric %s", vec3_text(t.barycentric).c_str());
  }
  const TracedAttributes& a = t.attributes;
  ImGui::Text("1/|z| or z %.7g   1/w %.5g", a.inverse_depth, a.one_over_w);
  // Phong lights the point where the rules light: GL's eye coordinates under transform=matrix.
  const bool eye = t.lit_per_pixel &&
                   std::find(t.rules.begin(), t.rules.end(), "transform=matrix") != t.rules.end();
  ImGui::Text("%s %s", eye ? "eye point" : "world", vec3_text(a.world).c_str());
  ImGui::Text("normal %s", vec3_text(a.normal).c_str());
  ImGui::Text("uv %.4g %.4g   base %s", a.uv.x, a.uv.y, vec3_text(a.base).c_str());
  ImGui::Text("material %s%s", t.material.c_str(), t.textured ? ", textured" : "");
  if (t.textured) ImGui::Text("texel %s", vec3_text(t.texel).c_str());
  ImGui::Text("%s", t.lit_per_pixel ? "lit here (Phong):" : "lit at the vertices, interpolated:");
  for (const TracedLight& l : t.lights) {
    ImGui::Bullet();
    ImGui::TextWrapped("light %d: d %.4g, falloff %.4g, N.L %.4g, specular %.4g", l.light,
                       l.distance, l.falloff, l.incidence, l.specular_factor);
  }
  ImGui::Text("ambient %.3g (%s)", t.ambient, t.ambient_rule == Ambient::floor ? "floor" : "add");
  ImGui::Text("diffuse light %s", vec3_text(t.diffuse_light).c_str());
  ImGui::Text("specular light %s", vec3_text(t.specular_light).c_str());
  ImGui::Text("colour %s -> %d %d %d", vec3_text(t.colour).c_str(), t.rgba.r, t.rgba.g, t.rgba.b);
  ImGui::TextWrapped("rules: %s",
                     [&] {
                       std::string all;
                       for (const std::string& rule : t.rules)
                         all += (all.empty() ? "" : ", ") + rule;
                       return all;
                     }()
                         .c_str());
  ImGui::Text("history (%zu fragments):", t.history.size());
  for (const TracedFragment& f : t.history) {
    ImGui::BulletText("primitive %u, depth %.7g, %s", f.primitive, f.depth,
                      f.passed_depth_test ? "passed" : "failed the depth test");
  }
}

void ViewApp::draw_explain() {
  ImGui::TextWrapped(
      "A from the notes' rules to GL's, one rule at a time, against B with GL's rules, in this "
      "view (as pipediff explain).");
  ImGui::BeginDisabled(explain_running_);
  if (ImGui::Button("explain this view (E)")) request_explain();
  ImGui::EndDisabled();
  if (explain_running_) {
    const WorkerProgress p = worker_->progress();
    ImGui::ProgressBar(p.total ? float(p.done) / float(p.total) : 0.0f, {-1, 0}, p.what.c_str());
    return;
  }
  if (!explain_ || !explain_->result) return;
  const ExplainResult& r = *explain_->result;
  if (ImGui::Selectable("live view", explain_step_ == 0)) show_step(0);
  if (ImGui::BeginTable("steps", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("step");
    ImGui::TableSetupColumn("changed");
    ImGui::TableSetupColumn("differing");
    ImGui::TableSetupColumn("alone");
    ImGui::TableHeadersRow();
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("start: notes");
    ImGui::TableNextColumn();
    ImGui::TableNextColumn();
    ImGui::Text("%zu", r.start.pixels_differing);
    ImGui::TableNextColumn();
    for (int k = 0; k < int(r.steps.size()); ++k) {
      const ExplainStep& s = r.steps[k];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (s.skipped) {
        ImGui::TextDisabled("%s", s.setting.c_str());
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", s.skip_reason.c_str());
        ImGui::TableNextColumn();
        ImGui::TableNextColumn();
        continue;
      }
      if (ImGui::Selectable(s.setting.c_str(), explain_step_ == k + 1,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        show_step(k + 1);
      }
      ImGui::TableNextColumn();
      ImGui::Text("%zu", s.change.pixels_differing);
      ImGui::TableNextColumn();
      ImGui::Text("%zu (%+lld)", s.after.pixels_differing, s.change_in.pixels);
      ImGui::TableNextColumn();
      for (const ExplainSolo& solo : r.solo) {
        if (solo.rule == s.rule) ImGui::Text("%+lld", solo.change_in.pixels);
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("final %zu: %s", r.final_result.pixels_differing,
              r.telescopes ? "the steps telescope" : "the steps do not telescope");
  ImGui::TextWrapped("notes view: B on the notes' rules where it can: %zu pixels differ",
                     r.notes_view.result.pixels_differing);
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
  ImGui::TextDisabled("frames %d drawn, %d dropped as stale   %s", worker_->frames_drawn(),
                      worker_->frames_dropped(),
                      "drag: orbit  right-drag: pan  wheel: zoom  ctrl-wheel: dolly  "
                      "S A B D M K W: views");
  ImGui::End();
}

std::string ViewApp::inspector_json() const {
  if (!inspected_ || !frame_) return "{}\n";
  const int x = inspected_->x, y = inspected_->y;
  const Frame* frames[2] = {&frame_->a, &frame_->b};
  const std::size_t i = frame_->a.index(x, y);
  nlohmann::json sides = nlohmann::json::array();
  for (int s = 0; s < 2; ++s) {
    const std::uint32_t id = frames[s]->primitive[i];
    const auto origin = describe_primitive(scene_, id);
    sides.push_back(
        {{"pipeline", sides_[s].pipeline},
         {"rgba", rgba_json(frames[s]->colour[i])},
         {"depth", frames[s]->depth[i]},
         {"primitive", id == Frame::no_primitive ? nlohmann::json(nullptr) : nlohmann::json(id)},
         {"primitive_label", origin ? primitive_label(scene_, *origin) : "background"}});
  }
  const Rgba8 ca = frame_->a.colour[i], cb = frame_->b.colour[i];
  const Cause cause =
      frame_->figures.cause_map.empty() ? Cause::none : frame_->figures.cause_map[i];
  nlohmann::json j = {{"x", x},
                      {"y", y},
                      {"pinned", pinned_},
                      {"a", sides[0]},
                      {"b", sides[1]},
                      {"difference",
                       {std::abs(ca.r - cb.r), std::abs(ca.g - cb.g), std::abs(ca.b - cb.b),
                        std::abs(ca.a - cb.a)}},
                      {"cause", cause_names[int(cause)]}};
  if (trace_ && trace_->x == x && trace_->y == y && trace_->trace) {
    j["trace"] = trace_json(*trace_->trace);
  }
  return j.dump(2) + "\n";
}

std::string ViewApp::figures_json() const {
  if (!frame_) return "{}\n";
  const bool step = explain_step_ > 0;
  const CompareResult& r =
      step ? explain_->result->steps[explain_step_ - 1].after : frame_->figures;
  nlohmann::json j = {
      {"shown", step ? "explain step " + std::to_string(explain_step_) + ": " +
                           explain_->result->steps[explain_step_ - 1].setting
                     : std::string("live")},
      {"max_abs", r.max_abs_overall},
      {"mean_abs", r.mean_abs},
      {"rmse", r.rmse},
      {"pixels_differing", r.pixels_differing},
      {"pass", r.pass},
      {"a", {{"pipeline", sides_[0].pipeline}, {"rules", describe_rules(sides_[0].rules)}}},
      {"b", {{"pipeline", sides_[1].pipeline}, {"rules", describe_rules(sides_[1].rules)}}},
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
