// Clique cuts and the LP root of the exact winner solver (clique_cuts.hpp, lp_relaxation.hpp).
#include "clique_cuts.hpp"
#include "lp_relaxation.hpp"
#include "set_packing.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace mrta::allocation {
namespace {

// Three agents, each with one bundle of two of the three tasks: every two bundles share a
// task, so at most one is chosen (optimum 10), while the LP takes each at 1/2 (15). A fourth
// agent's bundle of all three tasks (value 1) conflicts with all of them.
WdpProblem triangle() {
  return WdpProblem{4, 3, {{0, {0, 1}, 10.0}, {1, {1, 2}, 10.0}, {2, {0, 2}, 10.0}, {3, {0, 1, 2}, 1.0}}};
}

ColumnPool pool_of(const WdpProblem& p) {
  std::vector<int> all(p.columns.size());
  std::iota(all.begin(), all.end(), 0);
  return make_pool(p, all);
}

TEST(CliqueCuts, FindsTheOddCycleAndLiftsItWithTheColumnOutsideTheLp) {
  const ColumnPool pool = pool_of(triangle());
  const std::vector<double> x{0.5, 0.5, 0.5, 0.0};
  const std::vector<double> reduced{0.0, 0.0, 0.0, 4.0};
  EXPECT_EQ(violated_cliques(pool, x, reduced, CliqueDef{}), (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
  // Without room to lift, the clique of the three fractional columns alone.
  EXPECT_EQ(violated_cliques(pool, x, reduced, CliqueDef{0.02, 100, 0}), (std::vector<std::vector<int>>{{0, 1, 2}}));
}

TEST(CliqueCuts, KeepsOnlyViolatedCliques) {
  const ColumnPool pool = pool_of(triangle());
  const std::vector<double> reduced(4, 0.0);
  // Sums of 1 (a third each) and 1.015 (under the 0.02 threshold) are not cut.
  EXPECT_TRUE(violated_cliques(pool, {1.0 / 3, 1.0 / 3, 1.0 / 3, 0.0}, reduced, CliqueDef{}).empty());
  EXPECT_TRUE(violated_cliques(pool, {0.34, 0.34, 0.335, 0.0}, reduced, CliqueDef{}).empty());
  EXPECT_EQ(violated_cliques(pool, {0.34, 0.34, 0.335, 0.0}, reduced, CliqueDef{0.01, 100, 300}).size(), 1u);
}

TEST(CliqueCuts, RowsBecomeTasksAfterTheLast) {
  const ColumnPool pool = pool_of(triangle());
  const ColumnPool cut = with_rows(pool, {{0, 1, 2}, {1, 3}});
  EXPECT_EQ(cut.tasks, 5);
  EXPECT_EQ(cut.words, 1);
  EXPECT_EQ(std::vector<int>(cut.tasks_of(0).begin(), cut.tasks_of(0).end()), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(std::vector<int>(cut.tasks_of(1).begin(), cut.tasks_of(1).end()), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(std::vector<int>(cut.tasks_of(3).begin(), cut.tasks_of(3).end()), (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(cut.mask(1)[0], 0b11110u);
  EXPECT_EQ(cut.value, pool.value);
  EXPECT_EQ(cut.by_agent, pool.by_agent);
}

TEST(LpRoot, CutsCloseTheTriangleAndTheDiveFindsTheOptimum) {
  const ColumnPool pool = pool_of(triangle());
  LpDef plain;
  const LpSolution lp = solve_lp_relaxation(pool, plain);
  ASSERT_TRUE(lp.solved);
  EXPECT_NEAR(lp.bound, 15.0, 1e-6);
  EXPECT_EQ(lp.cuts, 0);
  EXPECT_TRUE(lp.dive.empty());

  LpDef cut{100000, 5, 100000, CliqueDef{}, true, std::nullopt};
  const LpSolution tight = solve_lp_relaxation(pool, cut);
  ASSERT_TRUE(tight.solved);
  EXPECT_EQ(tight.cuts, 1);
  EXPECT_EQ(tight.pool.tasks, 4);
  EXPECT_NEAR(tight.bound, 10.0, 1e-6);  // the optimum: nothing left to search
  ASSERT_EQ(tight.dive.size(), 1u);
  EXPECT_DOUBLE_EQ(pool.value[static_cast<std::size_t>(tight.dive[0])], 10.0);
}

// Column generation reaches the LP optimum over every column: on a pool whose best columns
// for each agent (by value) are not those of the optimum, the bound is still the LP's.
TEST(LpRoot, ColumnGenerationPricesEveryColumn) {
  // Agent 0: 40 single-task bundles on task 0 worth 10..49, then {1} worth 5; agent 1: task 0
  // worth 60. The LP optimum gives task 0 to agent 1 and task 1 to agent 0 (65), with agent 0's
  // {1} outside its 30 most valuable columns.
  WdpProblem p{2, 2, {}};
  for (int k = 0; k < 40; ++k) p.columns.push_back({0, {0}, 10.0 + k});
  p.columns.push_back({0, {1}, 5.0});
  p.columns.push_back({1, {0}, 60.0});
  const LpSolution lp = solve_lp_relaxation(pool_of(p), LpDef{});
  ASSERT_TRUE(lp.solved);
  EXPECT_NEAR(lp.bound, 65.0, 1e-6);
  EXPECT_NEAR(lp.x[40], 1.0, 1e-9);
  EXPECT_NEAR(lp.x[41], 1.0, 1e-9);
}

}  // namespace
}  // namespace mrta::allocation
