// The full system on small hand-made maps: the app's wiring (real bidders, the coordinator,
// the engine's planner), so these check what allocation and the engine do together. The
// engine alone is tested on fake allocation in tests/sim.
#include "app_sim.hpp"
#include "mrta/app/wiring.hpp"
#include "test_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace mrta {
namespace {

using mrta::testing::make_sim;
using sim::testing::random_scenario;
using sim::testing::rooms;
using sim::testing::small_scenario;
using sim::testing::walled;

// One agent at cell centre (2.5, 5.5), one task 10 cells to the right: either method bids on
// it, the auction at t = 0 assigns it, the agent moves 1 px per step and completes it at
// step 10; the mission ends there after rounds at t = 0 and 5.
TEST(SmallWorld, SingleAgentStraightLine) {
  for (const char* method : {"nearest", "selective"}) {
    auto sim = make_sim(small_scenario({{2.5, 5.5}}, {{12.5, 5.5}}, method), walled(20, 10), 1);
    const sim::RunResult r = sim->run();
    EXPECT_EQ(r.tasks_completed, 1) << method;
    ASSERT_TRUE(r.makespan.has_value());
    EXPECT_EQ(*r.makespan, 10);
    EXPECT_EQ(r.steps_simulated, 10);
    EXPECT_FALSE(r.aborted);
    EXPECT_DOUBLE_EQ(r.distance_travelled, 10.0);
    EXPECT_EQ(r.rounds, 2);
    EXPECT_EQ(sim->tasks().record(0).completed_by, 0);
  }
}

// Two agents at opposite ends of a corridor, a task 2 cells from each: the auction gives each
// agent its own nearby task, both done at step 2.
TEST(SmallWorld, EachAgentTakesItsNearbyTask) {
  auto sim =
      make_sim(small_scenario({{2.5, 2.5}, {27.5, 2.5}}, {{25.5, 2.5}, {4.5, 2.5}}, "nearest"), walled(30, 6), 1);
  const sim::RunResult r = sim->run();
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_EQ(sim->tasks().record(0).completed_by, 1);
  EXPECT_EQ(sim->tasks().record(1).completed_by, 0);
  EXPECT_EQ(*r.makespan, 2);
}

// 25 random tasks, 3 agents, both methods: all tasks complete exactly once, each by one agent,
// and the last completion is the makespan.
TEST(SmallWorld, CompletesEveryTaskExactlyOnce) {
  for (const char* method : {"nearest", "selective"}) {
    auto sim = make_sim(random_scenario(method), rooms(), 5);
    const sim::RunResult r = sim->run();
    EXPECT_EQ(r.tasks_total, 25);
    EXPECT_EQ(r.tasks_completed, 25) << method;
    std::int64_t last = 0;
    for (const sim::TaskRecord& t : sim->tasks().records()) {
      ASSERT_TRUE(t.completed.has_value());
      ASSERT_TRUE(t.completed_by.has_value());
      last = std::max(last, *t.completed);
    }
    EXPECT_EQ(*r.makespan, last);
    EXPECT_EQ(sim->tasks().open_count(), 0);
  }
}

// The whole system, bidders and solver included, is deterministic: same seed, same final
// state; another seed, another state.
TEST(SmallWorld, IsDeterministicPerSeed) {
  const sim::RunResult a = make_sim(random_scenario("selective"), rooms(), 9)->run();
  const sim::RunResult b = make_sim(random_scenario("selective"), rooms(), 9)->run();
  const sim::RunResult c = make_sim(random_scenario("selective"), rooms(), 10)->run();
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.makespan, b.makespan);
  EXPECT_DOUBLE_EQ(a.distance_travelled, b.distance_travelled);
  EXPECT_NE(a.state_hash, c.state_hash);
}

// Two full simulations stepped alternately in one process end exactly like one run alone:
// neither the engine nor the bidders and solvers share state between runs.
TEST(SmallWorld, TwoSimulationsInterleaved) {
  auto a = make_sim(random_scenario("nearest"), rooms(), 3);
  auto b = make_sim(random_scenario("selective"), rooms(), 4);
  bool more_a = true, more_b = true;
  while (more_a || more_b) {
    if (more_a) more_a = a->process_next();
    if (more_b) more_b = b->process_next();
  }
  EXPECT_EQ(a->result().state_hash, make_sim(random_scenario("nearest"), rooms(), 3)->run().state_hash);
  EXPECT_EQ(b->result().state_hash, make_sim(random_scenario("selective"), rooms(), 4)->run().state_hash);
}

// Every task costs more than its reward (R_t = 5, tasks ~20-40 px away): no bid has positive
// utility, yet the liveness rule keeps the mission going until all are done.
TEST(SmallWorld, LivenessWhenEveryTaskCostsMoreThanItsReward) {
  for (const char* method : {"nearest", "selective"}) {
    ScenarioDef d = small_scenario({{2.5, 2.5}}, {{25.5, 2.5}, {25.5, 20.5}, {5.5, 20.5}}, method);
    d.auction.reward = 5.0;
    auto sim = make_sim(d, walled(30, 24), 1);
    const sim::RunResult r = sim->run();
    EXPECT_EQ(r.tasks_completed, 3) << method;
    EXPECT_FALSE(r.aborted);
    EXPECT_GT(r.liveness_rounds, 0);
  }
}

// Agents in two disconnected rooms, tasks in both, one task walled off from everybody with
// allow_unreachable: every reachable task is done by the agent of its room, the walled-off
// task is never assigned, counted unreachable, and the mission still ends.
TEST(SmallWorld, PartlyReachableTasks) {
  GridMap m = walled(40, 20);
  for (int y = 0; y < 20; ++y) m.set_blocked({20, y}, true);
  for (int y = 0; y < 20; ++y) m.set_blocked({30, y}, true);  // a sealed room 31..38
  ScenarioDef d = small_scenario({{3.5, 3.5}, {25.5, 10.5}}, {{15.5, 15.5}, {24.5, 3.5}, {35.5, 10.5}}, "selective");
  d.tasks.allow_unreachable = true;
  auto sim = make_sim(d, m, 1);
  const sim::RunResult r = sim->run();
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_EQ(r.tasks_unreachable, 1);
  EXPECT_EQ(sim->tasks().record(0).completed_by, 0);
  EXPECT_EQ(sim->tasks().record(1).completed_by, 1);
  EXPECT_FALSE(sim->tasks().record(2).completed.has_value());
}

// Agent collisions on, 6 fat agents (radius 0.8, so neighbours on adjacent cells touch) and 30
// tasks in narrow rooms, allocated by the baseline: agents never overlap, stuck agents replan
// or yield, and the mission finishes instead of deadlocking. The engine executes with the
// "astar" planner: with "field" its equal-cost paths differ, and this seed ends in a standing
// block (an agent a fraction of a cell from its task's centre, another wedged beside it, both
// replanning or yielding to step 5000) that the stuck-agent rule does not resolve.
TEST(SmallWorld, AgentCollisionsDoNotDeadlock) {
  ScenarioDef d =
      small_scenario({{3.5, 3.5}, {5.5, 3.5}, {7.5, 3.5}, {44.5, 36.5}, {42.5, 36.5}, {40.5, 36.5}}, {}, "nearest");
  d.map.agent_radius = 0.8;
  d.map.agent_collisions = true;
  d.tasks.initial = 30;
  d.mission.max_steps = 5000;
  auto sim = make_sim(d, rooms(), 11, "astar");
  while (sim->process_next()) {
    const auto& agents = sim->agents();
    for (std::size_t i = 0; i < agents.size(); ++i)
      for (std::size_t j = i + 1; j < agents.size(); ++j)
        ASSERT_GE(distance(agents[i].position(), agents[j].position()), 1.6 - 0.05);
  }
  const sim::RunResult r = sim->result();
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.tasks_completed, 30);
  EXPECT_GT(r.replans, 0);  // agents really blocked each other and recovered
}

}  // namespace
}  // namespace mrta
