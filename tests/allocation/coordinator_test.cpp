// Coordinator (paper, "Problem Formulation" stages i and iii, R_tot of "Centralized
// Optimization"): bid checks, mapping back to task ids, liveness rule, solver fallback.
#include "mrta/allocation/coordinator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrta::allocation {
namespace {

std::vector<TaskInfo> tasks_with_ids(const std::vector<TaskId>& ids) {
  std::vector<TaskInfo> out;
  for (TaskId id : ids) out.push_back(TaskInfo{id, Cell{id, 0}, centre_of(Cell{id, 0})});
  return out;
}

std::unique_ptr<Coordinator> coordinator(const std::string& solver = "cbc") {
  AuctionDef def;  // R_t = 300, alpha = 0.7
  def.solver = solver;
  return std::make_unique<Coordinator>(def, nullptr);
}

/// A test-only solver that always fails, to drive the fallback path.
class FailingSolver : public WinnerSolver {
 public:
  SolveResult solve(const WdpProblem&) override { return SolveResult{}; }
  std::string name() const override { return "failing"; }
};

/// A test-only solver that claims optimality for an infeasible answer: every column.
class BrokenSolver : public WinnerSolver {
 public:
  SolveResult solve(const WdpProblem& p) override {
    SolveResult r{SolveStatus::Optimal, 0.0, 0.0, {}, 0};
    for (std::size_t j = 0; j < p.columns.size(); ++j) r.chosen.push_back(static_cast<int>(j));
    return r;
  }
  std::string name() const override { return "broken"; }
};

// R_t = 300, alpha = 0.7: R_tot = 300 (1 - 0.7^n) / 0.3 = 0, 300, 510, 657 for n = 0..3.
TEST(BundleReward, DiminishingGeometricSum) {
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 0), 0.0, 1e-9);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 1), 300.0, 1e-9);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 2), 510.0, 1e-9);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 3), 657.0, 1e-9);
  EXPECT_NEAR(bundle_reward(100.0, 1.0, 4), 400.0, 1e-9);  // alpha = 1: no diminishing
  EXPECT_NEAR(coordinator()->bundle_reward(3), 657.0, 1e-9);
}

TEST(Coordinator, AnnouncementListsOpenTasksByIncreasingId) {
  auto c = coordinator();
  const Announcement a = c->announce(35, tasks_with_ids({7, 3, 12, 3}));
  EXPECT_EQ(a.time, 35);
  ASSERT_EQ(a.tasks.size(), 3u);
  EXPECT_EQ(a.tasks[0].id, 3);
  EXPECT_EQ(a.tasks[1].id, 7);
  EXPECT_EQ(a.tasks[2].id, 12);
}

// Tasks 10, 20, 30. Agent 0: {10,20} cost 100 (utility 410), {30} cost 50 (250);
// agent 1: {20,30} cost 120 (390), {10} cost 30 (270). Best: agent 0 bid 1 + agent 1 bid 1,
// objective 520 (each two-task bundle alone gives at most 410).
TEST(Coordinator, AssignmentsMapBackToTaskIdsAndBidIndices) {
  for (const std::string& solver : solvers().names()) {
    auto c = coordinator(solver);
    c->announce(0, tasks_with_ids({10, 20, 30}));
    const RoundOutcome out =
        c->allocate({{0, {{{10, 20}, 100.0}, {{30}, 50.0}}}, {1, {{{20, 30}, 120.0}, {{10}, 30.0}}}});
    EXPECT_EQ(out.status, SolveStatus::Optimal);
    EXPECT_EQ(out.solver, solver);
    EXPECT_NEAR(out.objective, 520.0, 1e-9);
    EXPECT_EQ(out.columns, 4);
    EXPECT_FALSE(out.liveness_rule);
    EXPECT_FALSE(out.fallback);
    ASSERT_EQ(out.assignments.size(), 2u);
    EXPECT_EQ(out.assignments[0].agent, 0);
    EXPECT_EQ(out.assignments[0].bid, 1);
    EXPECT_EQ(out.assignments[0].tasks, (std::vector<TaskId>{30}));
    EXPECT_EQ(out.assignments[1].agent, 1);
    EXPECT_EQ(out.assignments[1].bid, 1);
    EXPECT_EQ(out.assignments[1].tasks, (std::vector<TaskId>{10}));
  }
}

// Entries out of agent order with sparse ids: assignments follow the input order and keep
// the bundle's task order. Agent 7: {30,10} cost 60 (450); agent 2: {20} cost 10 (290),
// {10} cost 5 (295). Best: agent 7 bid 0 + agent 2 bid 0 = 740; agent 4 did not bid.
TEST(Coordinator, AssignmentsFollowInputOrder) {
  auto c = coordinator("exact");
  c->announce(5, tasks_with_ids({30, 10, 20}));
  const RoundOutcome out = c->allocate({{7, {{{30, 10}, 60.0}}}, {4, {}}, {2, {{{20}, 10.0}, {{10}, 5.0}}}});
  ASSERT_EQ(out.assignments.size(), 3u);
  EXPECT_EQ(out.assignments[0].agent, 7);
  EXPECT_EQ(out.assignments[0].tasks, (std::vector<TaskId>{30, 10}));
  EXPECT_EQ(out.assignments[1].agent, 4);
  EXPECT_EQ(out.assignments[1].bid, -1);
  EXPECT_TRUE(out.assignments[1].tasks.empty());
  EXPECT_EQ(out.assignments[2].agent, 2);
  EXPECT_EQ(out.assignments[2].bid, 0);
  EXPECT_NEAR(out.objective, 740.0, 1e-9);
}

// Cheap but invalid bids would win if they counted: unknown task 99, task 10 twice, an empty
// bundle, NaN and infinite costs. Only agent 1's {10} cost 100 (utility 200) is valid.
TEST(Coordinator, DropsBidsWithUnknownOrDuplicateTasks) {
  auto c = coordinator();
  c->announce(0, tasks_with_ids({10, 20}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const RoundOutcome out = c->allocate(
      {{0, {{{10, 99}, 1.0}, {{10, 10}, 1.0}, {{}, -50.0}, {{20}, nan}}}, {1, {{{20}, -inf}, {{10}, 100.0}}}});
  EXPECT_EQ(out.columns, 1);
  EXPECT_EQ(out.assignments[0].bid, -1);
  EXPECT_EQ(out.assignments[1].bid, 1);
  EXPECT_EQ(out.assignments[1].tasks, (std::vector<TaskId>{10}));
  EXPECT_NEAR(out.objective, 200.0, 1e-9);
  EXPECT_FALSE(out.liveness_rule);
}

// Task ids looked up by table (ids close together) and by search (ids far apart) give the
// same positions, and ids below, between and above the announced ones are not announced.
TEST(Coordinator, TaskIdsMapToTheirPositionWhateverTheirSpread) {
  for (const std::vector<TaskId>& ids :
       {std::vector<TaskId>{12, 10, 11, 15}, std::vector<TaskId>{12, 10, 2000000000, 15, -7}}) {
    auto c = coordinator();
    const Announcement a = c->announce(0, tasks_with_ids(ids));
    for (std::size_t i = 0; i < a.tasks.size(); ++i) EXPECT_EQ(c->dense_index(a.tasks[i].id), int(i));
    for (TaskId absent : {9, 13, 16, -8, 1999999999}) EXPECT_EQ(c->dense_index(absent), -1) << absent;
    // A bid on an absent id is dropped; one on the far id wins.
    const RoundOutcome out = c->allocate({{0, {{{13}, 1.0}, {{ids[2]}, 100.0}}}});
    EXPECT_EQ(out.columns, 1);
    EXPECT_EQ(out.assignments[0].bid, 1);
  }
  auto empty = coordinator();
  empty->announce(0, {});
  EXPECT_EQ(empty->dense_index(3), -1);
}

// idle: wait. Agent 0 wins {1} (utility 200); agent 1's only bid, {2}, has utility -100, so it
// waits, round after round, while the open tasks stay the same; once they have been the same
// for kStallSteps steps it gets {2} (the liveness rule as with idle: work), and a change of the
// open tasks (task 3 arrives) starts the count again.
TEST(Coordinator, StalledRoundsAssignWaitingAgentsAsWithWork) {
  AuctionDef def;
  def.idle = "wait";
  Coordinator c(def, nullptr);
  const std::vector<AgentBids> bids = {{0, {{{1}, 100.0}}}, {1, {{{2}, 400.0}}}};
  const auto agent1_at = [&](std::int64_t t, const std::vector<TaskId>& open) {
    c.announce(t, tasks_with_ids(open));
    return c.allocate(bids).assignments[1].bid;
  };
  constexpr std::int64_t stall = Coordinator::kStallSteps;
  EXPECT_EQ(agent1_at(0, {1, 2}), -1);
  EXPECT_EQ(agent1_at(stall - 5, {1, 2}), -1);
  EXPECT_EQ(agent1_at(stall, {1, 2}), 0);
  EXPECT_EQ(agent1_at(stall + 5, {1, 2}), 0);
  EXPECT_EQ(agent1_at(stall + 10, {1, 2, 3}), -1);  // a task arrived: progress
  EXPECT_EQ(agent1_at(2 * stall + 5, {1, 2, 3}), -1);
  EXPECT_EQ(agent1_at(2 * stall + 10, {1, 2, 3}), 0);
  EXPECT_EQ(agent1_at(2 * stall + 15, {1, 2}), -1);  // task 3 was done
  // With idle: work the agent never waits.
  AuctionDef work;
  Coordinator w(work, nullptr);
  w.announce(0, tasks_with_ids({1, 2}));
  EXPECT_EQ(w.allocate(bids).assignments[1].bid, 0);
}

// Every single task costs more than R_t = 300: utilities agent 0: {1} -100, {2} -120;
// agent 1: {1} -110, {2} -100. The optimum is empty, so the liveness rule assigns greedily,
// best first, one bid per agent on free tasks: -100 ties between agent 0 bid 0 and agent 1
// bid 1, the lower agent, 0, goes first with {1}; agent 1 then gets {2}. Objective -200.
TEST(Coordinator, LivenessRuleAssignsBestBidWhenAllUtilitiesAreNegative) {
  for (const std::string& solver : solvers().names()) {
    auto c = coordinator(solver);
    c->announce(0, tasks_with_ids({1, 2}));
    const RoundOutcome out = c->allocate({{0, {{{1}, 400.0}, {{2}, 420.0}}}, {1, {{{1}, 410.0}, {{2}, 400.0}}}});
    EXPECT_TRUE(out.liveness_rule);
    EXPECT_EQ(out.columns, 0);
    EXPECT_EQ(out.assignments[0].bid, 0);
    EXPECT_EQ(out.assignments[0].tasks, (std::vector<TaskId>{1}));
    EXPECT_EQ(out.assignments[1].bid, 1);
    EXPECT_EQ(out.assignments[1].tasks, (std::vector<TaskId>{2}));
    EXPECT_NEAR(out.objective, -200.0, 1e-9);
  }
}

// Both agents' only cheap-ish bids want task 1 (utility -50 and -60); agent 1's other bid {2}
// is worse (-90) but free: the greedy rule gives agent 0 {1} and agent 1 {2}, never one task twice.
TEST(Coordinator, LivenessRuleNeverAssignsATaskTwice) {
  auto c = coordinator("exact");
  c->announce(0, tasks_with_ids({1, 2}));
  const RoundOutcome out = c->allocate({{0, {{{1}, 350.0}}}, {1, {{{1}, 360.0}, {{2}, 390.0}}}});
  EXPECT_TRUE(out.liveness_rule);
  EXPECT_EQ(out.assignments[0].tasks, (std::vector<TaskId>{1}));
  EXPECT_EQ(out.assignments[1].tasks, (std::vector<TaskId>{2}));
  EXPECT_NEAR(out.objective, -140.0, 1e-9);
}

// No valid bid at all (all name an unannounced task): nothing to assign, no rule.
TEST(Coordinator, NoValidBidMeansNoAssignment) {
  auto c = coordinator();
  c->announce(0, tasks_with_ids({1}));
  const RoundOutcome out = c->allocate({{0, {{{5}, 400.0}}}});
  EXPECT_FALSE(out.liveness_rule);
  EXPECT_EQ(out.assignments[0].bid, -1);
  EXPECT_EQ(out.objective, 0.0);
  EXPECT_EQ(out.status, SolveStatus::Optimal);
}

// The primary solver fails: the exact solver decides and the round says so. Tasks 1, 2;
// agent 0: {1,2} cost 100 (410); agent 1: {1} cost 10 (290), {2} cost 10 (290). Best 410.
TEST(Coordinator, FallsBackToExactWhenPrimaryFails) {
  Coordinator c(AuctionDef{}, std::make_unique<FailingSolver>());
  c.announce(0, tasks_with_ids({1, 2}));
  const RoundOutcome out = c.allocate({{0, {{{1, 2}, 100.0}}}, {1, {{{1}, 10.0}, {{2}, 10.0}}}});
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.solver, "exact");
  EXPECT_EQ(out.status, SolveStatus::Optimal);
  EXPECT_EQ(out.assignments[0].bid, 0);
  EXPECT_EQ(out.assignments[1].bid, -1);
  EXPECT_NEAR(out.objective, 410.0, 1e-9);
}

// A primary answer that breaks a task row is not trusted either.
TEST(Coordinator, FallsBackWhenPrimaryAnswerIsNotAPacking) {
  Coordinator c(AuctionDef{}, std::make_unique<BrokenSolver>());
  c.announce(0, tasks_with_ids({1, 2}));
  const RoundOutcome out = c.allocate({{0, {{{1, 2}, 100.0}}}, {1, {{{1}, 10.0}, {{2}, 10.0}}}});
  EXPECT_TRUE(out.fallback);
  EXPECT_NEAR(out.objective, 410.0, 1e-9);
}

// An injected solver that works is used and named.
TEST(Coordinator, NamesAnInjectedSolver) {
  Coordinator c(AuctionDef{}, make_solver("exact"));
  c.announce(0, tasks_with_ids({1}));
  const RoundOutcome out = c.allocate({{0, {{{1}, 10.0}}}});
  EXPECT_EQ(out.solver, "exact");
  EXPECT_FALSE(out.fallback);
  EXPECT_EQ(out.assignments[0].bid, 0);
}

// The auction section's limits reach the solver as they are: budget, wall-clock cap and gap
// tolerance (all three off or at their defaults in the paper's scenarios).
TEST(Coordinator, SolverLimitsComeFromTheAuctionSection) {
  AuctionDef def;
  const SolverDef defaults = solver_def(def, {});
  EXPECT_EQ(defaults.budget, kDefaultSolveBudget);
  EXPECT_EQ(defaults.time_limit_ms, 0.0);
  EXPECT_EQ(defaults.gap, 0.0);
  def.solve_budget = 20000;
  def.solve_time_ms = 180.0;
  def.solve_gap = 0.01;
  const SolverDef set = solver_def(def, {});
  EXPECT_EQ(set.budget, 20000);
  EXPECT_EQ(set.time_limit_ms, 180.0);
  EXPECT_EQ(set.gap, 0.01);
}

TEST(Coordinator, UnknownSolverNameIsAnError) {
  AuctionDef def;
  def.solver = "simplex";
  EXPECT_THROW(Coordinator(def, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace mrta::allocation
