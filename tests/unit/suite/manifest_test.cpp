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

TEST(Manifest, ACrossProductPastTheCapIsRefusedBeforeItIsMade) {
  TempDir dir;
  auto refusal = [&](const std::string& text, std::size_t max_cases) {
    try {
      parse_manifest(text, dir.file("m.json"), dir.file(""), max_cases);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto list = [](int count, const std::string& suffix) {
    std::string text = "[";
    for (int i = 1; i <= count; ++i)
      text += (i > 1 ? ", \"" : "\"") + std::to_string(i) + suffix + "\"";
    return text + "]";
  };
  // 1000 scenes x 1000 rules x 1000 sizes: 10^9 cases from 30 KB of text, gigabytes if made.
  const std::string billion = R"({"groups": [{"name": "g", "a": "cpu-raster", "b": "gl-shader",
      "scenes": )" + list(1000, ".obj") +
                              R"(, "rules": )" + list(1000, "") + R"(, "sizes": )" +
                              list(1000, "x1") + "}]}";
  EXPECT_NE(refusal(billion, max_manifest_cases)
                .find("groups[0]: expands to 1000000000 cases, past the 1000000 a "
                      "manifest may hold; split the suite into several manifests"),
            std::string::npos);
  // 600 values in each of the seven dimensions: 600^7 is past what 64 bits count.
  auto same = [](int count, const std::string& value) {
    std::string text = "[";
    for (int i = 0; i < count; ++i) text += (i ? ", \"" : "\"") + value + "\"";
    return text + "]";
  };
  const std::string past_counting =
      R"({"groups": [{"name": "g", "scenes": )" + list(600, ".obj") + R"(, "a": )" +
      same(600, "cpu-raster") + R"(, "b": )" + same(600, "gl-shader") + R"(, "rules": )" +
      list(600, "") + R"(, "shading": )" + same(600, "flat") + R"(, "sizes": )" + list(600, "x1") +
      R"(, "contexts": )" + same(600, "egl") + "}]}";
  EXPECT_NE(refusal(past_counting, max_manifest_cases)
                .find("groups[0]: expands to over 18446744073709551615 cases, past the 1000000"),
            std::string::npos);
  // 2 scenes x 2 a x 3 b = 12 cases: at a cap of 12 they are made, at 11 refused.
  const std::string twelve = R"({"groups": [{"name": "g", "scenes": ["cornell", "sphere"],
      "a": ["cpu-raster", "cpu-ray"], "b": ["gl-shader", "gl-fixed", "cpu-raster"]}]})";
  EXPECT_EQ(refusal(twelve, 12), "accepted");
  EXPECT_NE(refusal(twelve, 11).find("groups[0]: expands to 12 cases, past the 11"),
            std::string::npos);
  // The cap counts across groups: 5 single cases after the 12 pass a cap of 16.
  std::string cases;
  for (int i = 0; i < 5; ++i) {
    cases += std::string(i ? ", " : "") + R"({"name": "c)" + std::to_string(i) +
             R"(", "scene": "cornell", "a": "cpu-raster", "b": "gl-shader"})";
  }
  const std::string seventeen =
      twelve.substr(0, twelve.size() - 2) + R"(, {"name": "h", "cases": [)" + cases + "]}]}";
  EXPECT_EQ(refusal(seventeen, 17), "accepted");
  EXPECT_NE(refusal(seventeen, 16)
                .find("groups[1].cases: expands to 5 cases, which with the 12 before it pass "
                      "the 16 a manifest may hold"),
            std::string::npos);
  // A random group is counted before its models are made.
  EXPECT_NE(refusal(R"({"groups": [{"name": "r", "random": 9, "models": ["sphere"]}]})", 8)
                .find("groups[0]: expands to 9 cases, past the 8"),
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
