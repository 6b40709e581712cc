// The LP-based branch and bound (lp_branch.hpp) and the exact solver's use of it on rounds of
// many agents with few columns each: optima against enumeration and CBC, odd cycles the LP
// splits, an agent of several columns winning once, budgets and stops leaving valid bounds.
#include "lp_branch.hpp"
#include "clp_stop.hpp"
#include "exact_solver.hpp"
#include "lp_relaxation.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/rng.hpp"
#include "set_packing.hpp"
#include "wdp_fixtures.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace mrta::allocation {
namespace {

constexpr std::int64_t kLots = 100'000'000;

// A seven-cycle of single-column agents: agent i bids 10 on tasks {i, i+1 mod 7}. At most
// three bundles are disjoint (30), the LP takes all at 1/2 (35).
WdpProblem seven_cycle() {
  WdpProblem p{7, 7, {}};
  for (int i = 0; i < 7; ++i) p.columns.push_back(WdpColumn{i, {i, (i + 1) % 7}, 10.0});
  return p;
}

// An auction-like round: `agents` bidders of 1 to 3 bids, each on 1 to 4 of `tasks` goods.
WdpProblem auction_round(Rng& rng, int agents, int tasks) {
  WdpProblem p{agents, tasks, {}};
  for (int a = 0; a < agents; ++a) {
    const int bids = 1 + static_cast<int>(rng.below(3));
    for (int b = 0; b < bids; ++b) {
      const int size = 1 + static_cast<int>(rng.below(4));
      std::vector<int> bundle;
      while (static_cast<int>(bundle.size()) < size) {
        const int t = static_cast<int>(rng.below(static_cast<std::uint64_t>(tasks)));
        if (std::find(bundle.begin(), bundle.end(), t) == bundle.end()) bundle.push_back(t);
      }
      p.columns.push_back(WdpColumn{a, bundle, 10.0 * size + static_cast<double>(rng.below(40))});
    }
  }
  return p;
}

double value_in(const ColumnPool& pool, const std::vector<int>& packing) {
  double v = 0.0;
  for (int c : packing) v += pool.value[static_cast<std::size_t>(c)];
  return v;
}

// The pool columns as a packing of the problem (pool column c is problem column c here).
bool packs(const WdpProblem& p, std::vector<int> packing) {
  std::sort(packing.begin(), packing.end());
  return is_packing(p, packing);
}

TEST(LpBranch, ProvesTheOptimumOfSmallRounds) {
  Rng rng(1234);
  for (int trial = 0; trial < 300; ++trial) {
    const WdpProblem p = fixtures::small_random_round(rng, 12, 10, 3, 30);
    const ColumnPool pool = fixtures::pool_of_all(p);
    const LpBranchResult r = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never);
    const double optimum = fixtures::brute_force_optimum(p);
    ASSERT_TRUE(r.solved) << trial;
    EXPECT_TRUE(r.proved) << trial;
    EXPECT_NEAR(r.value, optimum, 1e-9) << trial;
    EXPECT_NEAR(value_in(pool, r.packing), r.value, 1e-9) << trial;
    EXPECT_TRUE(packs(p, r.packing)) << trial;
    EXPECT_NEAR(r.bound, r.value, 1e-9) << trial;
    EXPECT_GE(r.nodes, 1) << trial;
  }
}

TEST(LpBranch, ClosesAnOddCycleTheLpSplits) {
  const WdpProblem p = seven_cycle();
  const ColumnPool pool = fixtures::pool_of_all(p);
  const LpBranchResult r = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never);
  EXPECT_TRUE(r.proved);
  EXPECT_NEAR(r.value, 30.0, 1e-9);
  EXPECT_GT(r.nodes, 1);  // the root LP is at 35: it takes branching
}

TEST(LpBranch, AnAgentOfSeveralColumnsWinsOnce) {
  // Agent 0 bids on {0} and on {1}; agent 1 (one column) on {0, 1}. Without agent 0's row the
  // LP would take both of its bids (20); a packing gives agent 0 one of them or agent 1 both
  // tasks (12).
  const WdpProblem p{2, 2, {WdpColumn{0, {0}, 10.0}, WdpColumn{0, {1}, 10.0}, WdpColumn{1, {0, 1}, 12.0}}};
  const ColumnPool pool = fixtures::pool_of_all(p);
  const LpBranchResult r = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never);
  EXPECT_TRUE(r.proved);
  EXPECT_NEAR(r.value, 12.0, 1e-9);
  EXPECT_TRUE(packs(p, r.packing));
}

TEST(LpBranch, KeepsABetterIncumbentAndItsValue) {
  const WdpProblem p = seven_cycle();
  const ColumnPool pool = fixtures::pool_of_all(p);
  // {0,1}, {2,3}, {4,5}: columns 0, 2, 4, optimal already; the search proves it.
  const LpBranchResult r = lp_branch_and_bound(pool, {0, 2, 4}, LpBranchDef{}, kLots, fixtures::never);
  EXPECT_TRUE(r.proved);
  EXPECT_NEAR(r.value, 30.0, 1e-9);
  EXPECT_EQ(r.packing, (std::vector<int>{0, 2, 4}));
}

TEST(LpBranch, ABudgetOrAStopLeavesAValidBound) {
  Rng rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    const WdpProblem p = auction_round(rng, 60, 40);
    const ColumnPool pool = fixtures::pool_of_all(p);
    const LpBranchResult full = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never);
    ASSERT_TRUE(full.proved) << trial;
    for (std::int64_t budget : {0, 1, 50, 500, 5000}) {
      const LpBranchResult r = lp_branch_and_bound(pool, {}, LpBranchDef{}, budget, fixtures::never);
      const std::string what = "trial " + std::to_string(trial) + ", budget " + std::to_string(budget);
      EXPECT_TRUE(packs(p, r.packing)) << what;
      EXPECT_NEAR(value_in(pool, r.packing), r.value, 1e-9) << what;
      EXPECT_LE(r.value, full.value + 1e-9) << what;
      EXPECT_GE(r.bound, full.value - 1e-6) << what;
      if (r.proved) {
        EXPECT_NEAR(r.value, full.value, 1e-9) << what;
      }
      // A node's simplex gets only the pivots the budget has left: the work never passes it.
      EXPECT_LE(r.nodes, budget == 0 ? 0 : budget) << what;
      EXPECT_LE(r.work, budget) << what;
    }
    const LpBranchResult stopped = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, [] { return true; });
    EXPECT_EQ(stopped.nodes, 0);
    EXPECT_FALSE(stopped.proved);
    EXPECT_EQ(stopped.bound, std::numeric_limits<double>::infinity());
  }
}

// A gap tolerance ends the search once every open node is within it of the packing: the
// bound stays valid, the gap is within the tolerance, and no more nodes are solved than
// without it (fewer on some rounds).
TEST(LpBranch, AGapToleranceStopsWithinIt) {
  Rng rng(321);
  std::int64_t saved = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const WdpProblem p = auction_round(rng, 60, 40);
    const ColumnPool pool = fixtures::pool_of_all(p);
    const LpBranchResult full = lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never);
    ASSERT_TRUE(full.proved) << trial;
    for (double gap : {0.002, 0.02, 0.2}) {
      LpBranchDef def;
      def.gap = gap;
      const LpBranchResult r = lp_branch_and_bound(pool, {}, def, kLots, fixtures::never);
      const std::string what = "trial " + std::to_string(trial) + ", gap " + std::to_string(gap);
      EXPECT_TRUE(packs(p, r.packing)) << what;
      EXPECT_LE(r.value, full.value + 1e-9) << what;
      EXPECT_GE(r.bound, full.value - 1e-6) << what;
      EXPECT_LE(r.bound - r.value, gap * r.bound + 1e-9) << what;
      EXPECT_LE(r.nodes, full.nodes) << what;
      saved += full.nodes - r.nodes;
    }
  }
  EXPECT_GT(saved, 0);
}

TEST(LpBranch, RerunsAgree) {
  Rng rng(5);
  const WdpProblem p = auction_round(rng, 80, 50);
  const ColumnPool pool = fixtures::pool_of_all(p);
  const LpBranchResult a = lp_branch_and_bound(pool, {}, LpBranchDef{}, 20000, fixtures::never);
  const LpBranchResult b = lp_branch_and_bound(pool, {}, LpBranchDef{}, 20000, fixtures::never);
  EXPECT_EQ(a.packing, b.packing);
  EXPECT_EQ(a.bound, b.bound);
  EXPECT_EQ(a.work, b.work);
  EXPECT_EQ(a.nodes, b.nodes);
}

// The exact solver sends such rounds to the branch and bound: it proves them, and agrees
// with CBC on the optimum.
TEST(LpBranch, TheExactSolverProvesAuctionRoundsAsCbcDoes) {
  Rng rng(2024);
  int branched = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const WdpProblem p = auction_round(rng, 100, 60);
    const SolveResult exact = ExactSolver(SolverDef{}).solve(p);
    const SolveResult cbc = make_solver("cbc", SolverDef{})->solve(p);
    ASSERT_EQ(cbc.status, SolveStatus::Optimal) << trial;
    EXPECT_EQ(exact.status, SolveStatus::Optimal) << trial;
    EXPECT_NEAR(exact.objective, cbc.objective, 1e-6) << trial;
    EXPECT_TRUE(is_packing(p, exact.chosen)) << trial;
    EXPECT_NEAR(packing_value(p, exact.chosen), exact.objective, 1e-9) << trial;
    branched += exact.nodes > 1000;  // past the plain search: the root and the branching ran
  }
  EXPECT_GT(branched, 0);
}

// Under a wall-clock cap, from a microsecond up, and under a stop request the branch and bound
// of an auction round still hands back a packing worth its objective and a bound covering
// the optimum.
TEST(LpBranch, AWallClockCapOrAStopLeavesAnHonestAnswer) {
  Rng rng(77);
  const WdpProblem p = auction_round(rng, 150, 80);
  const SolveResult full = ExactSolver(SolverDef{.budget = kLots, .stop = {}}).solve(p);
  ASSERT_EQ(full.status, SolveStatus::Optimal);
  for (double ms : {0.001, 0.1, 1.0, 5.0}) {
    const SolveResult r = ExactSolver(SolverDef{.budget = kLots, .time_limit_ms = ms, .stop = {}}).solve(p);
    EXPECT_TRUE(is_packing(p, r.chosen)) << ms;
    EXPECT_NEAR(packing_value(p, r.chosen), r.objective, 1e-9) << ms;
    EXPECT_LE(r.objective, full.objective + 1e-9) << ms;
    EXPECT_GE(r.bound, full.objective - 1e-6) << ms;
  }
  const ColumnPool pool = fixtures::pool_of_all(p);
  const std::atomic<bool> stop{true};
  const StopToken token(&stop);
  EXPECT_THROW(lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, [&] { return token.throw_if_requested(), false; }),
               Interrupted);
}

// A stop request ends the root LP's, the branch and bound's and CBC's simplex solves: Clp
// stops at the end of an iteration (status 5, "stopped by event") instead of pivoting to the
// optimum, and the solvers throw Interrupted.
TEST(LpBranch, AStopRequestEndsTheSimplexWithinAnIteration) {
  Rng rng(31);
  const WdpProblem p = auction_round(rng, 400, 120);
  const ColumnPool pool = fixtures::pool_of_all(p);
  ClpSimplex lp;
  lp.setLogLevel(0);
  std::vector<CoinBigIndex> start{0};
  std::vector<int> rows;
  for (std::size_t c = 0; c < pool.value.size(); ++c) {
    for (int t : pool.tasks_of(static_cast<int>(c))) rows.push_back(t);
    start.push_back(static_cast<CoinBigIndex>(rows.size()));
  }
  const std::vector<double> ones(rows.size(), 1.0), lower(pool.value.size(), 0.0), upper(pool.value.size(), 1.0);
  std::vector<double> cost(pool.value.size());
  for (std::size_t c = 0; c < cost.size(); ++c) cost[c] = -pool.value[c];
  const std::vector<double> row_lower(static_cast<std::size_t>(pool.tasks), -COIN_DBL_MAX),
      row_upper(static_cast<std::size_t>(pool.tasks), 1.0);
  lp.loadProblem(static_cast<int>(cost.size()), pool.tasks, start.data(), rows.data(), ones.data(), lower.data(),
                 upper.data(), cost.data(), row_lower.data(), row_upper.data());
  ClpSimplex free_run(lp);
  free_run.dual();
  ASSERT_TRUE(free_run.isProvenOptimal());
  ASSERT_GT(free_run.numberIterations(), 10);
  const std::atomic<bool> stop{true};
  stop_on_request(lp, StopToken(&stop));
  lp.dual();
  EXPECT_EQ(lp.status(), 5);
  EXPECT_LE(lp.numberIterations(), 1);
  EXPECT_THROW(solve_lp_relaxation(pool, LpDef{}, StopToken(&stop)), Interrupted);
  EXPECT_THROW(lp_branch_and_bound(pool, {}, LpBranchDef{}, kLots, fixtures::never, StopToken(&stop)), Interrupted);
  EXPECT_THROW(make_solver("cbc", SolverDef{.stop = StopToken(&stop)})->solve(p), Interrupted);
  EXPECT_THROW(ExactSolver(SolverDef{.stop = StopToken(&stop)}).solve(p), Interrupted);
}

}  // namespace
}  // namespace mrta::allocation
