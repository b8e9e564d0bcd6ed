// The window's parts that need no window: the orbit camera, the panels' layout, the script's
// reader, the rules as a --rules specification, the view as a scene file, primitive ids, the
// panels' titles and the controls' widths, explain's table, and predict mode's model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"
#include "pipeline/capabilities.h"
#include "pipeline/primitive_ids.h"
#include "pipeline/rules.h"
#include "registry/registry.h"
#include "scene/camera.h"
#include "scene/scene_file.h"
#include "session/view_scene.h"
#include "temp_dir.h"
#include "view/explain_table.h"
#include "view/orbit_camera.h"
#include "view/panel_layout.h"
#include "view/predict.h"
#include "view/script.h"
#include "view/view_labels.h"

namespace pipediff {
namespace {

Camera camera_looking_at(glm::vec3 position, glm::vec3 target) {
  Camera c;
  c.position = position;
  look_at(c, target);
  return c;
}

float distance(const Camera& a, const Camera& b) {
  float d = glm::length(a.position - b.position);
  for (int k = 0; k < 3; ++k) d = std::max(d, glm::length(a.orientation[k] - b.orientation[k]));
  return d;
}

TEST(OrbitCamera, AFullTurnInStepsComesBackAndResetIsExact) {
  const glm::vec3 target{0.3f, 0.2f, -0.1f};
  const Camera start = camera_looking_at({1.0f, 0.8f, 3.0f}, target);
  OrbitCamera camera(start, target);
  for (int i = 0; i < 72; ++i) camera.orbit(glm::radians(5.0f), 0.0f);
  EXPECT_LT(distance(camera.camera(), start), 1e-4f);
  // The distance to the target is kept by every orbit, yaw and pitch alike.
  const float d = glm::length(start.position - target);
  camera.orbit(0.4f, 0.3f);
  EXPECT_NEAR(camera.distance(), d, 1e-4f);
  // Still looking at the target: it projects to the centre (camera space x = y = 0).
  const glm::vec3 t = world_to_camera(camera.camera(), target);
  EXPECT_NEAR(t.x, 0.0f, 1e-5f);
  EXPECT_NEAR(t.y, 0.0f, 1e-5f);
  EXPECT_LT(t.z, 0.0f);
  camera.pan(0.2f, -0.1f);
  camera.dolly(0.5f);
  EXPECT_NEAR(camera.distance(), d * 0.5f, 1e-4f);
  camera.reset();
  EXPECT_EQ(camera.camera().position, start.position);
  EXPECT_EQ(camera.camera().orientation, start.orientation);
  EXPECT_EQ(camera.target(), target);
}

TEST(OrbitCamera, PitchStopsShortOfStraightUp) {
  const Camera start = camera_looking_at({0.0f, 0.0f, 4.0f}, glm::vec3(0.0f));
  OrbitCamera camera(start, glm::vec3(0.0f));
  camera.orbit(0.0f, glm::radians(200.0f));
  const glm::vec3 offset = glm::normalize(camera.camera().position);
  EXPECT_NEAR(std::asin(offset.y), glm::radians(88.0f), 1e-4f);
  // An upward pitch raises the camera: by hand, 30 degrees up from the horizon.
  OrbitCamera second(start, glm::vec3(0.0f));
  second.orbit(0.0f, glm::radians(30.0f));
  EXPECT_NEAR(second.camera().position.y, 4.0f * std::sin(glm::radians(30.0f)), 1e-4f);
  EXPECT_NEAR(second.camera().position.z, 4.0f * std::cos(glm::radians(30.0f)), 1e-4f);
}

TEST(OrbitCamera, TheLookAtPointIsTheViewAxisNearestTheCentre) {
  const Camera c = camera_looking_at({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f});
  const glm::vec3 p = OrbitCamera::look_at_point(c, {1.0f, 2.0f, 1.0f});
  EXPECT_NEAR(p.x, 0.0f, 1e-6f);
  EXPECT_NEAR(p.y, 0.0f, 1e-6f);
  EXPECT_NEAR(p.z, 1.0f, 1e-6f);
}

TEST(PanelLayout, EveryPixelMapsToItsPlaceInEachPanelAndBack) {
  const Rect area{0, 0, 1000, 600};
  for (float zoom : {1.0f, 0.5f, 3.0f, 17.0f}) {
    ImageViewport view;
    view.zoom = zoom;
    view.offset = {13.0f, 7.0f};
    const auto panels = layout_panels(ViewMode::side_by_side, area, view, 40, 30, false);
    ASSERT_EQ(panels.size(), 3u);
    EXPECT_EQ(panels[1].rect.x - panels[0].rect.x, 40 * zoom + panel_gap);
    for (int y = 0; y < 30; y += 7) {
      for (int x = 0; x < 40; x += 9) {
        const glm::vec2 p = window_point_of(panels, {x, y}, zoom);
        EXPECT_EQ(pixel_at(panels, p, zoom), glm::ivec2(x, y));
        // The same pixel of the second panel.
        const glm::vec2 q = p + glm::vec2(40 * zoom + panel_gap, 0);
        EXPECT_EQ(pixel_at(panels, q, zoom), glm::ivec2(x, y));
      }
    }
    EXPECT_FALSE(pixel_at(panels, {panels[0].rect.x + 40 * zoom + 1, 10 + 7}, zoom));
  }
}

TEST(PanelLayout, FitKeepsOneToOneWhenThePanelsFitAndShrinksWhenNot) {
  const Rect area{0, 0, 1000, 600};
  EXPECT_EQ(fit_viewport(ViewMode::side_by_side, area, 256, 256).zoom, 1.0f);
  const ImageViewport big = fit_viewport(ViewMode::side_by_side, area, 512, 512);
  EXPECT_NEAR(big.zoom, (1000.0f - 2 * panel_gap) / (3 * 512.0f), 1e-6f);
  EXPECT_EQ(fit_viewport(ViewMode::a, area, 512, 512).zoom, 1.0f);
  // Zooming about a point keeps the image point under it.
  ImageViewport view = fit_viewport(ViewMode::a, area, 100, 100);
  const auto before = layout_panels(ViewMode::a, area, view, 100, 100, false);
  const glm::vec2 p = window_point_of(before, {37, 61}, view.zoom);
  zoom_about(view, 8.0f, p, area, 100);
  EXPECT_EQ(pixel_at(layout_panels(ViewMode::a, area, view, 100, 100, false), p, view.zoom),
            glm::ivec2(37, 61));
  // Over the second and the third panel of three, too.
  for (int panel : {1, 2}) {
    ImageViewport side = fit_viewport(ViewMode::side_by_side, area, 100, 80);
    const auto places = layout_panels(ViewMode::side_by_side, area, side, 100, 80, false);
    const glm::vec2 q = window_point_of(places, {23, 41}, side.zoom) +
                        glm::vec2(float(panel) * (100 * side.zoom + panel_gap), 0.0f);
    ASSERT_EQ(pixel_at(places, q, side.zoom), glm::ivec2(23, 41));
    zoom_about(side, 6.0f, q, area, 100);
    const auto zoomed = layout_panels(ViewMode::side_by_side, area, side, 100, 80, false);
    EXPECT_EQ(pixel_at(zoomed, q, side.zoom), glm::ivec2(23, 41)) << panel;
    EXPECT_TRUE(zoomed[panel].rect.contains(q)) << panel;
  }
}

TEST(Script, CommandsAreReadWithTheirLinesAndBadOnesRefused) {
  TempDir dir;
  std::ofstream(dir.file("ok.txt"))
      << "# a comment\norbit 10 -5 3\n\nset coverage=rakes  # why\nquit\n";
  const auto script = load_script(dir.file("ok.txt"));
  ASSERT_EQ(script.size(), 3u);
  EXPECT_EQ(script[0].line, 2);
  EXPECT_EQ(script[0].args, (std::vector<std::string>{"10", "-5", "3"}));
  EXPECT_EQ(script[1].args, (std::vector<std::string>{"coverage=rakes"}));
  EXPECT_EQ(script_number(dir.file("ok.txt"), script[0], 1), -5.0);
  std::ofstream(dir.file("bad.txt")) << "view a\nfly 1 2\n";
  try {
    load_script(dir.file("bad.txt"));
    FAIL() << "an unknown command was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2: unknown command 'fly'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(script_number(dir.file("ok.txt"), ScriptCommand{4, "zoom", {"two"}}, 0), InputError);
  EXPECT_THROW(load_script(dir.file("missing.txt")), InputError);
}

TEST(RuleSpec, TheShortestSpecificationGivesTheRulesBack) {
  std::mt19937 random(20261218);
  for (int trial = 0; trial < 500; ++trial) {
    PipelineRules rules = trial % 2 ? notes_rules() : gl_rules();
    for (const RuleDescriptor& rule : rule_descriptors()) {
      if (random() % 3 == 0) rule.set(rules, int(random() % unsigned(rule.value_count)));
    }
    const std::string spec = rule_spec(rules);
    EXPECT_EQ(describe_rules(parse_rules(spec).rules), describe_rules(rules)) << spec;
  }
  EXPECT_EQ(rule_spec(notes_rules()), "notes");
  EXPECT_EQ(rule_spec(gl_rules()), "gl");
  PipelineRules one = gl_rules();
  one.coverage = Coverage::rakes;
  EXPECT_EQ(rule_spec(one), "gl,coverage=rakes");
}

TEST(ViewScene, TheSavedViewLoadsWithTheSameCameraAndDrawsTheSamePicture) {
  TempDir dir;
  Scene scene = load_scene("cornell");
  OrbitCamera camera(scene.camera, {0.278f, 0.273f, 0.28f});
  camera.orbit(0.7f, 0.2f);
  scene.camera = camera.camera();
  RenderRequest request = request_from_scene(scene);
  request.width = 96;
  request.height = 72;
  request.shading = Shading::gouraud;
  const std::string path = dir.file("view.json");
  std::ofstream(path) << scene_json_for_view("cornell", scene, request);
  const Scene loaded = load_scene(path);
  EXPECT_EQ(loaded.camera.position, scene.camera.position);
  EXPECT_EQ(loaded.camera.orientation, scene.camera.orientation);
  EXPECT_EQ(loaded.settings.width, 96);
  EXPECT_EQ(loaded.settings.shading, Shading::gouraud);
  ASSERT_EQ(loaded.lights.size(), scene.lights.size());
  auto a = create_renderer("cpu-raster"), b = create_renderer("cpu-raster");
  a->load(scene);
  b->load(loaded);
  const Frame fa = a->render(request), fb = b->render(request_from_scene(loaded));
  EXPECT_EQ(fa.colour, fb.colour);
  EXPECT_EQ(fa.primitive, fb.primitive);
}

TEST(PrimitiveIds, TrianglesOfEveryInstanceFirstThenEachMeshsLinesAndPoints) {
  Scene scene;
  Mesh m0, m1;
  m0.positions.assign(4, glm::vec3(0.0f));
  m0.triangles.resize(2);
  m0.triangles[1].material = 0;
  m0.lines = {{0, 1}};
  m1.positions.assign(3, glm::vec3(0.0f));
  m1.triangles.resize(1);
  m1.points = {0, 1, 2};
  scene.meshes = {m0, m1};
  scene.materials = {Material{"red"}};
  scene.instances = {{0}, {1}, {0}};
  // By hand: triangles 0-1 (instance 0), 2 (instance 1), 3-4 (instance 2); then instance 0's
  // line 5, instance 1's points 6-8, instance 2's line 9.
  using K = PrimitiveOrigin::Kind;
  const struct {
    std::uint32_t id;
    K kind;
    int instance, element;
  } expected[] = {{0, K::triangle, 0, 0}, {1, K::triangle, 0, 1}, {2, K::triangle, 1, 0},
                  {4, K::triangle, 2, 1}, {5, K::line, 0, 0},     {6, K::point, 1, 0},
                  {8, K::point, 1, 2},    {9, K::line, 2, 0}};
  for (const auto& e : expected) {
    const auto origin = describe_primitive(scene, e.id);
    ASSERT_TRUE(origin) << e.id;
    EXPECT_EQ(origin->kind, e.kind) << e.id;
    EXPECT_EQ(origin->instance, e.instance) << e.id;
    EXPECT_EQ(origin->element, e.element) << e.id;
  }
  EXPECT_EQ(describe_primitive(scene, 1)->material, 0);
  EXPECT_FALSE(describe_primitive(scene, 10));
  EXPECT_FALSE(describe_primitive(scene, Frame::no_primitive));
  EXPECT_NE(primitive_label(scene, *describe_primitive(scene, 1)).find("material red"),
            std::string::npos);
}

TEST(ViewLabels, PanelsAreTitledBySidePipelineAndRulesAndTheDifferenceByItsComparison) {
  EXPECT_EQ(side_title(0, "cpu-raster", "notes"), "A: cpu-raster, notes");
  EXPECT_EQ(side_title(1, "gl-shader", "gl,coverage=rakes"), "B: gl-shader, gl, coverage=rakes");
  EXPECT_EQ(difference_title("notes", "gl"), "difference: the notes against GL");
  EXPECT_EQ(difference_title("notes", "notes"), "difference: both on the notes' rules");
  EXPECT_EQ(mask_title("gl", "gl"), "cause mask: both on GL's rules");
  EXPECT_EQ(difference_title("notes,near=clip", "gl"),
            "difference: A on notes, near=clip, B on gl");
  EXPECT_EQ(blink_title(0, "cpu-raster", "notes"), "showing A: cpu-raster, notes");
  EXPECT_EQ(blink_title(1, "gl-shader", "gl"), "showing B: gl-shader, gl");
}

TEST(ViewLabels, EachSidesDepthReadsInItsOwnUnits) {
  EXPECT_EQ(depth_text(DepthRule::inverse_z, 0.271f, true), "1/|z| = 0.271");
  EXPECT_EQ(depth_units(DepthRule::inverse_z), "1/|z|");
  // GL's float is the 24-bit integer over 2^24 - 1: the integer comes back exactly.
  const float z = float(13625344.0 / 16777215.0);
  EXPECT_EQ(depth_text(DepthRule::window_z24, z, true), "window z = 0.8121 (24-bit: 13625344)");
  EXPECT_EQ(depth_units(DepthRule::window_z24), "window z");
  EXPECT_NE(depth_text(DepthRule::window_z24, 0.0f, false).find("cleared"), std::string::npos);
}

// A font of the window's kind (monospaced), and one whose letters differ in width, as a
// proportional font's do: the widths must follow either.
float mono_width(std::string_view text) { return 7.0f * float(text.size()); }
float uneven_width(std::string_view text) {
  float w = 0;
  for (const char c : text) w += c == 'm' || c == 'w' ? 11.0f : c == 'i' || c == 'l' ? 3.0f : 7.0f;
  return w;
}

TEST(ControlWidths, EveryRuleValueFitsItsDropDownWholeWithPaddingAndArrow) {
  std::vector<std::string_view> names;
  for (const PipelineCapabilities* p : pipelines()) names.push_back(p->pipeline);
  const WidgetStyle style;
  for (const TextWidth& text : {TextWidth(mono_width), TextWidth(uneven_width)}) {
    const ControlWidths w = control_widths(names, text, style, 430.0f, 160 * 120);
    for (const RuleDescriptor& rule : rule_descriptors()) {
      EXPECT_GE(w.rule_name, text(rule.name)) << rule.name;
      for (const std::string_view label : rule.values()) {
        EXPECT_GE(w.rule_value_combo, text(label) + 2 * style.frame_padding_x + style.frame_height)
            << label;
      }
    }
    for (const std::string_view name : names) {
      EXPECT_GE(w.pipeline_combo, text(name) + 2 * style.frame_padding_x + style.frame_height);
    }
    EXPECT_GE(w.side_panel, w.rules_table + 2 * style.window_padding_x);
    EXPECT_GE(w.side_panel, w.explain_table + 2 * style.window_padding_x);
    EXPECT_GE(w.side_panel, 430.0f);
  }
  // The longest value, by hand: "provoking-vertex" is 16 letters of 7 pixels; and twice the
  // font, twice the drop-down's text: never a fixed width.
  EXPECT_EQ(control_widths(names, mono_width, style, 0, 1).rule_value_combo,
            16 * 7 + 2 * style.frame_padding_x + style.frame_height);
  const auto wide = [](std::string_view t) { return 14.0f * float(t.size()); };
  EXPECT_EQ(control_widths(names, wide, style, 0, 1).rule_value_combo,
            16 * 14 + 2 * style.frame_padding_x + style.frame_height);
}

// An explain result built by hand: three steps on a 4 x 1 picture, the second skipped.
ExplainResult hand_explained() {
  ExplainResult r;
  auto comparison = [](std::vector<std::uint8_t> error, std::vector<Cause> causes) {
    CompareResult c;
    c.width = 4;
    c.height = 1;
    c.error = std::move(error);
    c.cause_map = std::move(causes);
    for (const std::uint8_t e : c.error) c.pixels_differing += e != 0;
    return c;
  };
  using C = Cause;
  r.start = comparison({0, 9, 4, 7}, {C::none, C::shading, C::coverage, C::visibility});
  r.a_start_frame = Frame(4, 1, Rgba8{10, 10, 10, 255}, 0.0f);
  r.b_frame = Frame(4, 1, Rgba8{10, 10, 10, 255}, 0.0f);
  r.a_start_frame.colour[1] = {200, 10, 10, 255};
  r.b_frame.colour[1] = {100, 10, 10, 255};
  r.b_frame.colour[2] = {30, 30, 30, 255};
  r.a_start_frame.colour[3] = {5, 5, 5, 255};
  r.b_frame.colour[3] = {15, 0, 0, 255};
  ExplainStep coverage, near, falloff;
  coverage.rule = RuleId::coverage;
  coverage.setting = "coverage=pixel-centre";
  coverage.after = comparison({0, 9, 0, 7}, {});
  coverage.change_in = {-1, -4, 0};
  near.rule = RuleId::near_plane;
  near.setting = "near=clip";
  near.skipped = true;
  near.skip_reason = "cannot follow it";
  falloff.rule = RuleId::falloff;
  falloff.setting = "falloff=gl";
  falloff.after = comparison({0, 0, 0, 7}, {});
  falloff.change_in = {-1, -9, -2};
  r.steps = {coverage, near, falloff};
  ExplainSolo solo;
  solo.rule = RuleId::falloff;
  solo.change_in = {-1, -9, -2};
  r.solo = {solo};
  ExplainShare coverage_share, falloff_share;
  coverage_share.rule = RuleId::coverage;
  coverage_share.change = {-1.5, -3.0, 0.0};
  falloff_share.rule = RuleId::falloff;
  falloff_share.change = {-0.5, -10.0, -2.0};
  r.shares.rules = {coverage_share, falloff_share};
  return r;
}

TEST(ExplainTable, RulesRankByTheirShareOfTheChosenMeasureAsTheCommandLineRanksThem) {
  const ExplainResult r = hand_explained();
  const std::vector<ExplainRow> by_abs = explain_rows(r, Measure::abs);
  ASSERT_EQ(by_abs.size(), 2u) << "the skipped step has no row";
  EXPECT_EQ(by_abs[0].setting, "falloff=gl");  // |-10| > |-3|
  EXPECT_EQ(by_abs[0].step, 3);
  EXPECT_EQ(by_abs[1].setting, "coverage=pixel-centre");
  EXPECT_EQ(explain_rows(r, Measure::pixels)[0].setting, "coverage=pixel-centre");  // 1.5 > 0.5
  EXPECT_EQ(by_abs[0].alone, -9);
  EXPECT_FALSE(by_abs[1].alone) << "coverage has no solo row here";
  EXPECT_EQ(explain_cells(by_abs[0]), (ExplainCells{"3", "falloff=gl", "-10", "-1", "-9", "-2"}));
  EXPECT_EQ(explain_headings(Measure::abs)[2], "share abs");
  EXPECT_EQ(comparison_cells("start", notes_against_gl, r.start)[1], "the notes against GL");
  EXPECT_EQ(comparison_cells("start", notes_against_gl, r.start)[3], "3");
  // Without shares, the step's own change ranks them.
  ExplainResult unshared = r;
  unshared.shares.rules.clear();
  EXPECT_EQ(explain_rows(unshared, Measure::max)[0].setting, "falloff=gl");
  EXPECT_EQ(explain_cells(explain_rows(unshared, Measure::max)[0])[2], "-");
  // The columns hold their longest texts.
  const std::vector<ExplainCells> rows = {explain_headings(Measure::abs), explain_cells(by_abs[1])};
  const auto widths = explain_column_widths(rows, mono_width, WidgetStyle{});
  EXPECT_EQ(widths[1], mono_width("coverage=pixel-centre") + 2 * WidgetStyle{}.cell_padding_x);
}

TEST(Predict, ThePixelAndItsAnswersAreExplainsOwnFigures) {
  const ExplainResult r = hand_explained();
  // Pixels 1 and 2 match B after a step; pixel 3 never does; pixel 0 never differed.
  std::set<int> seen;
  for (int round = 0; round < 40; ++round) {
    const std::optional<PredictTruth> t = predict_truth(r, round);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->pixel, predict_truth(r, round)->pixel) << "the same every time";
    seen.insert(t->pixel.x);
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2})) << "only pixels some step makes match";
  for (int round = 0;; ++round) {
    const PredictTruth t = *predict_truth(r, round);
    if (t.pixel.x != 1) continue;
    EXPECT_EQ(t.brighter, Brighter::a);  // 220 against 120
    EXPECT_EQ(t.cause, Cause::shading);
    EXPECT_EQ(t.rule, "falloff");  // matches after step 3; the skipped step 2 counts for nothing
    EXPECT_EQ(t.setting, "falloff=gl");
    EXPECT_EQ(t.step, 3);
    break;
  }
  for (int round = 0;; ++round) {
    const PredictTruth t = *predict_truth(r, round);
    if (t.pixel.x != 2) continue;
    EXPECT_EQ(t.brighter, Brighter::b);
    EXPECT_EQ(t.cause, Cause::coverage);
    EXPECT_EQ(t.rule, "coverage");
    break;
  }
  // With no step that makes a pixel match, every differing pixel may be asked; rule "none".
  ExplainResult stubborn = r;
  for (ExplainStep& step : stubborn.steps) step.after.error = {0, 1, 1, 1};
  const PredictTruth t = *predict_truth(stubborn, 0);
  EXPECT_NE(t.pixel.x, 0);
  EXPECT_EQ(t.rule, "none");
  EXPECT_EQ(t.step, 0);
  // Nothing differs: nothing to ask.
  ExplainResult same = r;
  same.start.error = {0, 0, 0, 0};
  EXPECT_FALSE(predict_truth(same, 0));
  EXPECT_EQ(brighter_side({1, 2, 3, 255}, {3, 2, 1, 0}), Brighter::same);
}

TEST(Predict, AnswersAreCheckedAtTheRevealAndScored) {
  PredictGame game;
  EXPECT_THROW(game.answer_brighter("a"), InputError) << "no round yet";
  PredictTruth truth;
  truth.pixel = {5, 6};
  truth.a = {200, 0, 0, 255};
  truth.b = {100, 0, 0, 255};
  truth.brighter = Brighter::a;
  truth.cause = Cause::shading;
  truth.rule = "falloff";
  truth.setting = "falloff=gl";
  truth.step = 3;
  game.start(truth);
  EXPECT_TRUE(game.open());
  EXPECT_FALSE(game.json().contains("correct")) << "the answers stay hidden until the reveal";
  EXPECT_FALSE(game.json().contains("b_rgba"));
  EXPECT_THROW(game.answer_brighter("left"), InputError);
  EXPECT_THROW(game.answer_cause("colour"), InputError);
  EXPECT_THROW(game.answer_rule("lighting"), InputError);
  game.answer_brighter("b");
  game.answer_cause("shading");
  game.answer_rule("falloff=inverse-square");  // a setting names its rule
  EXPECT_EQ(game.json()["answers"]["rule"], "falloff");
  game.reveal();
  EXPECT_FALSE(game.open());
  EXPECT_EQ(game.score(), 2);
  EXPECT_EQ(game.asked(), 3);
  const nlohmann::json j = game.json();
  EXPECT_EQ(j["revealed"], true);
  EXPECT_EQ(j["correct"]["brighter"], "a");
  EXPECT_EQ(j["correct"]["cause"], "shading");
  EXPECT_EQ(j["correct"]["rule"], "falloff");
  EXPECT_EQ(j["right"]["brighter"], false);
  EXPECT_EQ(j["pixel"], nlohmann::json({5, 6}));
  EXPECT_THROW(game.answer_cause("coverage"), InputError) << "revealed: the next round first";
  EXPECT_THROW(game.reveal(), InputError);
  // The next round: unanswered questions count as wrong.
  game.start(truth);
  game.reveal();
  EXPECT_EQ(game.score(), 2);
  EXPECT_EQ(game.asked(), 6);
  EXPECT_EQ(game.rounds(), 2);
}

}  // namespace
}  // namespace pipediff
