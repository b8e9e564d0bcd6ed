#include "session/lesson.h"

#include <array>

#include "base/error.h"
#include "registry/registry.h"
#include "scene/camera.h"

namespace pipediff {
namespace {

// Each rule's scene, in the rule table's order. The numbers in look_for are checked by the
// lesson tests on these scenes.
// clang-format off
constexpr std::array<LessonScene, rule_count> lesson_scenes = {{
    {RuleId::coverage, "lesson-triangles", "", "", false, "", "",
     "the triangles' edges: rakes fill a pixel the edge passes through, GL only a pixel whose "
     "centre is inside"},
    {RuleId::interpolation, "lesson-floor", "", "", false, "", "",
     "the checkerboard: affine interpolation bends its squares where the floor recedes"},
    {RuleId::near_plane, "lesson-floor", "", "", false, "", "",
     "the bottom rows: the strip of floor that runs behind the camera is culled whole under the "
     "notes and clipped at the near plane by GL"},
    {RuleId::depth, "cornell", "64x64", "", false, "", "",
     "where two surfaces meet: 1/|z| and a 24-bit window z round a near tie differently"},
    {RuleId::faces, "lesson-triangles", "", "", false, "cull-back", "",
     "the green triangle, which faces away: culling back faces removes it"},
    {RuleId::specular, "lesson-triangles", "", "phong", false, "", "",
     "the glossy blue triangle's highlight: the half vector spreads it wider than the reflected ray"},
    {RuleId::falloff, "lesson-triangles", "", "", false, "", "",
     "every lit pixel: S / (4 pi d^2) and 1 / (1 + 4 pi d^2 / S) part near the light"},
    {RuleId::ambient, "lesson-triangles", "", "", false, "", "",
     "every lit pixel: an added term brightens each by the ambient level, a floor lifts only "
     "those darker than it; a face no light reaches is the same under both (max(0, a) = 0 + a)"},
    {RuleId::colour_out, "lesson-triangles", "", "", false, "", "",
     "the lit side: GL clamps each vertex's colour to 1 before interpolating, so a triangle "
     "with a vertex lit past 1 darkens toward it; elsewhere rounding and truncating part by one "
     "step"},
    {RuleId::texture, "lesson-floor", "", "", false, "gl-bilinear", "",
     "the checkerboard's squares: bilinear blends the four texels around each lookup (gl-nearest "
     "differs from the notes' nearest only on texel edges)"},
    {RuleId::lines, "lesson-triangles", "", "", true, "", "",
     "the edges drawn as lines: the notes' DDA and GL's diamond rule light different pixels"},
    {RuleId::flat, "lesson-triangles", "", "flat", false, "", "",
     "each face's one colour: lit at its centroid, or at its last vertex as GL_FLAT"},
    {RuleId::transform, "cornell", "64x64", "", false, "", "",
     "a pixel on an edge: the two ways to project round a vertex differently in the last bit"},
    {RuleId::intersect, "lesson-triangles", "", "", false, "", "cpu-ray",
     "a pixel on an edge: the two ray/triangle tests round a hit at an edge differently"},
}};
// clang-format on

constexpr bool lesson_scenes_in_rule_order() {
  for (std::size_t i = 0; i < lesson_scenes.size(); ++i) {
    if (std::size_t(lesson_scenes[i].rule) != i) return false;
  }
  return true;
}
static_assert(lesson_scenes_in_rule_order(), "lesson_scenes must follow RuleId's order");

const RuleDescriptor& rule_named(std::string_view name) {
  std::string names;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (rule.name == name) return rule;
    names += (names.empty() ? "" : ", ") + std::string(rule.name);
  }
  throw InputError("lesson: '" + std::string(name) + "' is not a rule; the rules are " + names);
}

int value_named(const RuleDescriptor& rule, std::string_view label) {
  std::string labels;
  for (int v = 0; v < rule.value_count; ++v) {
    if (rule.labels[v] == label) return v;
    labels += (labels.empty() ? "" : ", ") + std::string(rule.labels[v]);
  }
  throw InputError("lesson: '" + std::string(label) + "' is not a value of " +
                   std::string(rule.name) + "; its values are " + labels);
}

bool follows_both(const PipelineCapabilities& pipeline, const LessonPlan& plan) {
  return pipeline.rules.follows(plan.rule->id, plan.from) &&
         pipeline.rules.follows(plan.rule->id, plan.to);
}

bool any_material(const Scene& scene, bool (*has)(const Material&)) {
  for (const Material& material : scene.materials) {
    if (has(material)) return true;
  }
  return false;
}

// Whether some vertex lies behind the camera, where the notes cull and GL clips.
bool vertex_behind_camera(const Scene& scene) {
  for (const Instance& instance : scene.instances) {
    for (const glm::vec3& p : scene.meshes[instance.mesh].positions) {
      const glm::vec3 world(instance.model_to_world * glm::vec4(p, 1.0f));
      if (behind_camera(world_to_camera(scene.camera, world))) return true;
    }
  }
  return false;
}

bool has_lines_or_points(const Scene& scene) {
  for (const Mesh& mesh : scene.meshes) {
    if (!mesh.lines.empty() || !mesh.points.empty()) return true;
  }
  return false;
}

}  // namespace

const LessonScene& lesson_scene(RuleId rule) { return lesson_scenes[std::size_t(rule)]; }

LessonPlan plan_lesson(std::string_view rule_text, RenderOptions options) {
  LessonPlan plan;
  const std::size_t equals = rule_text.find('=');
  plan.rule = &rule_named(rule_text.substr(0, equals));
  const LessonScene& own = lesson_scene(plan.rule->id);
  plan.from = plan.rule->notes_value;
  if (equals != std::string_view::npos) {
    plan.to = value_named(*plan.rule, rule_text.substr(equals + 1));
  } else if (!own.flip_to.empty()) {
    plan.to = value_named(*plan.rule, own.flip_to);
  } else {
    plan.to = plan.rule->gl_value;
  }
  if (plan.to == plan.from) {
    throw InputError("lesson: " + plan.rule->setting(plan.to) +
                     " is the notes' own value; name another (" + std::string(plan.rule->name) +
                     "=VALUE)");
  }

  plan.own_scene = options.scene.empty();
  if (plan.own_scene) {
    options.scene = own.scene;
    if (options.size.empty()) options.size = own.size;
    if (options.shading.empty()) options.shading = own.shading;
    options.wireframe = options.wireframe || own.wireframe;
  }
  if (options.pipeline.empty()) options.pipeline = own.pipeline;
  if (options.pipeline.empty()) {
    for (const PipelineCapabilities* pipeline : pipelines()) {
      if (follows_both(*pipeline, plan)) {
        options.pipeline = pipeline->pipeline;
        break;
      }
    }
  }
  const PipelineCapabilities& pipeline = find_pipeline(options.pipeline);
  if (!follows_both(pipeline, plan)) {
    throw InputError("lesson: " + options.pipeline + " cannot draw both " +
                     plan.rule->setting(plan.from) + " and " + plan.rule->setting(plan.to) +
                     "; leave --pipeline out for one that can");
  }
  options.rules = "notes";
  plan.notes = options;
  options.rules = "notes," + plan.rule->setting(plan.to);
  plan.flipped = options;
  return plan;
}

LessonResult run_lesson(const LessonPlan& plan, const Scene& scene) {
  LessonResult result;
  result.notes_side = prepare_side(plan.notes, scene);
  result.flipped_side = prepare_side(plan.flipped, scene);
  const PreparedSide& notes = result.notes_side;
  Renderers renderers;  // one renderer draws both: the same pipeline
  result.notes_frame = render_side(renderers, notes, scene, plan.notes.verbose);
  result.flipped_frame = render_side(renderers, result.flipped_side, scene, plan.notes.verbose);
  result.change = compare(result.notes_frame, result.flipped_frame, ComparePolicy{});
  if (result.change.pixels_differing == 0) {
    result.why_unchanged =
        reasons_rule_cannot_act(*plan.rule, scene, notes.request, plan.notes.pipeline);
    if (result.why_unchanged.empty()) {
      result.why_unchanged.push_back(
          "nothing in the scene rules it out: its two values give the same bytes on every pixel "
          "of this view");
    }
    const LessonScene& own = lesson_scene(plan.rule->id);
    if (!plan.own_scene || plan.notes.scene != own.scene) {
      result.why_unchanged.push_back("it does on the built-in scene " + std::string(own.scene) +
                                     ": pipediff lesson " + std::string(plan.rule->name) +
                                     " --out DIR");
    }
  }
  return result;
}

std::vector<std::string> reasons_rule_cannot_act(const RuleDescriptor& rule, const Scene& scene,
                                                 const RenderRequest& request,
                                                 std::string_view pipeline) {
  std::vector<std::string> why;
  const bool textured =
      any_material(scene, [](const Material& m) { return m.diffuse_texture >= 0; });
  const bool lines = request.wireframe || has_lines_or_points(scene);
  const std::string shading(shading_name(request.shading));
  switch (rule.id) {
    case RuleId::interpolation:
      if (request.shading == Shading::flat && !textured)
        why.push_back("the view is shaded flat and has no texture: nothing varies across a face");
      break;
    case RuleId::near_plane:
      if (!vertex_behind_camera(scene))
        why.push_back("no vertex lies behind the camera, so there is nothing to cull or clip");
      break;
    case RuleId::specular:
      if (!any_material(scene, [](const Material& m) {
            return m.specular.x > 0.0f || m.specular.y > 0.0f || m.specular.z > 0.0f;
          }))
        why.push_back("no material has a specular colour (MTL Ks), so there is no highlight");
      break;
    case RuleId::texture:
      if (!textured) why.push_back("no material has a texture (MTL map_Kd)");
      break;
    case RuleId::lines:
      if (!lines)
        why.push_back(
            "nothing is drawn as a line or a point: no OBJ l or p elements, and "
            "--wireframe is off");
      break;
    case RuleId::flat:
      if (request.shading != Shading::flat)
        why.push_back("the view is shaded " + shading +
                      ", and this rule acts only under flat shading (--shading flat)");
      break;
    case RuleId::intersect:
      if (pipeline != "cpu-ray")
        why.push_back(std::string(pipeline) +
                      " rasterises: only cpu-ray casts rays (--pipeline cpu-ray)");
      break;
    case RuleId::ambient:
      if (scene.settings.ambient == 0.0f) why.push_back("the scene's ambient level is 0");
      break;
    default: break;
  }
  const bool lit = rule.stage == RuleStage::shading && rule.id != RuleId::texture;
  if (lit && scene.lights.empty()) why.push_back("the scene has no lights");
  return why;
}

}  // namespace pipediff
