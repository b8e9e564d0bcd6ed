// A small sweep through the GL pipelines: every case drawn and classified, and each case's
// scene file giving back the figures the sweep measured when drawn again from that file alone.
#include <gtest/gtest.h>

#include "base/error.h"
#include "base/output_file.h"
#include "registry/registry.h"
#include "render_once.h"
#include "scene/scene_file.h"
#include "sweep/case_scene.h"
#include "sweep/sweep.h"
#include "temp_dir.h"

using namespace pipediff;

TEST(Sweep, EveryCaseIsDrawnAndItsSceneFileDrawsItAgain) {
  TempDir dir;
  std::vector<std::string> left_out;
  SweepOptions options;
  options.models = resolve_sweep_models({"sphere", "generated"}, dir.file(""), left_out);
  ASSERT_EQ(options.models.size(), 9u);
  options.cases = 16;
  options.seed = 5;
  int calls = 0;
  options.progress = [&](int done, int total, std::size_t) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 16);
  };
  const SweepResult result = run_sweep(options);
  EXPECT_EQ(calls, 16);
  ASSERT_EQ(result.cases.size(), 16u);
  EXPECT_NE(result.gl_version.find("Mesa"), std::string::npos);

  for (const CaseOutcome& c : result.cases) {
    EXPECT_EQ(c.model, c.view.index % 9);
    EXPECT_NE(c.failure, Failure::error) << c.error;
    // Drawn again from its scene file alone, with the rules the command names.
    const std::string file = dir.file("case.json");
    write_output_file(
        file, case_scene_json(result.models[c.model].spec, c.view, file, dir.file(""), "test"));
    const Scene scene = load_scene(file);
    RenderRequest request = request_from_scene(scene);
    request.rules = fit_rules(case_rules(c.view), find_pipeline("cpu-raster")).rules;
    const Frame a = test::render_once(create_renderer("cpu-raster"), scene, request);
    request.rules = fit_rules(case_rules(c.view), find_pipeline(c.view.pipeline)).rules;
    const Frame b = test::render_once(create_renderer(c.view.pipeline), scene, request);
    const CompareResult r = compare(a, b, ComparePolicy{});
    EXPECT_EQ(r.max_abs_overall, c.max_abs) << "case " << c.view.index;
    EXPECT_EQ(r.pixels_differing, c.differing) << "case " << c.view.index;
    EXPECT_EQ(meets_one_step_target(r), c.failure == Failure::none);
  }
  const std::string summary = sweep_summary(result);
  EXPECT_NE(summary.find("all "), std::string::npos);
  EXPECT_NE(summary.find("16"), std::string::npos);
}

TEST(Sweep, TheTargetIsOneStepOnAtMostATenthOfAPercent) {
  CompareResult r;
  r.width = 100, r.height = 100;
  r.causes = CauseCounts{};
  r.max_abs_overall = 1;
  r.pixels_differing = 10;  // 0.1%
  EXPECT_TRUE(meets_one_step_target(r));
  r.pixels_differing = 11;
  EXPECT_FALSE(meets_one_step_target(r));
  r.pixels_differing = 1;
  r.max_abs_overall = 2;
  EXPECT_FALSE(meets_one_step_target(r));
  r.max_abs_overall = 1;
  r.causes->coverage = 1;
  EXPECT_FALSE(meets_one_step_target(r));
  r.causes->coverage = 0;
  r.causes->visibility = 1;
  EXPECT_FALSE(meets_one_step_target(r));
}

TEST(Sweep, AModelThatDoesNotLoadIsRefusedByName) {
  TempDir dir;
  std::vector<std::string> left_out;
  EXPECT_THROW(resolve_sweep_models({dir.file("none.obj")}, dir.file(""), left_out), InputError);
  // The assimp set leaves out its malformed files, saying why.
  const std::vector<SweepModel> assimp = resolve_sweep_models({"assimp"}, dir.file(""), left_out);
  EXPECT_GT(assimp.size(), 10u);
  EXPECT_FALSE(left_out.empty());
}
