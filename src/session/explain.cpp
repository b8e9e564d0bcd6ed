// explain's steps, solo effects and notes view, without printing: the command line writes them
// out, the window shows them.
#include "session/explain.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>

#include "pipeline/capabilities.h"
#include "session/shapley.h"

namespace pipediff {
namespace {

bool differs_from_gl(const RuleDescriptor& rule) { return rule.notes_value != rule.gl_value; }

// The side as prepare_side makes it with `--rules notes`: the preset as far as it follows it.
PreparedSide on_notes_rules(const PreparedSide& side) {
  PreparedSide notes = side;
  const RuleRequest fitted = fit_rules("notes", *side.pipeline);
  notes.request.rules = fitted.rules;
  notes.kept_rules = fitted.kept;
  check_request(*side.pipeline, notes.request);
  return notes;
}

// Counts the renders for the progress callback and reads `cancel` before each.
class RenderCounter {
 public:
  RenderCounter(const ExplainProgress& progress, const std::atomic<bool>* cancel, int total)
      : progress_(progress), cancel_(cancel), total_(total) {}

  // Before a render: false once cancelled, so that nothing more is drawn.
  bool next(std::string_view what) {
    if (cancel_ && cancel_->load()) return false;
    if (progress_) progress_(done_, total_, what);
    ++done_;
    return true;
  }
  void add(int renders) { total_ += renders; }
  void finish() const {
    if (progress_) progress_(total_, total_, "done");
  }

 private:
  const ExplainProgress& progress_;
  const std::atomic<bool>* cancel_;
  int total_, done_ = 0;
};

// A's last picture against B: the last step it drew, or the start.
const CompareResult& last_comparison(const ExplainResult& result) {
  for (auto step = result.steps.rbegin(); step != result.steps.rend(); ++step) {
    if (!step->skipped) return step->after;
  }
  return result.start;
}

ExplainResult stopped(ExplainResult result) {
  result.cancelled = true;
  return result;
}

// Each step's rule whatever the order: its Shapley value, from the worth of sets of the rules
// (`players`, a bit each, in table order). The start, the end, each step's rules so far and each
// rule alone are drawn already; `draw_set` draws the others the plan needs. False when cancelled.
bool share_the_change(ExplainResult& result, const std::vector<const RuleDescriptor*>& players,
                      int sampled_orders, int exact_limit, RenderCounter& renders,
                      const std::function<Magnitudes(PlayerSet)>& draw_set) {
  const int followed = int(players.size());
  std::map<PlayerSet, Magnitudes> worth;
  const PlayerSet everyone = followed == 0 ? 0u : (1u << followed) - 1u;
  worth[0] = magnitudes(result.start);
  worth[everyone] = magnitudes(result.final_result);
  PlayerSet so_far = 0, changers = 0;
  int bit = 0;
  for (const ExplainStep& step : result.steps) {
    if (step.skipped) continue;
    so_far |= 1u << bit;
    worth[so_far] = magnitudes(step.after);
    if (step.change.pixels_differing > 0 || result.solo[bit].changes_a) changers |= 1u << bit;
    ++bit;
  }
  for (int k = 0; k < followed; ++k) worth[1u << k] = result.solo[k].against_b;
  // Draws the sets not drawn yet; false when cancelled.
  auto draw_sets = [&](const std::vector<PlayerSet>& sets) {
    std::vector<PlayerSet> missing;
    for (const PlayerSet set : sets) {
      if (!worth.contains(set)) missing.push_back(set);
    }
    renders.add(int(missing.size()));
    for (const PlayerSet set : missing) {
      if (!renders.next("share: " + std::to_string(std::popcount(set)) + " of " +
                        std::to_string(followed) + " rules at GL's value")) {
        return false;
      }
      worth[set] = draw_set(set);
      ++result.shares.renders;
    }
    return true;
  };
  // The rules that changed A's picture play, the rest taken to change nothing: confirmed when the
  // players alone draw the final figure, else every rule plays.
  PlayerSet playing = changers;
  ShapleyPlan plan;
  for (int attempt = 0; attempt < 2; ++attempt) {
    plan = plan_shapley(playing, exact_limit, sampled_orders);
    if (!draw_sets(plan.sets())) return false;  // `playing` among them
    if (worth.at(playing) == worth.at(everyone)) break;
    playing = everyone;
  }
  ExplainShares& shares = result.shares;
  shares.exact = plan.exact();
  shares.orders = plan.order_count();
  for (int k = 0; k < followed; ++k) {
    const std::string setting = players[k]->setting(players[k]->gl_value);
    shares.rules.push_back({players[k]->id, setting, {}});
    if (playing >> k & 1u) shares.players.push_back(setting);
  }
  for (const Measure measure : all_measures) {
    const std::vector<double> share =
        shapley_values(plan, [&](PlayerSet set) { return worth.at(set).of(measure); });
    for (int k = 0; k < followed; ++k) shares.rules[k].change[std::size_t(measure)] = share[k];
  }
  return true;
}

}  // namespace

const Frame& ExplainResult::a_final_frame() const {
  for (auto step = steps.rbegin(); step != steps.rend(); ++step) {
    if (!step->skipped) return step->a_frame;
  }
  return a_start_frame;
}

ExplainResult explain_rules(const Scene& scene, Renderers& renderers, const PreparedSide& a,
                            const PreparedSide& b, const ExplainProgress& progress,
                            const std::atomic<bool>* cancel, int sampled_orders, int exact_limit) {
  const ComparePolicy exact;  // every differing pixel counts
  const PipelineCapabilities& a_pipeline = *a.pipeline;
  const std::string a_name(a_pipeline.pipeline), b_name(b.pipeline->pipeline);
  auto a_follows_gl_value = [&](const RuleDescriptor& rule) {
    return a_pipeline.rules.follows(rule.id, rule.gl_value);
  };
  // The rules as far as A can follow them.
  auto fitted_for_a = [&](const PipelineRules& rules) {
    return fit_rules(RuleSpec{rules, {}}, a_pipeline).rules;
  };
  auto render_a = [&](const PipelineRules& fitted) {
    PreparedSide side = a;
    side.request.rules = fitted;
    return render_side(renderers, side, scene, false);
  };

  // B, A at the start, each step and each rule alone, the subsets the shares need (at most), B
  // on the notes' rules.
  std::vector<const RuleDescriptor*> players;  // the steps' rules A draws
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (differs_from_gl(rule) && a_follows_gl_value(rule)) players.push_back(&rule);
  }
  const int followed = int(players.size());
  // The shares' renders are counted in once the steps and solos have said which rules play.
  RenderCounter renders(progress, cancel, 3 + 2 * followed);
  ExplainResult result;

  if (!renders.next(b_name + ": gl rules")) return stopped(std::move(result));
  result.b_frame = render_side(renderers, b, scene, false);
  if (!renders.next(a_name + ": notes rules")) return stopped(std::move(result));
  result.a_start_frame = render_a(fitted_for_a(notes_rules()));
  result.start = compare(result.a_start_frame, result.b_frame, exact);

  // The steps, in the rule table's order, each on top of the ones before it.
  PipelineRules rules = notes_rules();
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (!differs_from_gl(rule)) continue;
    ExplainStep step;
    step.rule = rule.id;
    step.setting = rule.setting(rule.gl_value);
    if (!a_follows_gl_value(rule)) {
      step.skipped = true;
      step.skip_reason = a_name + " cannot follow it yet";
      result.steps.push_back(std::move(step));
      continue;
    }
    if (!renders.next("step: " + step.setting)) return stopped(std::move(result));
    rule.set(rules, rule.gl_value);
    step.rules = fitted_for_a(rules);
    step.a_frame = render_a(step.rules);
    step.after = compare(step.a_frame, result.b_frame, exact);
    step.change = compare(result.a_final_frame(), step.a_frame, exact);
    step.change_in = magnitudes(step.after) - magnitudes(last_comparison(result));
    result.sum_of_changes = result.sum_of_changes + step.change_in;
    result.steps.push_back(std::move(step));
  }
  result.final_result = last_comparison(result);
  result.telescopes =
      magnitudes(result.start) + result.sum_of_changes == magnitudes(result.final_result);

  // Each rule alone, from the notes' values.
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (!differs_from_gl(rule) || !a_follows_gl_value(rule)) continue;
    const std::string setting = rule.setting(rule.gl_value);
    if (!renders.next("alone: " + setting)) return stopped(std::move(result));
    PipelineRules alone = notes_rules();
    rule.set(alone, rule.gl_value);
    const Frame alone_frame = render_a(fitted_for_a(alone));
    const Magnitudes against_b = magnitudes(compare(alone_frame, result.b_frame, exact));
    result.solo.push_back({rule.id, setting, against_b, against_b - magnitudes(result.start),
                           alone_frame.colour != result.a_start_frame.colour});
  }

  // sampled_orders 0: no shares (explain --share-orders 0, for a scene whose renders are slow).
  if (sampled_orders > 0) {
    // A with a set of the rules at GL's values and the rest at the notes', against B.
    auto draw_set = [&](PlayerSet set) {
      PipelineRules rules = notes_rules();
      for (int k = 0; k < followed; ++k) {
        if (set >> k & 1u) players[k]->set(rules, players[k]->gl_value);
      }
      return magnitudes(compare(render_a(fitted_for_a(rules)), result.b_frame, exact));
    };
    if (!share_the_change(result, players, sampled_orders, exact_limit, renders, draw_set))
      return stopped(std::move(result));
  }

  // The second view: both sides on the notes' values wherever B can follow. A's picture is the
  // start's: a renderer draws the same picture for the same request (the telescoping rests on
  // it too).
  const PreparedSide b_notes = on_notes_rules(b);
  if (!renders.next(b_name + ": notes rules")) return stopped(std::move(result));
  result.notes_view = {
      describe_rules(b_notes.request.rules), b_notes.kept_rules,
      compare(result.a_start_frame, render_side(renderers, b_notes, scene, false), exact)};
  renders.finish();
  return result;
}

}  // namespace pipediff
