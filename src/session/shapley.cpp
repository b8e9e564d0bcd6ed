// Shapley values over every order or sampled ones (shapley.h).
#include "session/shapley.h"

#include <algorithm>
#include <bit>
#include <random>

namespace pipediff {
namespace {

constexpr int max_players = 32;

}  // namespace

long long ShapleyPlan::order_count() const {
  if (!exact()) return (long long)orders.size();
  long long count = 1;
  for (int i = 2; i <= std::popcount(players); ++i) count *= i;
  return count;
}

std::vector<PlayerSet> ShapleyPlan::sets() const {
  std::vector<PlayerSet> sets;
  if (exact()) {
    for (PlayerSet set = players;; set = (set - 1) & players) {
      sets.push_back(set);
      if (set == 0) break;
    }
    std::reverse(sets.begin(), sets.end());
    return sets;
  }
  sets.push_back(0);
  for (const std::vector<int>& order : orders) {
    PlayerSet before = 0;
    for (const int k : order) sets.push_back(before |= 1u << k);
  }
  std::sort(sets.begin(), sets.end());
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  return sets;
}

ShapleyPlan plan_shapley(PlayerSet players, int exact_limit, int sampled_orders) {
  ShapleyPlan plan;
  plan.players = players;
  if (std::popcount(players) <= exact_limit) return plan;
  std::vector<int> order;
  for (int k = 0; k < max_players; ++k) {
    if (players >> k & 1u) order.push_back(k);
  }
  std::mt19937 random(20261218);
  for (int pair = 0; pair < std::max(1, (sampled_orders + 1) / 2); ++pair) {
    std::shuffle(order.begin(), order.end(), random);
    plan.orders.push_back(order);
    plan.orders.emplace_back(order.rbegin(), order.rend());
  }
  return plan;
}

std::vector<double> shapley_values(const ShapleyPlan& plan,
                                   const std::function<long long(PlayerSet)>& worth) {
  std::vector<double> share(max_players, 0.0);
  if (plan.exact()) {
    // Each set S without k weighs |S|! (n - |S| - 1)! / n!: the fraction of the orders in which
    // exactly S comes before k.
    const int n = std::popcount(plan.players);
    std::vector<double> factorial(n + 1, 1.0);
    for (int i = 1; i <= n; ++i) factorial[i] = factorial[i - 1] * i;
    for (const PlayerSet set : plan.sets()) {
      const int size = std::popcount(set);
      for (int k = 0; k < max_players; ++k) {
        if (!(plan.players >> k & 1u) || (set >> k & 1u)) continue;
        const double weight = factorial[size] * factorial[n - size - 1] / factorial[n];
        share[k] += weight * double(worth(set | 1u << k) - worth(set));
      }
    }
    return share;
  }
  std::vector<long long> total(max_players, 0);
  for (const std::vector<int>& order : plan.orders) {
    PlayerSet before = 0;
    for (const int k : order) {
      total[k] += worth(before | 1u << k) - worth(before);
      before |= 1u << k;
    }
  }
  for (int k = 0; k < max_players; ++k) share[k] = double(total[k]) / double(plan.orders.size());
  return share;
}

}  // namespace pipediff
