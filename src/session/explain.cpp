// explain's steps, solo effects and notes view, without printing: the command line writes them
// out, the window shows them.
#include "session/explain.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <utility>

#include "pipeline/capabilities.h"

namespace pipediff {
namespace {

long long signed_change(std::size_t after, std::size_t before) {
  return (long long)after - (long long)before;
}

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

// The orders the shares average over the players (bit indices): none listed when every order
// counts (every subset is drawn instead), else `sampled` random orders, in pairs of an order and
// its reverse (which cancels the error of rules that interact in pairs), seeded so that a run
// repeats.
std::vector<std::vector<int>> sampled_share_orders(const std::vector<int>& players, int sampled) {
  std::vector<std::vector<int>> orders;
  if (int(players.size()) <= ExplainShares::exact_limit) return orders;
  std::mt19937 random(20261218);
  std::vector<int> order = players;
  for (int pair = 0; pair < std::max(1, (sampled + 1) / 2); ++pair) {
    std::shuffle(order.begin(), order.end(), random);
    orders.push_back(order);
    orders.emplace_back(order.rbegin(), order.rend());
  }
  return orders;
}

// The sets of players whose worth the shares read: every subset of them, or each beginning of
// each order.
std::vector<std::uint32_t> share_sets(std::uint32_t players,
                                      const std::vector<std::vector<int>>& orders) {
  std::vector<std::uint32_t> sets;
  if (orders.empty()) {
    for (std::uint32_t set = players;; set = (set - 1) & players) {
      sets.push_back(set);
      if (set == 0) break;
    }
    return sets;
  }
  sets.push_back(0);
  for (const std::vector<int>& order : orders) {
    std::uint32_t before = 0;
    for (const int k : order) sets.push_back(before |= 1u << k);
  }
  std::sort(sets.begin(), sets.end());
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  return sets;
}

// Each player's share from the worth of the sets share_sets listed, indexed by bit: over every
// order, through the subsets (each S before k weighted |S|! (n - |S| - 1)! / n!, the fraction of
// the orders in which exactly S comes before k), or over the sampled orders.
std::vector<double> shapley_values(std::uint32_t players,
                                   const std::vector<std::vector<int>>& orders,
                                   const std::map<std::uint32_t, std::size_t>& worth) {
  std::vector<double> share(32, 0.0);
  auto worth_of = [&](std::uint32_t set) { return (long long)worth.at(set); };
  if (orders.empty()) {
    const int n = std::popcount(players);
    std::vector<double> factorial(n + 1, 1.0);
    for (int i = 1; i <= n; ++i) factorial[i] = factorial[i - 1] * i;
    for (const std::uint32_t set : share_sets(players, orders)) {
      for (int k = 0; k < 32; ++k) {
        if (!(players >> k & 1u) || (set >> k & 1u)) continue;
        const int size = std::popcount(set);
        const double weight = factorial[size] * factorial[n - size - 1] / factorial[n];
        share[k] += weight * double(worth_of(set | 1u << k) - worth_of(set));
      }
    }
    return share;
  }
  std::vector<long long> total(32, 0);
  for (const std::vector<int>& order : orders) {
    std::uint32_t before = 0;
    for (const int k : order) {
      total[k] += worth_of(before | 1u << k) - worth_of(before);
      before |= 1u << k;
    }
  }
  for (int k = 0; k < 32; ++k) share[k] = double(total[k]) / double(orders.size());
  return share;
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
                            const std::atomic<bool>* cancel, int sampled_orders) {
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
    step.change_in_differing =
        signed_change(step.after.pixels_differing, last_comparison(result).pixels_differing);
    result.sum_of_changes += step.change_in_differing;
    result.steps.push_back(std::move(step));
  }
  result.final_result = last_comparison(result);
  result.telescopes = (long long)result.start.pixels_differing + result.sum_of_changes ==
                      (long long)result.final_result.pixels_differing;

  // Each rule alone, from the notes' values.
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (!differs_from_gl(rule) || !a_follows_gl_value(rule)) continue;
    const std::string setting = rule.setting(rule.gl_value);
    if (!renders.next("alone: " + setting)) return stopped(std::move(result));
    PipelineRules alone = notes_rules();
    rule.set(alone, rule.gl_value);
    const Frame alone_frame = render_a(fitted_for_a(alone));
    const CompareResult r = compare(alone_frame, result.b_frame, exact);
    result.solo.push_back({rule.id, setting, r.pixels_differing,
                           signed_change(r.pixels_differing, result.start.pixels_differing),
                           alone_frame.colour != result.a_start_frame.colour});
  }

  // sampled_orders 0: no shares (explain --share-orders 0, for a scene whose renders are slow).
  if (sampled_orders > 0) {
    // Each step's rule whatever the order: its Shapley value, from the worth of sets of the rules
    // (a bit each, in table order). The start, the end, each step's rules so far and each rule
    // alone are drawn already.
    std::map<std::uint32_t, std::size_t> worth;
    const std::uint32_t everyone = followed == 0 ? 0u : (1u << followed) - 1u;
    worth[0] = result.start.pixels_differing;
    worth[everyone] = result.final_result.pixels_differing;
    std::uint32_t so_far = 0, changers = 0;
    int bit = 0;
    for (const ExplainStep& step : result.steps) {
      if (step.skipped) continue;
      so_far |= 1u << bit;
      worth[so_far] = step.after.pixels_differing;
      if (step.change.pixels_differing > 0 || result.solo[bit].changes_a) changers |= 1u << bit;
      ++bit;
    }
    for (int k = 0; k < followed; ++k) worth[1u << k] = result.solo[k].differing;
    // Draws the sets not drawn yet; false when cancelled.
    auto draw_sets = [&](const std::vector<std::uint32_t>& sets) {
      std::vector<std::uint32_t> missing;
      for (const std::uint32_t set : sets) {
        if (!worth.contains(set)) missing.push_back(set);
      }
      renders.add(int(missing.size()));
      for (const std::uint32_t set : missing) {
        if (!renders.next("share: " + std::to_string(std::popcount(set)) + " of " +
                          std::to_string(followed) + " rules at GL's value")) {
          return false;
        }
        PipelineRules rules = notes_rules();
        for (int k = 0; k < followed; ++k) {
          if (set >> k & 1u) players[k]->set(rules, players[k]->gl_value);
        }
        worth[set] = compare(render_a(fitted_for_a(rules)), result.b_frame, exact).pixels_differing;
        ++result.shares.renders;
      }
      return true;
    };
    // The rules that changed A's picture play, the rest taken to change nothing: confirmed when the
    // players alone draw the final figure, else every rule plays.
    std::uint32_t playing = changers;
    std::vector<std::vector<int>> orders;
    for (int attempt = 0; attempt < 2; ++attempt) {
      std::vector<int> bits;
      for (int k = 0; k < followed; ++k) {
        if (playing >> k & 1u) bits.push_back(k);
      }
      orders = sampled_share_orders(bits, sampled_orders);
      std::vector<std::uint32_t> sets = share_sets(playing, orders);
      sets.push_back(playing);
      if (!draw_sets(sets)) return stopped(std::move(result));
      if (worth.at(playing) == worth.at(everyone)) break;
      playing = everyone;
    }
    const std::vector<double> share = shapley_values(playing, orders, worth);
    ExplainShares& shares = result.shares;
    shares.exact = orders.empty();
    shares.orders = (long long)orders.size();
    if (shares.exact) {
      shares.orders = 1;
      for (int i = 2; i <= std::popcount(playing); ++i) shares.orders *= i;
    }
    for (int k = 0; k < followed; ++k) {
      const std::string setting = players[k]->setting(players[k]->gl_value);
      shares.rules.push_back({players[k]->id, setting, share[k]});
      if (playing >> k & 1u) shares.players.push_back(setting);
    }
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
