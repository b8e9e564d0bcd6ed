// Shapley values: each player's share of what a set of players is worth, whatever the order they
// join in. explain's players are rules (a bit each of a set) and a set's worth is the pixels that
// differ from B with those rules at GL's values. A player's share is the change it makes when it
// joins the players before it, averaged over the orders; the shares add up to the worth of
// everyone less the worth of no one, whether every order is counted or only a sample.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace pipediff {

using PlayerSet = std::uint32_t;  // bit k: player k

struct ShapleyPlan {
  PlayerSet players = 0;
  // Empty when every order counts (worked out through every subset); else the sampled orders,
  // each a list of the players' bits, in pairs of an order and its reverse.
  std::vector<std::vector<int>> orders;

  bool exact() const { return orders.empty(); }
  // How many orders the shares average: n! when exact.
  long long order_count() const;
  // The sets whose worth the shares read: every subset of the players when exact, else each
  // beginning of each order (the empty set included), each once, in increasing order.
  std::vector<PlayerSet> sets() const;
};

// Exact up to `exact_limit` players (2^n sets), else `sampled_orders` random orders rounded up to
// even: each comes with its reverse, which cancels the error of players that interact in pairs.
// The sample is seeded, so a run repeats.
ShapleyPlan plan_shapley(PlayerSet players, int exact_limit, int sampled_orders);

// Each player's share, indexed by bit (0 for a bit that does not play). `worth` is asked only
// about plan.sets().
std::vector<double> shapley_values(const ShapleyPlan& plan,
                                   const std::function<long long(PlayerSet)>& worth);

}  // namespace pipediff
