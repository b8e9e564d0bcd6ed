// The manifest: groups expand into the cases the docs say, with the names, sides and policies
// worked out here by hand; shards split the cases stably; the baseline judges outcomes as
// deqp-runner's failures file does.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "base/error.h"
#include "suite/baseline.h"
#include "suite/manifest.h"
#include "temp_dir.h"

using namespace pipediff;

namespace {

Manifest manifest_of(const TempDir& dir, const std::string& text) {
  std::ofstream(dir.file("m.json")) << text;
  return load_manifest(dir.file("m.json"), dir.file(""));
}

}  // namespace

TEST(Manifest, CrossProductNamesEveryDimensionTheGroupLists) {
  TempDir dir;
  const Manifest m = manifest_of(dir, R"({
    "policy": {"tolerance": 2, "max_fraction": 0.01},
    "groups": [{"name": "g", "scenes": ["cornell", "models/box.obj"], "a": "cpu-raster",
                "b": ["gl-shader", {"pipeline": "gl-fixed", "context": "osmesa"}],
                "rules": ["gl", "gl,faces=cull-back"], "shading": "flat",
                "policy": {"tolerance": 1}}]})");
  // 2 scenes x 1 a x 2 b x 2 rules x 1 shading; sizes and contexts not listed: not in names.
  ASSERT_EQ(m.cases.size(), 8u);
  EXPECT_EQ(m.cases[0].name, "g.cornell.cpu-raster.gl-shader.gl.flat");
  EXPECT_EQ(m.cases[1].name, "g.cornell.cpu-raster.gl-shader.gl+faces=cull-back.flat");
  EXPECT_EQ(m.cases[2].name, "g.cornell.cpu-raster.gl-fixed.gl.flat");
  EXPECT_EQ(m.cases[4].name, "g.box.cpu-raster.gl-shader.gl.flat");
  EXPECT_EQ(m.cases[4].scene, dir.file("models/box.obj"));  // from the manifest's folder
  EXPECT_EQ(m.cases[2].b.context, "osmesa");
  EXPECT_EQ(m.cases[1].rules, "gl,faces=cull-back");
  for (const SuiteCase& c : m.cases) {
    EXPECT_EQ(c.group, "g");
    EXPECT_EQ(c.shading, "flat");
    EXPECT_EQ(c.policy.compare.tolerance, 1);               // the group's
    EXPECT_DOUBLE_EQ(c.policy.compare.max_fraction, 0.01);  // the manifest's, kept
  }
}

TEST(Manifest, SingleCasesGoldensAndCommands) {
  TempDir dir;
  const Manifest m = manifest_of(dir, R"({
    "groups": [{"name": "one", "timeout": 5, "cases": [
      {"name": "box", "scene": "cornell", "size": "64x48", "a": "cpu-raster",
       "b": {"golden": "goldens/{case}.png"}, "policy": {"kind": "exact"},
       "warn_policy": {"tolerance": 3}},
      {"name": "mine", "scene": "sphere", "a": "cpu-raster", "timeout": 9,
       "b": {"command": "render {scene} {out}", "name": "mine", "rules": "gl"}}]}]})");
  ASSERT_EQ(m.cases.size(), 2u);
  EXPECT_EQ(m.cases[0].name, "one.box");
  EXPECT_EQ(m.cases[0].b.kind, SuiteSide::Kind::golden);
  EXPECT_EQ(m.cases[0].b.golden, dir.file("goldens/box.png"));
  EXPECT_EQ(m.cases[0].policy.compare.kind, PolicyKind::exact);
  ASSERT_TRUE(m.cases[0].warn.has_value());
  EXPECT_EQ(m.cases[0].warn->compare.tolerance, 3);
  EXPECT_EQ(m.cases[0].size, "64x48");
  EXPECT_DOUBLE_EQ(m.cases[0].timeout, 5.0);
  EXPECT_EQ(m.cases[1].b.kind, SuiteSide::Kind::command);
  EXPECT_EQ(m.cases[1].b.rules, "gl");
  EXPECT_DOUBLE_EQ(m.cases[1].timeout, 9.0);
}

TEST(Manifest, RandomGroupsViewModelIModM) {
  TempDir dir;
  const Manifest m = manifest_of(
      dir,
      R"({"groups": [{"name": "r", "random": 5, "seed": 7, "models": ["cornell", "sphere"]}]})");
  ASSERT_EQ(m.cases.size(), 5u);
  // Listed model by model: cornell's cases 0, 2, 4, then sphere's 1, 3.
  const char* names[] = {"r.0.cornell", "r.2.cornell", "r.4.cornell", "r.1.sphere", "r.3.sphere"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(m.cases[i].name, names[i]);
    ASSERT_TRUE(m.cases[i].random.has_value());
    EXPECT_EQ(m.cases[i].random->seed, 7u);
  }
  EXPECT_EQ(m.cases[3].random->index, 1);
}

TEST(Manifest, CasesSurviveTheTripToAWorker) {
  TempDir dir;
  const Manifest m = manifest_of(dir, R"({"gl_version": "Mesa 22.3.6", "groups": [
    {"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": {"golden": "x.png"},
     "policy": {"kind": "position-tolerant", "radius": 2, "max_coverage": 0}},
    {"name": "r", "random": 2, "models": ["sphere"]}]})");
  const std::vector<SuiteCase> back = parse_cases_json(cases_json(m.cases));
  ASSERT_EQ(back.size(), m.cases.size());
  EXPECT_EQ(cases_json(back), cases_json(m.cases));
  EXPECT_EQ(back[0].policy.compare.kind, PolicyKind::position_tolerant);
  EXPECT_EQ(back[0].policy.compare.radius, 2);
  EXPECT_EQ(back[0].policy.max_coverage, std::optional<std::size_t>(0));
  EXPECT_EQ(back[0].gl_version, "Mesa 22.3.6");
  EXPECT_EQ(back[2].random->index, 1);
}

TEST(Manifest, RefusalsNameTheKey) {
  TempDir dir;
  auto refusal = [&](const std::string& text) {
    try {
      manifest_of(dir, text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal(R"({"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster",
      "b": "gl-shader", "shadng": "flat"}]})")
                .find("groups[0]: unknown key 'shadng'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster",
      "b": {"golden": "x.png", "command": "y {out}"}}]})")
                .find("groups[0].b: give exactly one of"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster",
      "b": "gl-shader", "policy": {"tolerance": 300}}]})")
                .find("groups[0].policy.tolerance: must be 0 to 255"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"groups": [{"name": "g", "cases": [{"name": "x", "scene": "cornell",
      "a": "cpu-raster"}]}]})")
                .find("groups[0].cases[0]: a case needs name, scene, a and b"),
            std::string::npos);
}

TEST(Manifest, ShardsPartitionTheCasesStably) {
  std::set<std::size_t> seen;
  for (int k = 1; k <= 3; ++k) {
    for (std::size_t i : shard_cases(10, std::to_string(k) + "/3")) {
      EXPECT_TRUE(seen.insert(i).second) << i << " in two shards";
      EXPECT_EQ(i % 3, std::size_t(k - 1));
    }
  }
  EXPECT_EQ(seen.size(), 10u);
  for (const char* bad : {"0/3", "4/3", "1/0", "1-3", "x/3", "1/3/"}) {
    EXPECT_THROW(shard_cases(10, bad), InputError) << bad;
  }
  EXPECT_TRUE(matches_filter("scenes.cornell.cpu-raster.gl-shader", "scenes.*.gl-shader"));
  EXPECT_FALSE(matches_filter("scenes.cornell.cpu-raster.gl-fixed", "scenes.*.gl-shader"));
}

TEST(Baseline, NewKnownAndFixedAsDeqpRunnerHasThem) {
  TempDir dir;
  std::ofstream(dir.file("b.csv")) << "# expected\nk.fail,Fail\nk.fixed,Fail\nk.other,Timeout\n";
  const auto baseline = load_baseline(dir.file("b.csv"));
  auto result = [](const char* name, Outcome outcome) {
    CaseResult r;
    r.name = name;
    r.outcome = outcome;
    return r;
  };
  const std::vector<CaseResult> cases = {
      result("k.fail", Outcome::fail),   result("k.fixed", Outcome::pass),
      result("k.other", Outcome::fail),  result("k.new", Outcome::internal_error),
      result("k.flake", Outcome::flake), result("k.skip", Outcome::not_supported)};
  const std::vector<BaselineStatus> expected = {
      BaselineStatus::as_expected, BaselineStatus::fixed,       BaselineStatus::new_failure,
      BaselineStatus::new_failure, BaselineStatus::as_expected, BaselineStatus::as_expected};
  EXPECT_EQ(against_baseline(cases, baseline), expected);
  EXPECT_EQ(baseline_text(cases), "k.fail,Fail\nk.other,Fail\nk.new,InternalError\n");
  std::ofstream(dir.file("bad.csv")) << "k.fail,Fail\nk.x\n";
  try {
    load_baseline(dir.file("bad.csv"));
    FAIL() << "accepted a line without an outcome";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}
