// Winner solvers (paper, eq. 1 with R_tot): a unit test, the contract every WinnerSolver
// passes (TYPED_TEST over "cbc" and "exact"), agreement on random instances, brute force.
#include "mrta/allocation/coordinator.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/rng.hpp"
#include "sweep.hpp"
#include "wdp_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace mrta::allocation {
namespace {

/// Checked independently of the solvers: chosen columns distinct, task- and agent-disjoint.
bool feasible(const WdpProblem& p, const std::vector<int>& chosen) {
  std::set<int> agents, tasks, columns;
  for (int j : chosen) {
    if (j < 0 || j >= static_cast<int>(p.columns.size()) || !columns.insert(j).second) return false;
    if (!agents.insert(p.columns[j].agent).second) return false;
    for (int t : p.columns[j].tasks) {
      if (!tasks.insert(t).second) return false;
    }
  }
  return true;
}

double value_of(const WdpProblem& p, const std::vector<int>& chosen) {
  double sum = 0.0;
  for (int j : chosen) sum += p.columns[j].value;
  return sum;
}

/// Random distinct tasks, 1..max_size of them.
std::vector<int> random_bundle(Rng& rng, int tasks, int max_size) {
  const int size = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(std::min(max_size, tasks))));
  std::vector<int> all(static_cast<std::size_t>(tasks));
  for (int t = 0; t < tasks; ++t) all[t] = t;
  for (int i = 0; i < size; ++i) std::swap(all[i], all[i + rng.below(static_cast<std::uint64_t>(tasks - i))]);
  return {all.begin(), all.begin() + size};
}

/// Unstructured instance: random bundles, value R_tot - random cost (some negative).
WdpProblem random_problem(Rng& rng, int agents, int tasks, int per_agent, int max_size) {
  WdpProblem p{agents, tasks, {}};
  for (int a = 0; a < agents; ++a) {
    for (int k = 0; k < per_agent; ++k) {
      std::vector<int> b = random_bundle(rng, tasks, max_size);
      const double cost = rng.uniform() * 180.0 * static_cast<double>(b.size());
      p.columns.push_back({a, b, bundle_reward(300.0, 0.7, b.size()) - cost});
    }
  }
  return p;
}

/// A random one of the 3 tasks nearest to the chain's end that are not in it, or -1.
int near_task(Rng& rng, const std::vector<double>& x, const std::vector<int>& chain) {
  std::vector<std::pair<double, int>> near;
  for (int t = 0; t < static_cast<int>(x.size()); ++t) {
    if (std::find(chain.begin(), chain.end(), t) == chain.end()) near.push_back({std::abs(x[t] - x[chain.back()]), t});
  }
  if (near.empty()) return -1;
  std::sort(near.begin(), near.end());
  return near[rng.below(std::min<std::uint64_t>(3, near.size()))].second;
}

/// Agents starting together near tasks on a line: bundles are chains of nearby tasks, the
/// cost the chain's length, so every agent wants the same few tasks (heavy overlap).
WdpProblem clustered_problem(Rng& rng, int agents, int tasks, int per_agent) {
  std::vector<double> x(static_cast<std::size_t>(tasks));
  for (double& v : x) v = rng.uniform() * 400.0;
  WdpProblem p{agents, tasks, {}};
  for (int a = 0; a < agents; ++a) {
    const double start = 20.0 + rng.uniform() * 10.0;
    for (int k = 0; k < per_agent; ++k) {
      std::vector<int> chain{static_cast<int>(rng.below(static_cast<std::uint64_t>(tasks)))};
      double cost = std::abs(x[chain[0]] - start);
      const int size = 1 + static_cast<int>(rng.below(5));
      for (int next; static_cast<int>(chain.size()) < size && (next = near_task(rng, x, chain)) >= 0;) {
        cost += std::abs(x[next] - x[chain.back()]);
        chain.push_back(next);
      }
      p.columns.push_back({a, chain, bundle_reward(300.0, 0.7, chain.size()) - cost});
    }
  }
  return p;
}

/// What a solve stopped short by its budget or a cap must still give, against the optimum
/// `best`: a packing worth its objective, no more than the optimum, a bound covering the
/// optimum, and Optimal only at it; `what` names the case in failures.
void expect_honest_answer(const WdpProblem& p, const SolveResult& r, const SolveResult& best, const std::string& what) {
  ASSERT_NE(r.status, SolveStatus::Failed) << what;
  EXPECT_TRUE(feasible(p, r.chosen)) << what;
  EXPECT_NEAR(value_of(p, r.chosen), r.objective, 1e-6) << what;
  EXPECT_LE(r.objective, best.objective + 1e-6) << what;
  EXPECT_GE(r.bound, best.objective - 1e-6) << what;
  if (r.status == SolveStatus::Optimal) {
    EXPECT_NEAR(r.objective, best.objective, 1e-6) << what;
  }
  const double gap = relative_gap(r);
  EXPECT_GE(gap, 0.0) << what;
  EXPECT_LE(gap, 1.0) << what;
}

/// A solver name as a type, for TYPED_TEST.
struct Cbc {
  static constexpr const char* kName = "cbc";
};
struct Exact {
  static constexpr const char* kName = "exact";
};

template <class T>
class SolverContract : public ::testing::Test {
 protected:
  std::unique_ptr<WinnerSolver> solver(std::int64_t budget = 1000000) {
    return make_solver(T::kName, SolverDef{.budget = budget, .stop = {}});
  }
};
using Solvers = ::testing::Types<Cbc, Exact>;
TYPED_TEST_SUITE(SolverContract, Solvers);

// Tasks {0,1,2}, two agents. Agent 0: {0,1} = 5 (col 0), {2} = 4 (col 1);
// agent 1: {1,2} = 6 (col 2), {0} = 3 (col 3). Best: cols 1 and 3, objective 7
// (greedy would stop at col 2 alone, 6).
TYPED_TEST(SolverContract, ThreeTaskPackingKnownOptimum) {
  const WdpProblem p{2, 3, {{0, {0, 1}, 5.0}, {0, {2}, 4.0}, {1, {1, 2}, 6.0}, {1, {0}, 3.0}}};
  const SolveResult r = this->solver()->solve(p);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.objective, 7.0);
  EXPECT_EQ(r.chosen, (std::vector<int>{1, 3}));
}

TYPED_TEST(SolverContract, NameMatchesFactoryName) { EXPECT_EQ(this->solver()->name(), TypeParam::kName); }

// No columns at all, with and without agents and tasks: optimal, nothing chosen.
TYPED_TEST(SolverContract, EmptyProblem) {
  for (const WdpProblem& p : {WdpProblem{}, WdpProblem{3, 5, {}}}) {
    const SolveResult r = this->solver()->solve(p);
    EXPECT_EQ(r.status, SolveStatus::Optimal);
    EXPECT_EQ(r.objective, 0.0);
    EXPECT_TRUE(r.chosen.empty());
  }
}

// Every column loses value (<= 0): the empty packing, objective 0, is optimal.
TYPED_TEST(SolverContract, AllNonPositiveValuesGiveEmptySolution) {
  const WdpProblem p{2, 3, {{0, {0}, -1.0}, {0, {1, 2}, -20.0}, {1, {2}, 0.0}, {1, {0, 1}, -0.5}}};
  const SolveResult r = this->solver()->solve(p);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.objective, 0.0);
  EXPECT_TRUE(r.chosen.empty());
}

// One agent, column with no task: only the agent row binds; best is the single 9.
TYPED_TEST(SolverContract, AgentRowLimitsOneColumnPerAgent) {
  const WdpProblem p{1, 3, {{0, {0}, 4.0}, {0, {1}, 5.0}, {0, {2}, 9.0}}};
  const SolveResult r = this->solver()->solve(p);
  EXPECT_EQ(r.chosen, (std::vector<int>{2}));
  EXPECT_DOUBLE_EQ(r.objective, 9.0);
}

// Two identical best columns: the lower index wins, every time.
TYPED_TEST(SolverContract, TiesResolveDeterministically) {
  const WdpProblem p{2, 2, {{0, {0, 1}, 3.0}, {1, {0, 1}, 8.0}, {0, {0, 1}, 8.0}}};
  const SolveResult a = this->solver()->solve(p);
  const SolveResult b = this->solver()->solve(p);
  EXPECT_DOUBLE_EQ(a.objective, 8.0);
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.chosen.size(), 1u);
  if (std::string(TypeParam::kName) == "exact") {
    EXPECT_EQ(a.chosen, (std::vector<int>{1}));
  }
}

// 150 tasks need three 64-bit words: tasks 5, 70 and 140 may only be used once.
TYPED_TEST(SolverContract, ManyTasksBeyondOneWord) {
  const WdpProblem p{3, 150, {{0, {5, 70}, 10.0}, {1, {70, 140}, 10.0}, {2, {140, 5}, 10.0}, {2, {149}, 1.0}}};
  const SolveResult r = this->solver()->solve(p);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.objective, 11.0);
  EXPECT_TRUE(feasible(p, r.chosen));
}

TYPED_TEST(SolverContract, RejectsMalformedProblems) {
  EXPECT_THROW(this->solver()->solve(WdpProblem{1, 2, {{1, {0}, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(this->solver()->solve(WdpProblem{1, 2, {{0, {2}, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(this->solver()->solve(WdpProblem{1, 2, {{0, {1, 1}, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(this->solver()->solve(WdpProblem{1, 2, {{0, {1}, NAN}}}), std::invalid_argument);
}

// 120 small random instances (1-4 agents, 1-8 tasks, up to 5 bids each): brute force agrees.
TYPED_TEST(SolverContract, MatchesBruteForceOnSmallInstances) {
  Rng rng(42);
  auto solver = this->solver();
  for (int i = 0; i < 120; ++i) {
    const int agents = 1 + static_cast<int>(rng.below(4));
    const int tasks = 1 + static_cast<int>(rng.below(8));
    const WdpProblem p = random_problem(rng, agents, tasks, static_cast<int>(rng.below(6)), 4);
    const SolveResult r = solver->solve(p);
    ASSERT_EQ(r.status, SolveStatus::Optimal) << "instance " << i;
    ASSERT_NEAR(r.objective, fixtures::brute_force_optimum(p), 1e-6) << "instance " << i;
    ASSERT_TRUE(feasible(p, r.chosen)) << "instance " << i;
    ASSERT_NEAR(r.objective, value_of(p, r.chosen), 1e-9);
  }
}

// Values far below a unit (prices of 1e-6, or 1e-9) lie within the LP solvers' absolute
// tolerances: the solvers must still find and prove the optimum, the one of the same round at
// values a unit and more (the clustered round below, and 60 random ones against brute force).
TYPED_TEST(SolverContract, TinyValuesGiveTheOptimumOfTheRoundScaledUp) {
  Rng rng(8);
  const WdpProblem big = clustered_problem(rng, 8, 12, 120);
  const SolveResult reference = this->solver()->solve(big);
  ASSERT_EQ(reference.status, SolveStatus::Optimal);
  for (double scale : {1e-6, 1e-9, 1e-13}) {
    WdpProblem p = big;
    for (WdpColumn& c : p.columns) c.value *= scale;
    const SolveResult r = this->solver()->solve(p);
    EXPECT_EQ(r.status, SolveStatus::Optimal) << scale;
    EXPECT_NEAR(r.objective / scale, reference.objective, 1e-6 * reference.objective) << scale;
    EXPECT_GE(r.bound, r.objective) << scale;
    EXPECT_EQ(relative_gap(r), 0.0) << scale;
    EXPECT_TRUE(feasible(p, r.chosen)) << scale;
  }
  Rng small(5);
  for (int i = 0; i < 60; ++i) {
    WdpProblem p = random_problem(small, 1 + static_cast<int>(small.below(4)), 1 + static_cast<int>(small.below(8)),
                                  static_cast<int>(small.below(6)), 4);
    const double optimum = fixtures::brute_force_optimum(p);
    for (WdpColumn& c : p.columns) c.value *= 1e-8;
    const SolveResult r = this->solver()->solve(p);
    ASSERT_EQ(r.status, SolveStatus::Optimal) << "instance " << i;
    ASSERT_NEAR(r.objective * 1e8, optimum, 1e-6 * std::max(1.0, optimum)) << "instance " << i;
  }
  const SolveResult one = this->solver()->solve(WdpProblem{1, 2, {{0, {0, 1}, 1e-9}}});
  EXPECT_EQ(one.chosen, (std::vector<int>{0}));
  EXPECT_DOUBLE_EQ(one.objective, 1e-9);
  EXPECT_DOUBLE_EQ(one.bound, 1e-9);
}

// With the node limit at 1 on an instance whose LP relaxation is fractional (8 agents
// fighting over 12 tasks: LP 1711.1, optimum 1688.0), a search cannot prove optimality: a
// feasible incumbent comes back with a positive gap, unless the root alone proves it (the
// exact solver's clique cuts close this LP to the optimum, and its LP dive finds it).
TYPED_TEST(SolverContract, NodeLimitYieldsFeasibleIncumbent) {
  Rng rng(8);
  const WdpProblem p = clustered_problem(rng, 8, 12, 120);
  const SolveResult limited = this->solver(1)->solve(p);
  const SolveResult full = this->solver()->solve(p);
  EXPECT_EQ(full.status, SolveStatus::Optimal);
  EXPECT_NEAR(full.objective, 1688.045, 1e-3);
  ASSERT_NE(limited.status, SolveStatus::Failed);
  EXPECT_TRUE(feasible(p, limited.chosen));
  EXPECT_GT(limited.objective, 0.0);
  EXPECT_LE(limited.objective, full.objective + 1e-9);
  EXPECT_NEAR(limited.objective, value_of(p, limited.chosen), 1e-9);
  // The bound is proven: at least the optimum; the gap is (bound - objective) / bound.
  EXPECT_GE(limited.bound, full.objective - 1e-6);
  EXPECT_NEAR(relative_gap(limited), (limited.bound - limited.objective) / limited.bound, 1e-12);
  if (limited.status == SolveStatus::Feasible) {
    EXPECT_GT(relative_gap(limited), 0.0);
  } else {
    EXPECT_NEAR(limited.objective, full.objective, 1e-6);
    EXPECT_LE(relative_gap(limited), 1e-9);  // proved within the tolerance
  }
  EXPECT_NEAR(full.bound, full.objective, 1e-9);
  EXPECT_EQ(relative_gap(full), 0.0);
}

// A budget-exhausted solve never claims more than it proved, on instances of every size:
// bound >= the optimum >= objective, and Optimal only when the bound meets the objective.
TYPED_TEST(SolverContract, ExhaustedBudgetReportsAValidBound) {
  Rng rng(77);
  auto full = this->solver();
  for (int i = 0; i < 30; ++i) {
    const WdpProblem p = clustered_problem(rng, 6 + static_cast<int>(rng.below(4)), 10 + static_cast<int>(rng.below(8)),
                                           40 + static_cast<int>(rng.below(60)));
    const SolveResult best = full->solve(p);
    ASSERT_EQ(best.status, SolveStatus::Optimal) << "instance " << i;
    for (std::int64_t budget : {0, 1, 5, 50, 2000}) {
      expect_honest_answer(p, this->solver(budget)->solve(p), best,
                           "instance " + std::to_string(i) + " budget " + std::to_string(budget));
    }
  }
}

// The same on rounds of more agents than a cluster move frees (the exact solver spends part
// of a budget past its plain search on such moves): still a packing, a valid bound, and
// Optimal only when proved.
TYPED_TEST(SolverContract, ExhaustedBudgetOnManyAgentsReportsAValidBound) {
  Rng rng(78);
  auto full = this->solver();
  for (int i = 0; i < 8; ++i) {
    const WdpProblem p = clustered_problem(rng, 10 + static_cast<int>(rng.below(4)),
                                           14 + static_cast<int>(rng.below(8)), 30 + static_cast<int>(rng.below(40)));
    const SolveResult best = full->solve(p);
    ASSERT_EQ(best.status, SolveStatus::Optimal) << "instance " << i;
    for (std::int64_t budget : {1500, 3000, 8000, 40000}) {
      expect_honest_answer(p, this->solver(budget)->solve(p), best,
                           "instance " + std::to_string(i) + " budget " + std::to_string(budget));
    }
  }
}

// A wall-clock cap that ends a solve anywhere (at its first check, inside the search, the
// moves or the group bound, which share the time left as they share nodes) still leaves a
// packing and a valid bound: the budget is far beyond what the cap allows.
TYPED_TEST(SolverContract, WallClockCapReportsAValidBound) {
  Rng rng(91);
  auto full = this->solver();
  for (int i = 0; i < 4; ++i) {
    const WdpProblem p = clustered_problem(rng, 10 + static_cast<int>(rng.below(4)),
                                           14 + static_cast<int>(rng.below(8)), 30 + static_cast<int>(rng.below(40)));
    const SolveResult best = full->solve(p);
    ASSERT_EQ(best.status, SolveStatus::Optimal) << "instance " << i;
    for (double cap : {1e-3, 2.0, 20.0}) {
      auto capped =
          make_solver(TypeParam::kName, SolverDef{.budget = std::int64_t{1} << 40, .time_limit_ms = cap, .stop = {}});
      expect_honest_answer(p, capped->solve(p), best, "instance " + std::to_string(i) + " cap " + std::to_string(cap));
    }
  }
  // A round too crowded to prove within the caps: the bound still covers the best packing a
  // longer solve finds.
  const WdpProblem hard = clustered_problem(rng, 16, 40, 200);
  const SolveResult known = make_solver("exact", SolverDef{.budget = 100000, .stop = {}})->solve(hard);
  for (double cap : {1.0, 40.0, 120.0}) {
    auto capped =
        make_solver(TypeParam::kName, SolverDef{.budget = std::int64_t{1} << 40, .time_limit_ms = cap, .stop = {}});
    const SolveResult r = capped->solve(hard);
    ASSERT_NE(r.status, SolveStatus::Failed) << "cap " << cap;
    EXPECT_TRUE(feasible(hard, r.chosen)) << "cap " << cap;
    EXPECT_GE(r.bound, known.objective - 1e-6) << "cap " << cap;
    EXPECT_GE(r.bound, r.objective - 1e-6) << "cap " << cap;
  }
}

// A gap tolerance lets a solve stop once proved within it: the answer is as honest as ever
// (a packing, a bound covering the optimum, Optimal only at it) and its relative gap is at
// most the tolerance, with no budget to stop it first. Rounds of 10-13 agents with 30-70
// columns each reach every bounding step of the exact solver (the LP branch and bound on
// those of few columns, the moves and the group bound on the others).
TYPED_TEST(SolverContract, GapToleranceStopsWithinIt) {
  Rng rng(93);
  auto full = this->solver();
  for (int i = 0; i < 6; ++i) {
    const WdpProblem p = clustered_problem(rng, 10 + static_cast<int>(rng.below(4)),
                                           14 + static_cast<int>(rng.below(8)), 30 + static_cast<int>(rng.below(40)));
    const SolveResult best = full->solve(p);
    ASSERT_EQ(best.status, SolveStatus::Optimal) << "instance " << i;
    for (double gap : {0.001, 0.02, 0.1, 1.0}) {
      const std::string what = "instance " + std::to_string(i) + " gap " + std::to_string(gap);
      const SolveResult r =
          make_solver(TypeParam::kName, SolverDef{.budget = std::int64_t{1} << 40, .gap = gap, .stop = {}})->solve(p);
      expect_honest_answer(p, r, best, what);
      EXPECT_LE(relative_gap(r), gap + 1e-12) << what;
      // With a wall-clock cap too, whichever ends the solve first, the answer stays honest.
      for (double cap : {1e-3, 5.0}) {
        const SolveResult capped =
            make_solver(TypeParam::kName,
                        SolverDef{.budget = std::int64_t{1} << 40, .time_limit_ms = cap, .gap = gap, .stop = {}})
                ->solve(p);
        expect_honest_answer(p, capped, best, what + " cap " + std::to_string(cap));
      }
    }
  }
}

// A combinatorial auction (goods = tasks 0-3, bidders = agents 0-3, each bidder wins at
// most one of its XOR bids). Bidder 0: {0,1} 6, {2} 3, {0,1,2,3} 10; bidder 1: {1,2} 5, {3} 4;
// bidder 2: {0} 3, {2,3} 6; bidder 3: {1} 2.5, {3} 4.2. Enumerating all 3*3*3*3 choices,
// the unique optimum is 12.5: bidder 0 gets {2}, 1 gets {3}, 2 gets {0}, 3 gets {1}; the
// greedy packing by value stops at 10 (the grand bundle).
TYPED_TEST(SolverContract, CombinatorialAuctionKnownOptimum) {
  const WdpProblem p{4,
                     4,
                     {{0, {0, 1}, 6.0},
                      {0, {2}, 3.0},
                      {0, {0, 1, 2, 3}, 10.0},
                      {1, {1, 2}, 5.0},
                      {1, {3}, 4.0},
                      {2, {0}, 3.0},
                      {2, {2, 3}, 6.0},
                      {3, {1}, 2.5},
                      {3, {3}, 4.2}}};
  const SolveResult r = this->solver()->solve(p);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.objective, 12.5);
  EXPECT_DOUBLE_EQ(r.bound, 12.5);
  EXPECT_EQ(r.chosen, (std::vector<int>{1, 4, 5, 7}));
}

// ~200 random instances of varied sizes, including 8 agents starting together with heavily
// overlapping bundles: CBC and the exact solver reach the same optimum, both feasibly.
TEST(SolverAgreement, CbcAndExactReachTheSameOptimum) {
  Rng rng(2024);
  auto cbc = make_solver("cbc");
  auto exact = make_solver("exact");
  for (int i = 0; i < mrta::testing::sweep(200, 60); ++i) {
    WdpProblem p;
    if (i % 4 == 3) {
      p = clustered_problem(rng, 8, 10 + static_cast<int>(rng.below(20)), 20 + static_cast<int>(rng.below(100)));
    } else {
      const int agents = 1 + static_cast<int>(rng.below(8));
      const int tasks = 1 + static_cast<int>(rng.below(i % 4 == 2 ? 140 : 30));
      p = random_problem(rng, agents, tasks, static_cast<int>(rng.below(60)), 6);
    }
    const SolveResult a = cbc->solve(p);
    const SolveResult b = exact->solve(p);
    ASSERT_EQ(a.status, SolveStatus::Optimal) << "instance " << i;
    ASSERT_EQ(b.status, SolveStatus::Optimal) << "instance " << i;
    ASSERT_NEAR(a.objective, b.objective, 1e-6) << "instance " << i;
    ASSERT_TRUE(feasible(p, a.chosen)) << "instance " << i;
    ASSERT_TRUE(feasible(p, b.chosen)) << "instance " << i;
  }
}

TEST(SolverFactory, UnknownNameListsTheKnownOnes) {
  EXPECT_EQ(solvers().names(), (std::vector<std::string>{"cbc", "exact"}));
  try {
    make_solver("gurobi");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gurobi"), std::string::npos);
    EXPECT_NE(what.find("cbc"), std::string::npos);
    EXPECT_NE(what.find("exact"), std::string::npos);
  }
}

}  // namespace
}  // namespace mrta::allocation
