// Task deadlines and travel budgets in the engine (docs/method.md, "Task deadlines and travel
// budgets"), on fake allocation: the fakes ignore both limits, so what is tested is the
// engine's own part: expiry, the deadline stream, the budget stop and the counters.
#include "mrta/core/travel_time.hpp"
#include "mrta/sim/simulation.hpp"
#include "sim_fixture.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <set>

namespace mrta::sim {
namespace {

using testing::give;
using testing::make_fake_sim;
using testing::make_greedy_sim;
using testing::random_scenario;
using testing::rooms;
using testing::scripted;
using testing::small_scenario;
using testing::walled;

// The conversion: a task 8 px of path ahead of an agent starting at step 0 is done at step 8;
// 7.2 px at step 8 too (its waypoint is passed in step 7); 0 px at step 1; and a path that is
// 8 px up to rounding stays at step 8.
TEST(TravelTime, CompletionStepMatchesTheEngine) {
  EXPECT_EQ(completion_step(0, 8.0), 8);
  EXPECT_EQ(completion_step(0, 7.2), 8);
  EXPECT_EQ(completion_step(5, 0.0), 6);
  EXPECT_EQ(completion_step(0, 8.0 + 1e-12), 8);
  EXPECT_EQ(completion_step(10, 8.5), 19);
}

// One agent at (2.5, 2.5) on a free row, tasks at x = 10.5 (8 px) and x = 14.5 (12 px), bundle
// (0, 1). Task 0 is done at step 8. Task 1 would be done at step 12: with a deadline of 12 it
// is; with 11 it expires at step 11, is counted missed and leaves the agent's bundle, and the
// mission ends there (nothing is open).
TEST(Limits, TaskExpiresAtItsDeadlineStep) {
  for (const std::int64_t deadline : {12, 11}) {
    ScenarioDef d = small_scenario({{2.5, 2.5}}, {{10.5, 2.5}, {14.5, 2.5}});
    d.tasks.point_deadlines = {std::nullopt, deadline};
    auto f = make_fake_sim(d, walled(20, 6), 1, testing::FakeParts{{}, scripted({{0, {give(0, {0, 1})}}})});
    const RunResult r = f.sim->run();
    const TaskRecord& late = f.sim->tasks().record(1);
    EXPECT_EQ(f.sim->tasks().record(0).completed, 8);
    EXPECT_EQ(late.info.deadline, deadline);
    EXPECT_FALSE(r.aborted);
    if (deadline == 12) {
      EXPECT_EQ(late.completed, 12);
      EXPECT_EQ(r.tasks_missed, 0);
      EXPECT_EQ(r.makespan, 12);
    } else {
      EXPECT_FALSE(late.completed.has_value());
      EXPECT_EQ(late.expired, 11);
      EXPECT_EQ(r.tasks_missed, 1);
      EXPECT_EQ(r.tasks_completed, 1);
      EXPECT_EQ(r.makespan, 8);  // every task is done or expired
      EXPECT_EQ(r.steps_simulated, 11);
      ASSERT_EQ(f.sim->snapshot().expired_tasks.size(), 1u);
      EXPECT_TRUE(f.sim->agents()[0].idle()) << "the expired task left the bundle";
    }
  }
}

// Drawn deadlines come from a stream of their own: the random tasks' cells are those of the
// same seed without deadlines, and every deadline lies within min..max steps of arrival.
TEST(Limits, DrawnDeadlinesLeaveTheOtherDrawsAlone) {
  ScenarioDef plain = random_scenario();
  plain.tasks.arrival = ArrivalDef{0.2, 50};
  plain.mission.max_steps = 60;
  ScenarioDef timed = plain;
  timed.tasks.deadline = DeadlineDef{20, 40};
  auto a = make_greedy_sim(plain, rooms(), 9);
  auto b = make_greedy_sim(timed, rooms(), 9);
  a.sim->run();
  b.sim->run();
  const auto& ra = a.sim->tasks().records();
  const auto& rb = b.sim->tasks().records();
  ASSERT_GE(ra.size(), 25u);
  ASSERT_GE(rb.size(), 25u);
  std::set<std::int64_t> spans;
  for (std::size_t i = 0; i < std::min(ra.size(), rb.size()); ++i) {
    if (ra[i].created != rb[i].created) break;  // the pools differ once expiry changes max_open
    EXPECT_EQ(ra[i].info.cell, rb[i].info.cell) << i;
  }
  for (const TaskRecord& t : rb) {
    ASSERT_TRUE(t.info.deadline.has_value());
    const std::int64_t span = *t.info.deadline - t.created;
    EXPECT_GE(span, 20);
    EXPECT_LE(span, 40);
    spans.insert(span);
    if (t.completed) {
      EXPECT_LE(*t.completed, *t.info.deadline);
    }
  }
  EXPECT_GT(spans.size(), 3u) << "deadlines are drawn, not fixed";
  for (const TaskRecord& t : ra) EXPECT_FALSE(t.info.deadline.has_value());
}

// A budget of 5 px on an agent sent to a task 8 px away: it moves exactly 5 px, stops for
// good and is counted. At the round of t = 5 every agent is idle with budgets in use: no
// agent can afford the open task, so the mission ends there, not aborted, without makespan.
TEST(Limits, AgentStopsWhenItsBudgetIsSpent) {
  ScenarioDef d = small_scenario({{2.5, 2.5}}, {{10.5, 2.5}});
  d.agents[0].budget = 5.0;
  d.mission.max_steps = 30;
  auto f = make_fake_sim(d, walled(20, 6), 1, testing::FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  const RunResult r = f.sim->run();
  EXPECT_DOUBLE_EQ(f.sim->agents()[0].travelled(), 5.0);
  EXPECT_DOUBLE_EQ(f.sim->agents()[0].position().x(), 7.5);
  EXPECT_TRUE(f.sim->agents()[0].idle());
  EXPECT_EQ(r.agents_budget_stopped, 1);
  EXPECT_EQ(r.agents_budget_blocked, 1) << "the open task is 3 px away, nothing is left";
  EXPECT_EQ(r.tasks_completed, 0);
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 5);
  EXPECT_FALSE(r.makespan.has_value());
  EXPECT_TRUE(f.sim->tasks().is_open(0));
}

// One agent at (2.5, 2.5) on a free row, tasks 8, 12 and 16 px of path ahead, a budget of 13
// px: the bundle (0, 1) is 12 px. The agent does both, is idle with 1 px left, and the last
// task is 4 px away: blocked by its budget, though not stopped (budget left). Sent to task 0
// alone it has 5 px left, enough for task 1: idle, but not blocked.
TEST(Limits, AgentIdleWithUnaffordableWorkIsCountedBlocked) {
  for (const bool both : {true, false}) {
    ScenarioDef d = small_scenario({{2.5, 2.5}}, {{10.5, 2.5}, {14.5, 2.5}, {18.5, 2.5}});
    d.agents[0].budget = 13.0;
    d.mission.max_steps = 40;
    const std::vector<TaskId> bundle = both ? std::vector<TaskId>{0, 1} : std::vector<TaskId>{0};
    auto f = make_fake_sim(d, walled(21, 6), 1, testing::FakeParts{{}, scripted({{0, {give(0, bundle)}}})});
    const RunResult r = f.sim->run();
    EXPECT_TRUE(f.sim->agents()[0].idle());
    EXPECT_EQ(r.tasks_completed, both ? 2 : 1);
    EXPECT_EQ(r.agents_budget_stopped, 0);
    EXPECT_EQ(r.agents_budget_blocked, both ? 1 : 0);
    EXPECT_DOUBLE_EQ(r.budget_left, both ? 1.0 : 5.0);
    EXPECT_FALSE(r.aborted) << "every agent idle with budgets in use ends the mission";
  }
}

// Agents without a budget are never counted, nor is a budgeted agent with nothing left to do,
// nor one whose only open task no path reaches; a spent agent with reachable work is.
TEST(Limits, BlockedCountsOnlyBudgetedAgentsWithReachableWork) {
  GridMap map = walled(30, 6);
  for (int y = 0; y < 6; ++y) map.set_blocked({24, y}, true);  // x >= 25 is cut off
  ScenarioDef d = small_scenario({{2.5, 2.5}, {2.5, 4.5}}, {{10.5, 2.5}, {20.5, 2.5}, {27.5, 3.5}});
  d.tasks.allow_unreachable = true;
  d.agents[0].budget = 8.0;  // exactly task 0, then spent; task 1 is 10 px further
  d.mission.max_steps = 40;
  auto f = make_fake_sim(d, map, 1, testing::FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  const RunResult r = f.sim->run();
  EXPECT_EQ(r.tasks_completed, 1);
  EXPECT_EQ(r.agents_budget_stopped, 1);
  EXPECT_EQ(r.agents_budget_blocked, 1) << "agent 1 has no budget";
  EXPECT_DOUBLE_EQ(r.budget_left, 0.0);

  ScenarioDef cut = small_scenario({{2.5, 2.5}}, {{27.5, 3.5}});
  cut.tasks.allow_unreachable = true;
  cut.agents[0].budget = 3.0;
  cut.mission.max_steps = 20;
  auto g = make_fake_sim(cut, map, 1, testing::FakeParts{{}, scripted({})});
  const RunResult rc = g.sim->run();
  EXPECT_EQ(rc.tasks_unreachable, 1);
  EXPECT_EQ(rc.agents_budget_blocked, 0) << "no path, so the budget is not what holds it";
}

// The agent's own bidder sees what is left of its budget; agents without one see none.
TEST(Limits, BidderSeesTheRemainingBudget) {
  ScenarioDef d = small_scenario({{2.5, 2.5}, {2.5, 3.5}}, {{10.5, 2.5}, {12.5, 3.5}});
  d.agents[0].budget = 20.0;
  std::vector<std::optional<double>> seen;
  auto f = make_fake_sim(d, walled(20, 6), 1,
                         testing::FakeParts{[&](const Announcement&, const AgentState& self) {
                                              if (self.id == 0) seen.push_back(self.budget);
                                              if (self.id == 1) {
                                                EXPECT_FALSE(self.budget.has_value());
                                              }
                                              return BidSet{};
                                            },
                                            scripted({{0, {give(0, {0}), give(1, {1})}}})});
  f.sim->run();
  ASSERT_GE(seen.size(), 2u);
  EXPECT_DOUBLE_EQ(*seen[0], 20.0);
  EXPECT_DOUBLE_EQ(*seen[1], 15.0);  // 5 steps later
}

}  // namespace
}  // namespace mrta::sim
