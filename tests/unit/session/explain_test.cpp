// explain_rules (session/explain.h) on the Cornell box at 96x96, cpu-raster against gl-shader:
// every figure it returns is checked against renders and comparisons made here, apart from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "expect_frames.h"
#include "registry/registry.h"
#include "render_once.h"
#include "scene/scene_file.h"
#include "session/explain.h"
#include "session/render_options.h"
#include "session/shapley.h"

using namespace pipediff;

namespace {

RenderOptions cornell_options(const std::string& pipeline, const std::string& rules) {
  RenderOptions options;
  options.scene = "cornell";
  options.size = "96x96";
  options.pipeline = pipeline;
  options.rules = rules;
  return options;
}

// The request both sides draw, with `rules` fitted to `pipeline`, made without prepare_side.
RenderRequest cornell_request(const Scene& scene, const PipelineRules& rules,
                              const std::string& pipeline) {
  RenderRequest request = request_from_scene(scene);
  request.width = request.height = 96;
  request.rules = rules;
  return test::fitted(request, find_pipeline(pipeline));
}

using test::expect_same_frame;

void expect_same_figures(const CompareResult& a, const CompareResult& b, const std::string& what) {
  EXPECT_EQ(a.pixels_differing, b.pixels_differing) << what;
  EXPECT_EQ(a.max_abs_overall, b.max_abs_overall) << what;
  EXPECT_EQ(a.mean_abs, b.mean_abs) << what;
  ASSERT_TRUE(a.causes && b.causes) << what << ": both sides carry primitive ids";
  EXPECT_EQ(a.causes->coverage, b.causes->coverage) << what;
  EXPECT_EQ(a.causes->visibility, b.causes->visibility) << what;
  EXPECT_EQ(a.causes->shading, b.causes->shading) << what;
  EXPECT_TRUE(a.error == b.error) << what << ": per-pixel error differs";
  EXPECT_TRUE(a.cause_map == b.cause_map) << what << ": cause map differs";
}

bool cpu_raster_follows_gl_value(const RuleDescriptor& rule) {
  return find_pipeline("cpu-raster").rules.follows(rule.id, rule.gl_value);
}

class Explain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(load_scene("cornell"));
    renderers_ = new Renderers;
    a_ = new PreparedSide(prepare_side(cornell_options("cpu-raster", "notes"), *scene_));
    b_ = new PreparedSide(prepare_side(cornell_options("gl-shader", "gl"), *scene_));
    result_ = new ExplainResult(explain_rules(*scene_, *renderers_, *a_, *b_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete b_;
    delete a_;
    delete renderers_;
    delete scene_;
  }

  static Scene* scene_;
  static Renderers* renderers_;
  static PreparedSide *a_, *b_;
  static ExplainResult* result_;
};

Scene* Explain::scene_ = nullptr;
Renderers* Explain::renderers_ = nullptr;
PreparedSide *Explain::a_ = nullptr, *Explain::b_ = nullptr;
ExplainResult* Explain::result_ = nullptr;

}  // namespace

TEST_F(Explain, StepsAreTheRulesThatDifferInTableOrder) {
  const ExplainResult& r = *result_;
  EXPECT_FALSE(r.cancelled);
  std::vector<std::string> expected;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (rule.notes_value != rule.gl_value) expected.push_back(rule.setting(rule.gl_value));
  }
  std::vector<std::string> settings;
  for (const ExplainStep& step : r.steps) {
    settings.push_back(step.setting);
    EXPECT_EQ(step.skipped, !cpu_raster_follows_gl_value(describe(step.rule))) << step.setting;
    if (step.skipped) {
      EXPECT_EQ(step.skip_reason, "cpu-raster cannot follow it yet");
    }
  }
  EXPECT_EQ(settings, expected);
  EXPECT_GT(r.start.pixels_differing, 1000u) << "the notes' rules should differ from GL's";
}

TEST_F(Explain, StepsTelescope) {
  const ExplainResult& r = *result_;
  long long differing = (long long)r.start.pixels_differing, sum = 0;
  long long abs = (long long)r.start.sum_abs, abs_sum = 0;
  int max = r.start.max_abs_overall;
  for (const ExplainStep& step : r.steps) {
    if (step.skipped) continue;
    const long long after = (long long)step.after.pixels_differing;
    const long long abs_after = (long long)step.after.sum_abs;
    EXPECT_EQ(step.change_in.pixels, after - differing) << step.setting;
    EXPECT_EQ(step.change_in.abs, abs_after - abs) << step.setting;
    EXPECT_EQ(step.change_in.max, step.after.max_abs_overall - max) << step.setting;
    max = step.after.max_abs_overall;
    sum += step.change_in.pixels;
    abs_sum += step.change_in.abs;
    differing = after;
    abs = abs_after;
  }
  EXPECT_EQ((long long)r.start.pixels_differing + sum, (long long)r.final_result.pixels_differing);
  EXPECT_EQ((long long)r.start.sum_abs + abs_sum, (long long)r.final_result.sum_abs);
  EXPECT_EQ(sum, r.sum_of_changes.pixels);
  EXPECT_EQ(abs_sum, r.sum_of_changes.abs);
  EXPECT_TRUE(r.telescopes);
}

TEST_F(Explain, EachStepsFiguresAreItsFramesCompared) {
  const ExplainResult& r = *result_;
  const ComparePolicy exact;
  // B is gl-shader on GL's rules, drawn here by a fresh renderer.
  const RenderRequest b_request = cornell_request(*scene_, gl_rules(), "gl-shader");
  expect_same_frame(r.b_frame, test::render_once(create_renderer("gl-shader"), *scene_, b_request),
                    "B");
  expect_same_figures(r.start, compare(r.a_start_frame, r.b_frame, exact), "start");
  const Frame* previous = &r.a_start_frame;
  for (const ExplainStep& step : r.steps) {
    if (step.skipped) continue;
    expect_same_figures(step.after, compare(step.a_frame, r.b_frame, exact), step.setting);
    expect_same_figures(step.change, compare(*previous, step.a_frame, exact),
                        step.setting + " (change)");
    previous = &step.a_frame;
  }
  expect_same_figures(r.final_result, compare(*previous, r.b_frame, exact), "final");
}

TEST_F(Explain, FinalFrameIsCpuRasterWithEveryFollowedRuleAtItsGlValue) {
  PipelineRules rules = notes_rules();
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (cpu_raster_follows_gl_value(rule)) rule.set(rules, rule.gl_value);
  }
  const RenderRequest request = cornell_request(*scene_, rules, "cpu-raster");
  expect_same_frame(result_->a_final_frame(),
                    test::render_once(create_renderer("cpu-raster"), *scene_, request), "final A");
}

TEST_F(Explain, SoloAndNotesViewAreTheirOwnRenders) {
  const ExplainResult& r = *result_;
  const ComparePolicy exact;
  std::size_t index = 0;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (rule.notes_value == rule.gl_value || !cpu_raster_follows_gl_value(rule)) continue;
    ASSERT_LT(index, r.solo.size());
    PipelineRules alone = notes_rules();
    rule.set(alone, rule.gl_value);
    const Frame a = test::render_once(create_renderer("cpu-raster"), *scene_,
                                      cornell_request(*scene_, alone, "cpu-raster"));
    const CompareResult against_b = compare(a, r.b_frame, exact);
    EXPECT_EQ(r.solo[index].setting, rule.setting(rule.gl_value));
    EXPECT_EQ(r.solo[index].against_b.pixels, (long long)against_b.pixels_differing) << rule.name;
    EXPECT_EQ(r.solo[index].against_b.abs, (long long)against_b.sum_abs) << rule.name;
    EXPECT_EQ(r.solo[index].against_b.max, against_b.max_abs_overall) << rule.name;
    EXPECT_EQ(r.solo[index].change_in.pixels,
              (long long)against_b.pixels_differing - (long long)r.start.pixels_differing);
    EXPECT_EQ(r.solo[index].change_in.abs,
              (long long)against_b.sum_abs - (long long)r.start.sum_abs);
    ++index;
  }
  EXPECT_EQ(index, r.solo.size());

  // gl-shader on the notes' rules as far as it follows them, against cpu-raster on them.
  const RuleRequest b_notes = fit_rules("notes", find_pipeline("gl-shader"));
  EXPECT_EQ(r.notes_view.b_rules, describe_rules(b_notes.rules));
  EXPECT_EQ(r.notes_view.kept_rules, b_notes.kept);
  const Frame a = test::render_once(create_renderer("cpu-raster"), *scene_,
                                    cornell_request(*scene_, notes_rules(), "cpu-raster"));
  const Frame b = test::render_once(create_renderer("gl-shader"), *scene_,
                                    cornell_request(*scene_, notes_rules(), "gl-shader"));
  expect_same_figures(r.notes_view.result, compare(a, b, exact), "notes view");
}

TEST_F(Explain, ProgressCountsEveryRenderUpToTheTotal) {
  int followed = 0;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    followed += rule.notes_value != rule.gl_value && cpu_raster_follows_gl_value(rule);
  }
  // B, A at the start, each step, each rule alone, the shares' subsets (counted in once the
  // steps and solos are drawn), B on the notes' rules.
  std::vector<int> done, totals;
  std::vector<std::string> what;
  const ExplainResult r =
      explain_rules(*scene_, *renderers_, *a_, *b_, [&](int d, int total, std::string_view w) {
        done.push_back(d);
        totals.push_back(total);
        what.emplace_back(w);
      });
  EXPECT_FALSE(r.cancelled);
  const int renders = 3 + 2 * followed + r.shares.renders;
  ASSERT_EQ(int(done.size()), renders + 1);
  for (int i = 0; i <= renders; ++i) EXPECT_EQ(done[i], i);
  EXPECT_EQ(totals.front(), 3 + 2 * followed);
  EXPECT_EQ(totals.back(), renders);
  EXPECT_TRUE(std::is_sorted(totals.begin(), totals.end()));
  for (const std::string& w : what) EXPECT_FALSE(w.empty());
}

namespace {

// The steps' rules cpu-raster draws, in table order: a bit each in explain's sets.
std::vector<const RuleDescriptor*> followed_rules() {
  std::vector<const RuleDescriptor*> followed;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (rule.notes_value != rule.gl_value && cpu_raster_follows_gl_value(rule))
      followed.push_back(&rule);
  }
  return followed;
}

// The bits of the rules explain says play.
std::uint32_t players_of(const ExplainShares& shares,
                         const std::vector<const RuleDescriptor*>& followed) {
  std::uint32_t players = 0;
  for (int k = 0; k < int(followed.size()); ++k) {
    const std::string setting = followed[k]->setting(followed[k]->gl_value);
    if (std::find(shares.players.begin(), shares.players.end(), setting) != shares.players.end())
      players |= 1u << k;
  }
  return players;
}

// A set's worth, drawn here apart from explain: the pixels differing from B with the set's rules
// at GL's values and the rest at the notes', and the summed absolute difference over RGB, added
// up here byte by byte rather than read from the comparer. Each set is drawn once for the suite.
struct Worth {
  long long pixels = 0, abs = 0;
};
Worth drawn_worth(std::uint32_t set, const Scene& scene, const Frame& b) {
  static std::map<std::uint32_t, Worth> worth;
  if (const auto it = worth.find(set); it != worth.end()) return it->second;
  const std::vector<const RuleDescriptor*> followed = followed_rules();
  PipelineRules rules = notes_rules();
  for (int k = 0; k < int(followed.size()); ++k) {
    if (set >> k & 1u) followed[k]->set(rules, followed[k]->gl_value);
  }
  const Frame a = test::render_once(create_renderer("cpu-raster"), scene,
                                    cornell_request(scene, rules, "cpu-raster"));
  Worth w;
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    const int d[3] = {std::abs(int(a.colour[i].r) - int(b.colour[i].r)),
                      std::abs(int(a.colour[i].g) - int(b.colour[i].g)),
                      std::abs(int(a.colour[i].b) - int(b.colour[i].b))};
    w.abs += d[0] + d[1] + d[2];
    w.pixels += d[0] + d[1] + d[2] > 0;
  }
  return worth[set] = w;
}

double sum_of_shares(const ExplainShares& shares, Measure measure) {
  double sum = 0.0;
  for (const ExplainShare& share : shares.rules) sum += share.of(measure);
  return sum;
}

long long whole_change(const ExplainResult& r, Measure measure) {
  return (magnitudes(r.final_result) - magnitudes(r.start)).of(measure);
}

}  // namespace

// The order-free shares: each rule's Shapley value, worked out here from renders of every subset
// of the rules explain says play (drawn here, apart from it) by averaging each rule's change over
// every order, not through explain's subset weights; the shares add up to the whole change.
TEST_F(Explain, SharesAreShapleyValuesAndAddUpToTheWholeChange) {
  const ExplainResult& r = *result_;
  const ExplainShares& shares = r.shares;
  const std::vector<const RuleDescriptor*> followed = followed_rules();
  ASSERT_EQ(shares.rules.size(), followed.size());
  for (const Measure measure : all_measures) {
    EXPECT_NEAR(sum_of_shares(shares, measure), double(whole_change(r, measure)), 1e-6)
        << measure_name(measure);
  }

  ASSERT_TRUE(shares.exact) << "the Cornell box has few rules that change cpu-raster's picture";
  std::vector<int> players;
  const std::uint32_t playing = players_of(shares, followed);
  for (int k = 0; k < int(followed.size()); ++k) {
    if (playing >> k & 1u) players.push_back(k);
  }
  ASSERT_GE(players.size(), 2u);
  ASSERT_LE(players.size(), 8u);
  auto worth = [&](std::uint32_t set) { return drawn_worth(set, *scene_, r.b_frame); };
  // The players together draw the final figure: the others changed nothing.
  EXPECT_EQ(worth(playing).pixels, (long long)r.final_result.pixels_differing);
  EXPECT_EQ(worth(playing).abs, (long long)r.final_result.sum_abs);
  std::vector<long long> total(followed.size(), 0), total_abs(followed.size(), 0);
  long long orders = 0;
  do {
    std::uint32_t before = 0;
    for (const int k : players) {
      total[k] += worth(before | 1u << k).pixels - worth(before).pixels;
      total_abs[k] += worth(before | 1u << k).abs - worth(before).abs;
      before |= 1u << k;
    }
    ++orders;
  } while (std::next_permutation(players.begin(), players.end()));
  EXPECT_EQ(shares.orders, orders);
  for (int k = 0; k < int(followed.size()); ++k) {
    const bool plays = playing >> k & 1u;
    const double expected = plays ? double(total[k]) / double(orders) : 0.0;
    const double expected_abs = plays ? double(total_abs[k]) / double(orders) : 0.0;
    EXPECT_NEAR(shares.rules[k].of(Measure::pixels), expected, 1e-6) << shares.rules[k].setting;
    EXPECT_NEAR(shares.rules[k].of(Measure::abs), expected_abs, 1e-6) << shares.rules[k].setting;
  }
}

// With fewer exact players allowed than play, the shares come from sampled orders, each with its
// reverse: still the same players, still adding up to the whole change, and each share the mean
// of the rule's change over those orders, from this test's own renders.
TEST_F(Explain, SampledSharesAverageTheSampledOrdersAndAddUpToTheWholeChange) {
  const ExplainResult r = explain_rules(*scene_, *renderers_, *a_, *b_, {}, nullptr, 6, 2);
  const ExplainShares& shares = r.shares;
  const std::vector<const RuleDescriptor*> followed = followed_rules();
  ASSERT_EQ(shares.rules.size(), followed.size());
  EXPECT_FALSE(shares.exact);
  EXPECT_EQ(shares.orders, 6);
  EXPECT_EQ(shares.players, result_->shares.players);
  EXPECT_NEAR(sum_of_shares(shares, Measure::abs), double(whole_change(r, Measure::abs)), 1e-6);

  const std::uint32_t playing = players_of(shares, followed);
  const ShapleyPlan plan = plan_shapley(playing, 2, 6);  // the sample: seeded, so explain's
  ASSERT_EQ(plan.orders.size(), 6u);
  std::vector<long long> total(followed.size(), 0);
  for (const std::vector<int>& order : plan.orders) {
    std::uint32_t before = 0;
    for (const int k : order) {
      total[k] += drawn_worth(before | 1u << k, *scene_, r.b_frame).pixels -
                  drawn_worth(before, *scene_, r.b_frame).pixels;
      before |= 1u << k;
    }
  }
  for (int k = 0; k < int(followed.size()); ++k) {
    EXPECT_NEAR(shares.rules[k].of(Measure::pixels), double(total[k]) / 6.0, 1e-6)
        << shares.rules[k].setting;
  }
  EXPECT_LT(shares.renders, result_->shares.renders) << "a sample draws fewer subsets than all";
}

TEST_F(Explain, CancellingStopsBeforeTheNextRender) {
  std::atomic<bool> cancel = false;
  int calls = 0;
  const ExplainResult r = explain_rules(
      *scene_, *renderers_, *a_, *b_,
      [&](int, int, std::string_view) {
        if (++calls == 4) cancel = true;  // during B, A's start and the first two steps
      },
      &cancel);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(calls, 4);
  int drawn = 0;
  for (const ExplainStep& step : r.steps) drawn += !step.skipped;
  EXPECT_EQ(drawn, 2);
  EXPECT_TRUE(r.solo.empty());

  // Cancelled before it begins: nothing is drawn.
  calls = 0;
  const ExplainResult none = explain_rules(
      *scene_, *renderers_, *a_, *b_, [&](int, int, std::string_view) { ++calls; }, &cancel);
  EXPECT_TRUE(none.cancelled);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(none.b_frame.width, 0);
}
