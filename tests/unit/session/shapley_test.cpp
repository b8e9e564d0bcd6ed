// Shapley values (session/shapley.h) on games whose shares are known by hand or by the
// definition: every order of the players, each player's change when it joins those before it.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <numeric>
#include <set>
#include <vector>

#include "session/shapley.h"

using namespace pipediff;

namespace {

// Each player's change when it joins, averaged over every order of the players: the definition,
// apart from shapley_values' subset weights.
std::vector<double> over_every_order(PlayerSet players, long long (*worth)(PlayerSet)) {
  std::vector<int> order;
  for (int k = 0; k < 32; ++k) {
    if (players >> k & 1u) order.push_back(k);
  }
  std::vector<double> total(32, 0.0);
  long long orders = 0;
  do {
    PlayerSet before = 0;
    for (const int k : order) {
      total[k] += double(worth(before | 1u << k) - worth(before));
      before |= 1u << k;
    }
    ++orders;
  } while (std::next_permutation(order.begin(), order.end()));
  for (double& t : total) t /= double(orders);
  return total;
}

// A game of three, worked by hand: phi_0 = 10/3 + 20/6 + 20/6 + 40/3 = 70/3, phi_1 = 20/3 + 30/6
// + 30/6 + 50/3 = 100/3, phi_2 = 30/3 + 40/6 + 40/6 + 60/3 = 130/3; they add up to v(all) = 100.
long long three(PlayerSet set) {
  static const long long worth[8] = {0, 10, 20, 40, 30, 50, 60, 100};  // by bits 0, 1, 2
  return worth[set];
}

// Twelve players (bits 0 to 13 less 3 and 7), each worth its bit index plus one, and a pair
// (bits 2 and 9) worth 40 more together: the pair's shares are 3 + 20 and 10 + 20.
constexpr PlayerSet twelve = 0x3fffu & ~(1u << 3) & ~(1u << 7);
long long additive_and_a_pair(PlayerSet set) {
  long long worth = 0;
  for (int k = 0; k < 32; ++k) {
    if (set >> k & 1u) worth += k + 1;
  }
  if ((set >> 2 & 1u) && (set >> 9 & 1u)) worth += 40;
  return worth;
}

// No structure at all: any figure for any set.
long long scrambled(PlayerSet set) {
  std::uint64_t h = set * 0x9e3779b97f4a7c15ull;
  h ^= h >> 29;
  return (long long)(h % 100000) - 50000;
}

}  // namespace

TEST(Shapley, ExactSharesOfAGameWorkedByHand) {
  const ShapleyPlan plan = plan_shapley(0b111, 8, 16);
  ASSERT_TRUE(plan.exact());
  EXPECT_EQ(plan.order_count(), 6);
  EXPECT_EQ(plan.sets(), (std::vector<PlayerSet>{0, 1, 2, 3, 4, 5, 6, 7}));
  const std::vector<double> share = shapley_values(plan, three);
  EXPECT_NEAR(share[0], 70.0 / 3.0, 1e-9);
  EXPECT_NEAR(share[1], 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(share[2], 130.0 / 3.0, 1e-9);
  for (int k = 3; k < 32; ++k) EXPECT_EQ(share[k], 0.0) << k;
}

TEST(Shapley, ExactSharesAreTheMeanOverEveryOrder) {
  const PlayerSet players = 0b1011001u;  // four players, not the lowest bits
  const ShapleyPlan plan = plan_shapley(players, 8, 16);
  ASSERT_TRUE(plan.exact());
  EXPECT_EQ(plan.order_count(), 24);
  const std::vector<double> share = shapley_values(plan, scrambled);
  const std::vector<double> expected = over_every_order(players, scrambled);
  for (int k = 0; k < 32; ++k) EXPECT_NEAR(share[k], expected[k], 1e-6) << k;
}

TEST(Shapley, MorePlayersThanTheLimitAreSampledInOrdersAndTheirReverses) {
  const ShapleyPlan plan = plan_shapley(twelve, 8, 7);
  ASSERT_FALSE(plan.exact());
  ASSERT_EQ(plan.orders.size(), 8u) << "7 orders rounded up to 4 pairs";
  EXPECT_EQ(plan.order_count(), 8);
  std::vector<int> bits;
  for (int k = 0; k < 32; ++k) {
    if (twelve >> k & 1u) bits.push_back(k);
  }
  std::set<std::vector<int>> distinct;
  for (std::size_t i = 0; i < plan.orders.size(); ++i) {
    std::vector<int> sorted = plan.orders[i];
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, bits) << "order " << i << " is an order of the players";
    distinct.insert(plan.orders[i]);
    if (i % 2 == 1) {
      EXPECT_TRUE(
          std::equal(plan.orders[i].begin(), plan.orders[i].end(), plan.orders[i - 1].rbegin()))
          << "order " << i << " reverses the one before it";
    }
  }
  EXPECT_EQ(distinct.size(), plan.orders.size());
  // Seeded: the same plan again.
  EXPECT_EQ(plan_shapley(twelve, 8, 7).orders, plan.orders);
  // The sets read: no one, then each beginning of each order, each once.
  const std::vector<PlayerSet> sets = plan.sets();
  EXPECT_TRUE(std::is_sorted(sets.begin(), sets.end()));
  EXPECT_EQ(std::adjacent_find(sets.begin(), sets.end()), sets.end());
  EXPECT_EQ(sets.front(), 0u);
  EXPECT_EQ(sets.back(), twelve);
  EXPECT_LE(sets.size(), 1 + 8 * bits.size());
}

TEST(Shapley, SampledSharesAskOnlyThePlannedSetsAndAddUpToTheWholeChange) {
  const ShapleyPlan plan = plan_shapley(twelve, 8, 16);
  const std::vector<PlayerSet> planned = plan.sets();
  std::vector<PlayerSet> seen;
  const std::vector<double> share = shapley_values(plan, [&](PlayerSet set) {
    seen.push_back(set);
    return scrambled(set);
  });
  for (const PlayerSet set : seen)
    EXPECT_TRUE(std::binary_search(planned.begin(), planned.end(), set)) << set;
  const double sum = std::accumulate(share.begin(), share.end(), 0.0);
  EXPECT_NEAR(sum, double(scrambled(twelve) - scrambled(0)), 1e-6);
  for (int k = 0; k < 32; ++k) {
    if (!(twelve >> k & 1u)) EXPECT_EQ(share[k], 0.0) << k;
  }
}

// An order and its reverse put each of two players first once, so a game of single players and
// pairs is shared exactly even from a sample.
TEST(Shapley, SampledPairsOfOrdersShareAGameOfPairsExactly) {
  const std::vector<double> share = shapley_values(plan_shapley(twelve, 8, 2), additive_and_a_pair);
  for (int k = 0; k < 32; ++k) {
    const double expected = !(twelve >> k & 1u) ? 0.0 : k == 2 || k == 9 ? k + 1 + 20.0 : k + 1;
    EXPECT_NEAR(share[k], expected, 1e-9) << k;
  }
}
