// pipediff lesson (session/lesson.h): for every rule, its lesson on the rule's own scene changes
// pixels, and exactly the pixels that two renders made here (the notes' rules, and the notes'
// with that one rule at the lesson's value) differ on, counted byte by byte; on scenes that lack
// what a rule acts on, the lesson says why.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/error.h"
#include "registry/registry.h"
#include "render_once.h"
#include "scene/scene_file.h"
#include "session/lesson.h"
#include "session/render_options.h"

using namespace pipediff;

namespace {

// The request as the plan's options describe it, made here from the scene file's settings.
RenderRequest request_for(const Scene& scene, const RenderOptions& options,
                          const PipelineRules& rules) {
  RenderRequest request = request_from_scene(scene);
  if (!options.size.empty()) {
    request.width = std::stoi(options.size);
    request.height = std::stoi(options.size.substr(options.size.find('x') + 1));
  }
  if (options.shading == "flat") request.shading = Shading::flat;
  if (options.shading == "gouraud") request.shading = Shading::gouraud;
  if (options.shading == "phong") request.shading = Shading::phong;
  request.wireframe = options.wireframe;
  request.rules = rules;
  return test::fitted(request, find_pipeline(options.pipeline));
}

std::size_t pixels_that_differ(const Frame& a, const Frame& b) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    count += a.colour[i].r != b.colour[i].r || a.colour[i].g != b.colour[i].g ||
             a.colour[i].b != b.colour[i].b;
  }
  return count;
}

class EveryRule : public ::testing::TestWithParam<RuleId> {};

}  // namespace

TEST_P(EveryRule, ItsLessonChangesThePixelsTwoRendersDifferOn) {
  const RuleDescriptor& rule = describe(GetParam());
  const LessonPlan plan = plan_lesson(rule.name, RenderOptions{.pipeline = ""});
  ASSERT_TRUE(plan.own_scene);
  EXPECT_EQ(plan.notes.scene, lesson_scene(rule.id).scene);
  EXPECT_NE(plan.from, plan.to);
  EXPECT_EQ(plan.notes.pipeline, plan.flipped.pipeline) << "one pipeline against itself";
  const Scene scene = load_scene(plan.notes.scene);
  const LessonResult lesson = run_lesson(plan, scene);

  PipelineRules flipped = notes_rules();
  rule.set(flipped, plan.to);
  const Frame notes = test::render_once(create_renderer(plan.notes.pipeline), scene,
                                        request_for(scene, plan.notes, notes_rules()));
  const Frame other = test::render_once(create_renderer(plan.notes.pipeline), scene,
                                        request_for(scene, plan.notes, flipped));
  const std::size_t differ = pixels_that_differ(notes, other);
  EXPECT_GT(differ, 0u) << rule.name << ": a lesson scene must show its rule";
  EXPECT_EQ(lesson.change.pixels_differing, differ) << rule.name;
  EXPECT_TRUE(lesson.why_unchanged.empty());
}

// Every rule in the table, so that a new rule needs its lesson scene.
std::vector<RuleId> every_rule() {
  std::vector<RuleId> rules;
  for (const RuleDescriptor& rule : rule_descriptors()) rules.push_back(rule.id);
  return rules;
}

INSTANTIATE_TEST_SUITE_P(Lesson, EveryRule, ::testing::ValuesIn(every_rule()),
                         [](const auto& info) { return std::string(describe(info.param).name); });

// Where a flip can change nothing, the lesson says why and names the rule's own scene.
TEST(Lesson, SaysWhyAFlipChangesNothing) {
  struct Case {
    const char* rule;
    const char* scene;
    const char* shading;
    const char* reason;  // a phrase the reason holds
  };
  for (const Case& c : {Case{"flat", "cornell", "phong", "only under flat shading"},
                        Case{"texture", "cornell", "", "no material has a texture"},
                        Case{"specular", "cornell", "", "no material has a specular colour"},
                        Case{"lines", "lesson-triangles", "", "nothing is drawn as a line"}}) {
    RenderOptions options{.scene = c.scene, .pipeline = "", .shading = c.shading, .size = "32x32"};
    const LessonPlan plan = plan_lesson(c.rule, options);
    const Scene scene = load_scene(plan.notes.scene);
    const LessonResult lesson = run_lesson(plan, scene);
    EXPECT_EQ(lesson.change.pixels_differing, 0u) << c.rule;
    ASSERT_GE(lesson.why_unchanged.size(), 2u) << c.rule;
    EXPECT_NE(lesson.why_unchanged.front().find(c.reason), std::string::npos)
        << c.rule << ": " << lesson.why_unchanged.front();
    EXPECT_NE(lesson.why_unchanged.back().find(lesson_scene(describe(plan.rule->id).id).scene),
              std::string::npos)
        << lesson.why_unchanged.back();
  }
}

TEST(Lesson, RefusesWhatItCannotDraw) {
  EXPECT_THROW(plan_lesson("fallof", RenderOptions{.pipeline = ""}), InputError);
  EXPECT_THROW(plan_lesson("falloff=quadratic", RenderOptions{.pipeline = ""}), InputError);
  EXPECT_THROW(plan_lesson("falloff=inverse-square", RenderOptions{.pipeline = ""}), InputError);
  // gl-fixed lights as GL does: it cannot draw the notes' reflected-ray specular.
  EXPECT_THROW(plan_lesson("specular", RenderOptions{.pipeline = "gl-fixed"}), InputError);
  EXPECT_EQ(plan_lesson("intersect", RenderOptions{.pipeline = ""}).notes.pipeline, "cpu-ray");
  EXPECT_EQ(plan_lesson("texture", RenderOptions{.pipeline = ""}).flipped.rules,
            "notes,texture=gl-bilinear");
}
