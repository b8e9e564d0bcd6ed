// The pixel inspector: both sides' values at the inspected pixel of the comparison shown (the
// live view or one of explain's), each side's depth in its own pipeline's units, the cause, the
// primitives, and the CPU side's trace drawn with that comparison's rules; and the same values
// as `inspect`'s JSON. While a round of predict is open, B, the cause and the trace are hidden.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "pipeline/primitive_ids.h"
#include "view/view_app.h"
#include "view/view_widgets.h"

namespace pipediff {
namespace {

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

std::string primitive_text(const Scene& scene, std::uint32_t id) {
  const auto origin = describe_primitive(scene, id);
  return origin ? "primitive " + std::to_string(id) + ": " + primitive_label(scene, *origin)
                : "background";
}

}  // namespace

void ViewApp::draw_inspector() {
  if (!inspected_ || !frame_) {
    ImGui::TextWrapped("Hover a pixel to inspect it; click to pin it; the arrow keys move it.");
    if (frame_ && ImGui::Button("the pixel that differs most (G)")) on_key(GLFW_KEY_G, true, 0);
    return;
  }
  const ShownView view = shown();
  const int x = inspected_->x, y = inspected_->y;
  if (x >= view.a->width || y >= view.a->height) return;  // a new size is on its way
  ImGui::Text("pixel (%d, %d)%s", x, y, pinned_ ? "  pinned (Esc lets go)" : "");
  if (view.name != "live") ImGui::TextColored({1, 0.8f, 0.3f, 1}, "%s", view.name.c_str());
  draw_pixel_values(view, view.a->index(x, y));
  if (b_hidden()) {
    ImGui::TextWrapped("B, the cause and the trace are hidden until you reveal (Predict tab).");
    return;
  }
  section("trace (CPU side)");
  draw_trace();
}

// Colour per channel on both sides, then one row of depth per side in its own units.
void ViewApp::draw_pixel_values(const ShownView& view, std::size_t i) {
  const Frame* frames[2] = {view.a, view.b};
  const PipelineRules* rules[2] = {&view.a_rules, &view.b_rules};
  const int sides = b_hidden() ? 1 : 2;
  const Rgba8 ca = frames[0]->colour[i], cb = frames[1]->colour[i];
  if (ImGui::BeginTable("pixel", sides == 2 ? 4 : 2, ImGuiTableFlags_Borders)) {
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("A");
    if (sides == 2) {
      ImGui::TableSetupColumn("B");
      ImGui::TableSetupColumn("|A-B|");
    }
    ImGui::TableHeadersRow();
    const char* channels[] = {"r", "g", "b", "a"};
    const int va[] = {ca.r, ca.g, ca.b, ca.a}, vb[] = {cb.r, cb.g, cb.b, cb.a};
    for (int c = 0; c < 4; ++c) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(channels[c]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", va[c]);
      if (sides == 1) continue;
      ImGui::TableNextColumn();
      ImGui::Text("%d", vb[c]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", std::abs(va[c] - vb[c]));
    }
    ImGui::EndTable();
  }
  // Each pipeline stores depth in its own units: one row a side, never A's 1/|z| beside B's z.
  if (ImGui::BeginTable("depth", 2, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("depth");
    ImGui::TableSetupColumn("as the side stores it (larger is nearer)");
    ImGui::TableHeadersRow();
    for (int s = 0; s < sides; ++s) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(side_letters[s]);
      ImGui::TableNextColumn();
      const bool covered = frames[s]->primitive[i] != Frame::no_primitive;
      ImGui::TextUnformatted(depth_text(rules[s]->depth, frames[s]->depth[i], covered).c_str());
    }
    ImGui::EndTable();
  }
  for (int s = 0; s < sides; ++s) {
    ImGui::TextWrapped("%s: %s", side_letters[s],
                       primitive_text(scene_, frames[s]->primitive[i]).c_str());
  }
  if (sides == 1) return;
  const CompareResult& r = *view.figures;
  const Cause cause = r.cause_map.empty() ? Cause::none : r.cause_map[i];
  ImGui::TextColored(cause_ink(cause), "cause: %s", std::string(cause_name(cause)).c_str());
}

void ViewApp::draw_trace() {
  const int x = inspected_->x, y = inspected_->y;
  if (!trace_ || trace_->x != x || trace_->y != y || trace_->step != explain_step_) {
    ImGui::TextDisabled("%s", traced_side() >= 0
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
  ImGui::TextWrapped("traced with: %s", rule_spec(trace_rules_).c_str());
  static const char* kinds[] = {"background", "triangle", "triangle edge", "line", "point"};
  ImGui::Text("%s %s", kinds[int(t.kind)],
              t.primitive == Frame::no_primitive ? "" : std::to_string(t.primitive).c_str());
  if (t.kind == PixelTrace::Kind::none) return;
  ImGui::Text("sample (%.3f, %.3f)", t.sample.x, t.sample.y);
  if (t.kind == PixelTrace::Kind::triangle || t.kind == PixelTrace::Kind::edge) {
    ImGui::Text("barycentric %s", vec3_text(t.barycentric).c_str());
  }
  const TracedAttributes& a = t.attributes;
  ImGui::Text("%s %.7g   1/w %.5g", depth_units(trace_rules_.depth).c_str(), a.inverse_depth,
              a.one_over_w);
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
  std::string acted;
  for (const std::string& rule : t.rules) acted += (acted.empty() ? "" : ", ") + rule;
  ImGui::TextWrapped("rules that acted: %s", acted.c_str());
  ImGui::Text("history (%zu fragments):", t.history.size());
  for (const TracedFragment& f : t.history) {
    ImGui::BulletText("primitive %u, depth %.7g, %s", f.primitive, f.depth,
                      f.passed_depth_test ? "passed" : "failed the depth test");
  }
}

std::string ViewApp::inspector_json() const {
  if (!inspected_ || !frame_) return "{}\n";
  const ShownView view = shown();
  const int x = inspected_->x, y = inspected_->y;
  const Frame* frames[2] = {view.a, view.b};
  const PipelineRules* rules[2] = {&view.a_rules, &view.b_rules};
  const std::size_t i = view.a->index(x, y);
  nlohmann::json sides = nlohmann::json::array();
  for (int s = 0; s < 2; ++s) {
    const std::uint32_t id = frames[s]->primitive[i];
    const bool covered = id != Frame::no_primitive;
    const float depth = frames[s]->depth[i];
    sides.push_back({{"pipeline", sides_[s].pipeline},
                     {"rules", describe_rules(*rules[s])},
                     {"rgba", rgba_json(frames[s]->colour[i])},
                     {"depth", depth},
                     {"depth_units", depth_units(rules[s]->depth)},
                     {"depth_text", depth_text(rules[s]->depth, depth, covered)},
                     {"primitive", covered ? nlohmann::json(id) : nlohmann::json(nullptr)},
                     {"primitive_label", primitive_text(scene_, id)}});
  }
  const Rgba8 ca = frames[0]->colour[i], cb = frames[1]->colour[i];
  const Cause cause = view.figures->cause_map.empty() ? Cause::none : view.figures->cause_map[i];
  nlohmann::json j = {{"x", x},
                      {"y", y},
                      {"pinned", pinned_},
                      {"shown", view.name},
                      {"a", sides[0]},
                      {"b", sides[1]},
                      {"difference",
                       {std::abs(ca.r - cb.r), std::abs(ca.g - cb.g), std::abs(ca.b - cb.b),
                        std::abs(ca.a - cb.a)}},
                      {"cause", cause_name(cause)}};
  if (trace_ && trace_->x == x && trace_->y == y && trace_->step == explain_step_ &&
      trace_->trace) {
    j["trace"] = trace_json(*trace_->trace);
  }
  if (b_hidden()) {
    // What the window hides, the JSON hides: B, the difference, the cause and the trace.
    for (const char* hidden : {"b", "difference", "cause"}) j[hidden] = "hidden until reveal";
    j.erase("trace");
  }
  if (predict_.rounds() > 0) j["predict"] = predict_.json();
  return j.dump(2) + "\n";
}

}  // namespace pipediff
