// The group-decomposition bound (group_bound.hpp): odd cycles that the LP and clique cuts
// cannot close, the groups it forms, and validity against brute force.
#include "group_bound.hpp"
#include "lp_relaxation.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/rng.hpp"
#include "set_packing.hpp"
#include "wdp_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace mrta::allocation {
namespace {

// Two five-cycles: in each, agent i of the cycle bids 10 on tasks {i, i+1 mod 5} of its own
// five. At most two of a cycle's bundles are disjoint (optimum 40 in all), while the LP takes
// every bundle at 1/2 (50); every clique is a pair of neighbours, which x = 1/2 never
// violates, so clique cuts leave the LP at 50.
WdpProblem two_five_cycles() {
  WdpProblem p{10, 10, {}};
  for (int cycle = 0; cycle < 2; ++cycle) {
    for (int i = 0; i < 5; ++i)
      p.columns.push_back(WdpColumn{cycle * 5 + i, {cycle * 5 + i, cycle * 5 + (i + 1) % 5}, 10.0});
  }
  return p;
}

TEST(GroupBound, ClosesOddCyclesThatTheLpSplits) {
  const WdpProblem p = two_five_cycles();
  const ColumnPool pool = fixtures::pool_of_all(p);
  const std::vector<double> half(pool.value.size(), 0.5);
  EXPECT_EQ(conflict_groups(pool, half, 8), (std::vector<std::vector<int>>{{0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}}));
  const GroupBound g = group_bound(pool, half, {}, {}, GroupBoundDef{8, 200}, 1000000, fixtures::never);
  EXPECT_TRUE(g.converged);
  EXPECT_NEAR(g.bound, 40.0, 1e-9);
  EXPECT_TRUE(is_packing(p, g.packing));
  EXPECT_NEAR(packing_value(p, g.packing), 40.0, 1e-9);
  EXPECT_GT(g.work, 0);
  // Groups of two cannot see a cycle: their bound stays above the optimum.
  const GroupBound pairs = group_bound(pool, half, {}, {}, GroupBoundDef{2, 200}, 1000000, fixtures::never);
  EXPECT_GT(pairs.bound, 40.0 + 1e-6);
  EXPECT_LE(pairs.bound, 50.0 + 1e-9);
  // No budget: no search, no bound.
  const GroupBound none = group_bound(pool, half, {}, {}, GroupBoundDef{8, 200}, 0, fixtures::never);
  EXPECT_EQ(none.work, 0);
  EXPECT_EQ(none.bound, std::numeric_limits<double>::infinity());
}

// A deadline that passes stops the bound between rounds (before the first, or after one);
// what it returns is still a bound.
TEST(GroupBound, StopsAtTheDeadlineWithAValidBound) {
  const WdpProblem p = two_five_cycles();
  const ColumnPool pool = fixtures::pool_of_all(p);
  const std::vector<double> half(pool.value.size(), 0.5);
  const GroupBound at_once = group_bound(pool, half, {}, {}, GroupBoundDef{8, 200}, 1000000, [] { return true; });
  EXPECT_EQ(at_once.iterations, 0);
  EXPECT_EQ(at_once.work, 0);
  int calls = 0;
  const GroupBound later = group_bound(pool, half, {}, {}, GroupBoundDef{8, 200}, 1000000, [&] { return ++calls > 1; });
  EXPECT_EQ(later.iterations, 1);
  EXPECT_GE(later.bound, 40.0 - 1e-9);
  EXPECT_FALSE(later.converged);
}

TEST(GroupBound, GroupsMergeTheHeaviestConflictsFirst) {
  // Agents 0-1 share task 0 at x 0.5 each; 1-2 share task 1 at x 0.3; 3 stands alone.
  const WdpProblem p{4, 3, {{0, {0}, 1.0}, {1, {0, 1}, 1.0}, {2, {1}, 1.0}, {3, {2}, 1.0}}};
  const ColumnPool pool = fixtures::pool_of_all(p);
  const std::vector<double> x{0.5, 0.5, 0.3, 1.0};
  EXPECT_EQ(conflict_groups(pool, x, 2), (std::vector<std::vector<int>>{{0, 1}, {2}, {3}}));
  EXPECT_EQ(conflict_groups(pool, x, 3), (std::vector<std::vector<int>>{{0, 1, 2}, {3}}));
  EXPECT_EQ(conflict_groups(pool, x, 1), (std::vector<std::vector<int>>{{0}, {1}, {2}, {3}}));
}

// On random rounds, from arbitrary fractional x and any budget (a search cut short bounds
// its group loosely): the bound is never below the optimum and the packing is a packing;
// with groups as large as the round and the budget to finish, the bound is the optimum.
TEST(GroupBound, NeverBelowTheOptimumAndExactForOneGroup) {
  Rng rng(404);
  for (int i = 0; i < 80; ++i) {
    const WdpProblem p = fixtures::small_random_round(rng, 5, 8, 5, 50);
    const int agents = p.agents;
    const double optimum = fixtures::brute_force_optimum(p);
    const ColumnPool pool = fixtures::pool_of_all(p);
    std::vector<double> x(pool.value.size());
    for (double& v : x) v = static_cast<double>(rng.below(4)) / 4.0;
    // Any prices may start it (those below 0 count as 0: U needs prices >= 0).
    std::vector<double> start(static_cast<std::size_t>(pool.tasks));
    for (double& v : start) v = static_cast<double>(rng.below(40)) / 4.0 - 2.0;
    for (int group : {1, 2, agents}) {
      for (std::int64_t budget : {1, 5, 50, 100000}) {
        for (const GroupBoundDef& def : {GroupBoundDef{group, 200}, GroupBoundDef{group, 200, 3, 0.5}}) {
          for (const std::vector<double>& from : {std::vector<double>{}, start}) {
            const GroupBound g = group_bound(pool, x, from, {}, def, budget, fixtures::never);
            EXPECT_GE(g.bound, optimum - 1e-9) << "instance " << i << " group " << group << " budget " << budget;
            EXPECT_LE(g.work, budget) << "instance " << i << " group " << group << " budget " << budget;
            EXPECT_TRUE(is_packing(p, g.packing)) << "instance " << i;
            EXPECT_LE(packing_value(p, g.packing), optimum + 1e-9) << "instance " << i;
          }
        }
      }
    }
    // With every column in x, agents that could conflict share a group: groups are the
    // components of the conflict graph, which decompose the round exactly.
    const std::vector<double> all(pool.value.size(), 1.0);
    for (const GroupBoundDef& def : {GroupBoundDef{agents, 500}, GroupBoundDef{agents, 500, 3, 0.5}}) {
      const GroupBound whole = group_bound(pool, all, start, {}, def, 10000000, fixtures::never);
      EXPECT_TRUE(whole.converged) << "instance " << i;
      EXPECT_NEAR(whole.bound, optimum, 1e-6) << "instance " << i;
      EXPECT_NEAR(packing_value(p, whole.packing), optimum, 1e-6) << "instance " << i;
    }
  }
}

// A gap tolerance ends the column generation once the bound is within it of the best
// packing: the two five-cycles with one agent idle in the incumbent (30 of 40) and the LP at
// 50. A tolerance of 0.45 is met by the first bound (at most 50: (50 - 30) / 50 = 0.4);
// one of 0.2 needs the bound to fall to 37.5 or the packing to rise, and it still ends valid.
TEST(GroupBound, AGapToleranceStopsWithinIt) {
  const WdpProblem p = two_five_cycles();
  const ColumnPool pool = fixtures::pool_of_all(p);
  const std::vector<double> half(pool.value.size(), 0.5);
  const std::vector<double> prices(10, 5.0);  // the LP's duals: 5 a task
  const std::vector<int> incumbent{0, 2, 5};  // 30: two bundles of the first cycle, one of the second
  GroupBoundDef def{8, 200};
  const GroupBound full = group_bound(pool, half, prices, incumbent, def, 1000000, fixtures::never);
  ASSERT_TRUE(full.converged);
  EXPECT_NEAR(full.bound, 40.0, 1e-9);
  def.gap = 0.45;
  const GroupBound loose = group_bound(pool, half, prices, incumbent, def, 1000000, fixtures::never);
  EXPECT_EQ(loose.iterations, 0);  // the bound at the start prices is within it
  EXPECT_GE(loose.bound, 40.0 - 1e-9);
  EXPECT_LE(loose.bound - packing_value(p, loose.packing), 0.45 * loose.bound + 1e-9);
  def.gap = 0.2;
  const GroupBound tight = group_bound(pool, half, prices, incumbent, def, 1000000, fixtures::never);
  EXPECT_GE(tight.bound, 40.0 - 1e-9);
  EXPECT_LE(tight.bound - packing_value(p, tight.packing), 0.2 * tight.bound + 1e-9);
  EXPECT_LE(tight.iterations, full.iterations);
  EXPECT_LE(tight.work, full.work);
}

// Through the exact solver: four seven-cycles of agents (agent i of a cycle bids on its tasks
// {i, i+1} and, for less, on {i} alone). The LP splits every cycle, the 28 agents are too
// many for the search to finish in its share of the budget, and cluster moves end early
// (each agent's related agents are its two neighbours); what is left goes to the group
// bound, which is exact on every cycle (groups of 7), so the round ends proved optimal.
TEST(GroupBound, ClosesARoundThatTheLpAndItsCutsCannot) {
  Rng rng(7);
  WdpProblem p{28, 28, {}};
  double optimum = 0.0;
  for (int cycle = 0; cycle < 4; ++cycle) {
    WdpProblem one{7, 7, {}};
    for (int i = 0; i < 7; ++i) {
      const double pair = 10.0 + static_cast<double>(rng.below(100)) / 100.0;
      const double single = 4.0 + static_cast<double>(rng.below(100)) / 100.0;
      one.columns.push_back(WdpColumn{i, {i, (i + 1) % 7}, pair});
      one.columns.push_back(WdpColumn{i, {i}, single});
      p.columns.push_back(WdpColumn{cycle * 7 + i, {cycle * 7 + i, cycle * 7 + (i + 1) % 7}, pair});
      p.columns.push_back(WdpColumn{cycle * 7 + i, {cycle * 7 + i}, single});
    }
    optimum += fixtures::brute_force_optimum(one);
  }
  const std::int64_t budget = 400000;
  const SolveResult r = make_solver("exact", SolverDef{.budget = budget, .stop = {}})->solve(p);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_NEAR(r.objective, optimum, 1e-9);
  EXPECT_NEAR(r.bound, optimum, 1e-6);
  EXPECT_LE(r.nodes, budget + 2);
  // The LP with clique cuts stays above the optimum (each seven-cycle splits); the group
  // bound from its solution closes the gap. (The exact solver sends a round of two columns an
  // agent to its LP branch and bound, lp_branch.hpp, which proves it too.)
  const ColumnPool pool = fixtures::pool_of_all(p);
  const LpSolution lp =
      solve_lp_relaxation(pool, LpDef{100000, 10, 1500, CliqueDef{0.02, 100, 300}, false, std::nullopt});
  ASSERT_TRUE(lp.solved);
  EXPECT_GT(lp.bound, optimum + 1e-6);
  const GroupBound g =
      group_bound(lp.pool, lp.x, lp.prices, {}, GroupBoundDef{8, 200, 1000, 0.5}, 1000000, fixtures::never);
  EXPECT_TRUE(g.converged);
  EXPECT_NEAR(g.bound, optimum, 1e-6);
  EXPECT_NEAR(packing_value(p,
                            [&] {
                              std::vector<int> chosen;
                              for (int c : g.packing) chosen.push_back(pool.original[static_cast<std::size_t>(c)]);
                              std::sort(chosen.begin(), chosen.end());
                              return chosen;
                            }()),
              optimum, 1e-9);
}

}  // namespace
}  // namespace mrta::allocation
