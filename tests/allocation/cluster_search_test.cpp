// Cluster moves over a packing (cluster_search.hpp): a crowded chain that one-agent moves
// cannot fix, whole-round clusters against brute force, the budget and the relatedness order.
#include "cluster_search.hpp"
#include "local_search.hpp"
#include "mrta/core/rng.hpp"
#include "set_packing.hpp"
#include "wdp_fixtures.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace mrta::allocation {
namespace {

double packing_worth(const ColumnPool& pool, const std::vector<int>& packing) {
  double v = 0.0;
  for (int c : packing) v += pool.value[static_cast<std::size_t>(c)];
  return v;
}

SubSolve exact_sub() {
  return [](const WdpProblem& round, std::int64_t budget) {
    return make_solver("exact", SolverDef{.budget = budget, .stop = {}})->solve(round);
  };
}

// Tasks 0-5 in a chain. Agent 0: {1,2} 10 (col 0), {2,3} 9 (col 1); agent 1: {3,4} 10 (col 2),
// {4,5} 9 (col 3); agent 2: {0,1} 10 (col 4). Held: agent 0 {1,2}, agent 1 {3,4}, agent 2
// idle (20). The optimum (28) shifts all three: {0,1}, {2,3}, {4,5}. Giving agent 2 its bundle
// evicts agent 0, who then fits nowhere (no gain); agent 0 moving to {2,3} evicts agent 1 into
// {4,5} (18 < 20): no one-agent move gains.
WdpProblem chain() {
  return WdpProblem{
      3, 6, {{0, {1, 2}, 10.0}, {0, {2, 3}, 9.0}, {1, {3, 4}, 10.0}, {1, {4, 5}, 9.0}, {2, {0, 1}, 10.0}}};
}

TEST(ClusterSearch, ShiftsAChainThatOneAgentMovesCannot) {
  const ColumnPool pool = fixtures::pool_of_all(chain());
  const std::vector<int> held{0, 2};
  EXPECT_EQ(improve_packing(pool, held, 20, 30), held);
  const ClusterResult r = improve_by_clusters(pool, held, ClusterDef{3, 1000}, 100000, exact_sub(), fixtures::never);
  EXPECT_EQ(r.packing, (std::vector<int>{1, 3, 4}));
  EXPECT_DOUBLE_EQ(packing_worth(pool, r.packing), 28.0);
  EXPECT_EQ(r.improving, 1);
  EXPECT_GE(r.moves, 2);  // after the gain, one more cycle finds nothing
  EXPECT_GT(r.work, 0);
  // Clusters of two cannot shift all three: the packing stays.
  const ClusterResult pairs =
      improve_by_clusters(pool, held, ClusterDef{2, 1000}, 100000, exact_sub(), fixtures::never);
  EXPECT_EQ(pairs.packing, held);
  EXPECT_EQ(pairs.improving, 0);
  EXPECT_EQ(pairs.moves, 3);  // one cycle over the three seeds
}

// A target value ends the moves once the packing is worth it: none when it already is, and
// after the gaining move when that reaches it.
TEST(ClusterSearch, StopsAtTheTargetValue) {
  const ColumnPool pool = fixtures::pool_of_all(chain());
  const std::vector<int> held{0, 2};  // worth 20
  ClusterDef def{3, 1000};
  def.target = 20.0;
  const ClusterResult reached = improve_by_clusters(pool, held, def, 100000, exact_sub(), fixtures::never);
  EXPECT_EQ(reached.packing, held);
  EXPECT_EQ(reached.moves, 0);
  def.target = 25.0;
  const ClusterResult after_gain = improve_by_clusters(pool, held, def, 100000, exact_sub(), fixtures::never);
  EXPECT_DOUBLE_EQ(packing_worth(pool, after_gain.packing), 28.0);
  EXPECT_EQ(after_gain.improving, 1);
  // Without the target the moves go on after the gain, through another cycle of seeds.
  const ClusterResult on = improve_by_clusters(pool, held, ClusterDef{3, 1000}, 100000, exact_sub(), fixtures::never);
  EXPECT_EQ(on.packing, after_gain.packing);
  EXPECT_LT(after_gain.moves, on.moves);
  EXPECT_LT(after_gain.work, on.work);
}

TEST(ClusterSearch, RelatedAgentsByTasksShared) {
  const ColumnPool pool = fixtures::pool_of_all(chain());
  // Agent 0's tasks {1,2,3} meet agent 1's {3,4,5} in one task and agent 2's {0,1} in one.
  const std::vector<std::vector<int>> related = related_agents(pool);
  EXPECT_EQ(related[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(related[1], (std::vector<int>{0}));
  EXPECT_EQ(related[2], (std::vector<int>{0}));
}

TEST(ClusterSearch, NoBudgetNoMoves) {
  const ColumnPool pool = fixtures::pool_of_all(chain());
  const ClusterResult r = improve_by_clusters(pool, {0, 2}, ClusterDef{3, 1000}, 0, exact_sub(), fixtures::never);
  EXPECT_EQ(r.packing, (std::vector<int>{0, 2}));
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(r.work, 0);
  const ClusterResult stopped =
      improve_by_clusters(pool, {0, 2}, ClusterDef{3, 1000}, 100000, exact_sub(), [] { return true; });
  EXPECT_EQ(stopped.moves, 0);
}

// A cluster holding every agent re-solves the whole round: from the empty packing it reaches
// the optimum; from the greedy packing, clusters of two give a packing never worth less.
TEST(ClusterSearch, WholeRoundClustersReachTheOptimum) {
  Rng rng(91);
  for (int i = 0; i < 60; ++i) {
    const WdpProblem p = fixtures::small_random_round(rng, 4, 8, 6, 100);
    const int agents = p.agents;
    const ColumnPool pool = fixtures::pool_of_all(p);
    const SolveResult best = make_solver("exact")->solve(p);
    const ClusterResult whole =
        improve_by_clusters(pool, {}, ClusterDef{agents, 100000}, 1000000, exact_sub(), fixtures::never);
    EXPECT_NEAR(packing_worth(pool, whole.packing), best.objective, 1e-9) << "instance " << i;
    EXPECT_TRUE(is_packing(p, whole.packing)) << "instance " << i;
    std::vector<int> all(p.columns.size());
    std::iota(all.begin(), all.end(), 0);
    const std::vector<int> start = greedy_packing(p, all);
    const ClusterResult small =
        improve_by_clusters(pool, start, ClusterDef{2, 1000}, 1000000, exact_sub(), fixtures::never);
    EXPECT_TRUE(is_packing(p, small.packing)) << "instance " << i;
    EXPECT_GE(packing_worth(pool, small.packing), packing_worth(pool, start) - 1e-9) << "instance " << i;
  }
}

}  // namespace
}  // namespace mrta::allocation
