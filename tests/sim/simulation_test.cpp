// The engine on fake allocation: the fakes decide who does what, so every expectation below
// follows from the engine's own rules (docs/method.md): 1 map unit of path per step, rounds
// every `auction.period` steps from t = 0, and per step t the phases completions, arrival,
// auction, snapshot, physics step t -> t + 1.
#include "mrta/sim/simulation.hpp"

#include "sim_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrta::sim {
namespace {

using testing::bid_target_or_each_task;
using testing::CallLog;
using testing::cheapest_first;
using testing::FakeParts;
using testing::FakeSim;
using testing::give;
using testing::make_fake_sim;
using testing::make_greedy_sim;
using testing::random_scenario;
using testing::rooms;
using testing::scripted;
using testing::small_scenario;
using testing::walled;

/// A frame sink that keeps the step and the first agent's position of every frame.
struct FrameRecorder : FrameSink {
  std::vector<std::int64_t> times;
  std::vector<Vec2> positions;
  CallLog* log = nullptr;
  void on_frame(const WorldSnapshot& s) override {
    times.push_back(s.time);
    positions.push_back(s.agents.at(0).position);
    if (log) log->push_back("frame @" + std::to_string(s.time));
  }
};

/// A clock that advances 1 ms every time it is read.
struct TickingClock : StageClock {
  double now = 0.0;
  double now_ms() override { return now += 1.0; }
};

// One agent at (2.5, 2.5) on a free row; tasks 0, 1, 2 at x = 10.5, 14.5, 6.5. Bundle (2, 0, 1)
// is done at steps 4, 8, 12; bundle (1, 0, 2) at steps 12 (task 1), 16 (task 0), 20 (task 2):
// the engine follows the assigned order, not the nearest task.
TEST(Simulation, ExecutesTheAssignedBundleInOrder) {
  struct Case {
    std::vector<TaskId> bundle;
    std::vector<std::int64_t> done_at;  ///< per task id
  };
  for (const Case& c : {Case{{2, 0, 1}, {8, 12, 4}}, Case{{1, 0, 2}, {16, 12, 20}}}) {
    const ScenarioDef d = small_scenario({{2.5, 2.5}}, {{10.5, 2.5}, {14.5, 2.5}, {6.5, 2.5}});
    FakeSim f = make_fake_sim(d, walled(20, 6), 1, FakeParts{{}, scripted({{0, {give(0, c.bundle)}}})});
    const RunResult r = f.sim->run();
    std::vector<TaskId> order;
    for (const TaskInfo& t : f.sim->tasks().completed_tasks()) order.push_back(t.id);
    EXPECT_EQ(order, c.bundle);
    for (TaskId t = 0; t < 3; ++t) {
      EXPECT_EQ(f.sim->tasks().record(t).completed, c.done_at[static_cast<std::size_t>(t)]) << t;
      EXPECT_EQ(f.sim->tasks().record(t).completed_by, 0);
    }
    EXPECT_EQ(r.makespan, c.done_at[static_cast<std::size_t>(c.bundle.back())]);
    EXPECT_DOUBLE_EQ(r.distance_travelled, static_cast<double>(*r.makespan));
    EXPECT_FALSE(r.aborted);
  }
}

// Agent 0 at (2.5, 5.5) heads for the task at (12.5, 5.5). At the round of t = 5 it has moved
// 5 px to (7.5, 5.5), on a cell centre: it plans from the next cell (8, 5), 1 px ahead, and
// its target is 5 px of path away. At t = 0 it was at rest: start (2, 5), offset 0, no target.
TEST(Simulation, BidderSeesItsAgentsState) {
  const ScenarioDef d = small_scenario({{2.5, 5.5}}, {{12.5, 5.5}});
  FakeSim f = make_fake_sim(d, walled(20, 10), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  f.sim->run();
  const auto& calls = f.bidders[0]->calls;
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].state.start, (Cell{2, 5}));
  EXPECT_DOUBLE_EQ(calls[0].state.start_offset, 0.0);
  EXPECT_FALSE(calls[0].state.current_target.has_value());
  EXPECT_DOUBLE_EQ(calls[1].state.position.x(), 7.5);
  EXPECT_DOUBLE_EQ(calls[1].state.position.y(), 5.5);
  EXPECT_EQ(calls[1].state.start, (Cell{8, 5}));
  EXPECT_DOUBLE_EQ(calls[1].state.start_offset, 1.0);
  EXPECT_EQ(calls[1].state.current_target, 0);
  EXPECT_DOUBLE_EQ(calls[1].state.distance_to_target, 5.0);
}

// A start on a cell corner (2, 5) first steps sqrt(0.5) = 0.707 to the cell centre, then 10
// cells: the task is reached during step 11 (10.707 px of path). The bidder saw that offset.
TEST(Simulation, StartOffsetCountsInTravel) {
  const ScenarioDef d = small_scenario({{2.0, 5.0}}, {{12.5, 5.5}});
  FakeSim f = make_fake_sim(d, walled(20, 10), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  const RunResult r = f.sim->run();
  ASSERT_TRUE(r.makespan.has_value());
  EXPECT_EQ(*r.makespan, 11);
  EXPECT_NEAR(r.distance_travelled, 10.0 + std::sqrt(0.5), 1e-9);
  EXPECT_EQ(f.bidders[0]->calls.at(0).state.start, (Cell{2, 5}));
  EXPECT_NEAR(f.bidders[0]->calls.at(0).state.start_offset, std::sqrt(0.5), 1e-12);
}

// Agent 0 is sent to a task 10 px away; agent 1 at (2.5, 4.5) gets an empty assignment at
// t = 0 and none later: it never moves (travels 0) while agent 0 completes the task at t = 10.
TEST(Simulation, AgentGivenNothingStaysPut) {
  const ScenarioDef d = small_scenario({{2.5, 2.5}, {2.5, 4.5}}, {{12.5, 2.5}});
  FakeSim f = make_fake_sim(d, walled(20, 8), 1, FakeParts{{}, scripted({{0, {give(0, {0}), give(1, {})}}})});
  while (f.sim->process_next()) {
    ASSERT_EQ(f.sim->agents()[1].position(), Vec2(2.5, 4.5)) << "t = " << f.sim->time();
    ASSERT_TRUE(f.sim->agents()[1].idle());
  }
  EXPECT_DOUBLE_EQ(f.sim->agents()[1].travelled(), 0.0);
  EXPECT_EQ(f.sim->tasks().record(0).completed, 10);
  EXPECT_EQ(f.sim->tasks().record(0).completed_by, 0);
}

// An agent heading for a task 14 px away is given an empty bundle at t = 5: it stops at
// (7.5, 2.5) and stays there, idle, until the abort at max_steps 20; the task stays open.
TEST(Simulation, EmptyAssignmentStopsAMovingAgent) {
  ScenarioDef d = small_scenario({{2.5, 2.5}}, {{16.5, 2.5}});
  d.mission.max_steps = 20;
  FakeSim f = make_fake_sim(d, walled(20, 6), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}, {5, {give(0, {})}}})});
  const RunResult r = f.sim->run();
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 20);
  EXPECT_EQ(r.tasks_completed, 0);
  EXPECT_DOUBLE_EQ(r.distance_travelled, 5.0);
  EXPECT_EQ(f.sim->agents()[0].position(), Vec2(7.5, 2.5));
  EXPECT_TRUE(f.sim->agents()[0].idle());
  EXPECT_TRUE(f.sim->agents()[0].bundle().empty());
}

// The only task is 28 px away, completed at t = 28. With period 5 the rounds are at
// t = 0, 5, ..., 25 (6 rounds); with period 3 at t = 0, 3, ..., 27 (10 rounds). Each round
// announces, asks every bidder once and allocates once, and the observer sees each round.
TEST(Simulation, AuctionRunsEveryPeriod) {
  for (int period : {5, 3}) {
    ScenarioDef d = small_scenario({{2.5, 2.5}}, {{30.5, 2.5}});
    d.auction.period = period;
    FakeSim f = make_fake_sim(d, walled(34, 6), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}})});
    std::vector<std::int64_t> observed;
    f.sim->on_round([&](const RoundRecord& round) { observed.push_back(round.time); });
    const RunResult r = f.sim->run();
    std::vector<std::int64_t> expected;
    for (std::int64_t t = 0; t < 28; t += period) expected.push_back(t);
    std::vector<std::int64_t> announced, asked;
    for (const Announcement& a : f.auctioneer->announced) announced.push_back(a.time);
    for (const testing::BidCall& c : f.bidders[0]->calls) asked.push_back(c.announcement.time);
    EXPECT_EQ(announced, expected) << "period " << period;
    EXPECT_EQ(asked, expected);
    EXPECT_EQ(observed, expected);
    EXPECT_EQ(f.auctioneer->received.size(), expected.size());
    EXPECT_EQ(r.rounds, static_cast<int>(expected.size()));
    EXPECT_EQ(r.makespan, 28);
  }
}

// An arrival stream that draws nothing (probability 0) and no initial tasks: with nothing
// open no round is held, and the mission, which a stream never ends, runs to max_steps 12.
TEST(Simulation, NoRoundWithoutOpenTasks) {
  ScenarioDef d = small_scenario({{2.5, 2.5}}, {});
  d.tasks.arrival = ArrivalDef{0.0, 50};
  d.mission.max_steps = 12;
  FakeSim f = make_fake_sim(d, walled(10, 6), 1, FakeParts{bid_target_or_each_task, cheapest_first});
  const RunResult r = f.sim->run();
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 12);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_TRUE(f.bidders[0]->calls.empty());
  EXPECT_TRUE(f.auctioneer->announced.empty());
}

// Three agents; task 0 at (8.5, 6.5) goes to agent 1 at (2.5, 6.5), 6 px away: completed at
// t = 6 by agent 1, and every bidder (not only the winner's) is told to forget task 0, once,
// at that step. Task 1 is never assigned; the round at t = 10 announces only task 1.
TEST(Simulation, CompletionIsForgottenByEveryBidder) {
  ScenarioDef d = small_scenario({{2.5, 2.5}, {2.5, 6.5}, {17.5, 6.5}}, {{8.5, 6.5}, {12.5, 2.5}});
  d.mission.max_steps = 12;
  FakeSim f = make_fake_sim(d, walled(20, 10), 1, FakeParts{{}, scripted({{0, {give(1, {0})}}})});
  while (f.sim->process_next()) {
    for (const testing::FakeBidder* b : f.bidders)
      ASSERT_EQ(b->forgotten.size(), f.sim->time() >= 6 ? 1u : 0u) << "t = " << f.sim->time();
  }
  for (const testing::FakeBidder* b : f.bidders) EXPECT_EQ(b->forgotten, std::vector<TaskId>{0});
  EXPECT_EQ(f.sim->tasks().record(0).completed, 6);
  EXPECT_EQ(f.sim->tasks().record(0).completed_by, 1);
  EXPECT_TRUE(f.sim->agents()[1].bundle().empty());
  ASSERT_EQ(f.auctioneer->announced.size(), 3u);
  ASSERT_EQ(f.auctioneer->announced[2].tasks.size(), 1u);
  EXPECT_EQ(f.auctioneer->announced[2].tasks[0].id, 1);
}

// The calls of a 12-step mission with rounds at 0, 5, 10, frames asked at 0 and 10, and the
// only assigned task reached at t = 10: at t = 10 the completion (forget) comes first, then
// the round (announce, bid, allocate), then the frame. Max steps 12 ends it without a frame.
TEST(Simulation, PhasesOfAStepComeInOrder) {
  ScenarioDef d = small_scenario({{2.5, 2.5}}, {{12.5, 2.5}, {12.5, 4.5}});
  d.mission.max_steps = 12;
  CallLog log;
  FakeSim f = make_fake_sim(d, walled(20, 8), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}}), nullptr, &log});
  FrameRecorder frames;
  frames.log = &log;
  f.sim->attach({&frames, {0, 10}, 0});
  f.sim->run();
  const CallLog expected = {"announce @0", "bid 0 @0", "allocate @0",  "frame @0",  "announce @5",  "bid 0 @5",
                            "allocate @5", "forget 0", "announce @10", "bid 0 @10", "allocate @10", "frame @10"};
  EXPECT_EQ(log, expected);
}

// Arrivals with probability 1 add one task every step from t = 0, before the round: the
// announcement of t = 5 holds tasks 0..5, the newest created at 5. Steps 0..10 run before
// the abort at 11, so 11 tasks in all, task k created at step k.
TEST(Simulation, ArrivalComesBeforeTheAuction) {
  ScenarioDef d = small_scenario({{2.5, 2.5}}, {});
  d.tasks.arrival = ArrivalDef{1.0, 100};
  d.mission.max_steps = 11;
  FakeSim f = make_fake_sim(d, walled(20, 10), 1, FakeParts{});
  const RunResult r = f.sim->run();
  EXPECT_EQ(r.tasks_total, 11);
  for (const TaskRecord& t : f.sim->tasks().records()) EXPECT_EQ(t.created, t.info.id);
  ASSERT_EQ(f.auctioneer->announced.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Announcement& a = f.auctioneer->announced[k];
    ASSERT_EQ(a.tasks.size(), static_cast<std::size_t>(a.time) + 1);
    EXPECT_EQ(a.tasks.back().id, a.time);
  }
}

// max_steps 7 with the only task 10 steps away: aborted at 7 with the agent 7 px along,
// nothing completed, no makespan.
TEST(Simulation, AbortsAtMaxSteps) {
  ScenarioDef d = small_scenario({{2.5, 5.5}}, {{12.5, 5.5}});
  d.mission.max_steps = 7;
  FakeSim f = make_fake_sim(d, walled(20, 10), 1, FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  const RunResult r = f.sim->run();
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 7);
  EXPECT_EQ(r.tasks_completed, 0);
  EXPECT_FALSE(r.makespan.has_value());
  EXPECT_EQ(f.sim->agents()[0].position(), Vec2(9.5, 5.5));
  EXPECT_FALSE(f.sim->process_next());
}

// 25 random tasks, 3 agents, greedy fakes: all tasks complete exactly once, each by one agent,
// the last completion is the makespan, and every bidder was told of every completion in
// completion order.
TEST(Simulation, CompletesEveryTaskExactlyOnce) {
  FakeSim f = make_greedy_sim(random_scenario(), rooms(), 5);
  const RunResult r = f.sim->run();
  EXPECT_EQ(r.tasks_total, 25);
  EXPECT_EQ(r.tasks_completed, 25);
  EXPECT_FALSE(r.aborted);
  std::int64_t last = 0;
  for (const TaskRecord& t : f.sim->tasks().records()) {
    ASSERT_TRUE(t.completed.has_value());
    ASSERT_TRUE(t.completed_by.has_value());
    last = std::max(last, *t.completed);
  }
  EXPECT_EQ(*r.makespan, last);
  EXPECT_EQ(f.sim->tasks().open_count(), 0);
  std::vector<TaskId> order;
  for (const TaskInfo& t : f.sim->tasks().completed_tasks()) order.push_back(t.id);
  for (const testing::FakeBidder* b : f.bidders) EXPECT_EQ(b->forgotten, order);
}

// The engine's own randomness (task draws) is seeded: same seed, same final state; another
// seed, other tasks and another state.
TEST(Simulation, IsDeterministicPerSeed) {
  const RunResult a = make_greedy_sim(random_scenario(), rooms(), 9).sim->run();
  const RunResult b = make_greedy_sim(random_scenario(), rooms(), 9).sim->run();
  const RunResult c = make_greedy_sim(random_scenario(), rooms(), 10).sim->run();
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.makespan, b.makespan);
  EXPECT_DOUBLE_EQ(a.distance_travelled, b.distance_travelled);
  EXPECT_NE(a.state_hash, c.state_hash);
}

// Two simulations stepped alternately in one process end exactly like one run alone.
TEST(Simulation, TwoSimulationsInterleaved) {
  FakeSim a = make_greedy_sim(random_scenario(), rooms(), 3);
  FakeSim b = make_greedy_sim(random_scenario(), rooms(), 4);
  bool more_a = true, more_b = true;
  while (more_a || more_b) {
    if (more_a) more_a = a.sim->process_next();
    if (more_b) more_b = b.sim->process_next();
  }
  EXPECT_EQ(a.sim->result().state_hash, make_greedy_sim(random_scenario(), rooms(), 3).sim->run().state_hash);
  EXPECT_EQ(b.sim->result().state_hash, make_greedy_sim(random_scenario(), rooms(), 4).sim->run().state_hash);
  EXPECT_NE(a.sim->result().state_hash, b.sim->result().state_hash);
}

// Arrivals with probability 0.5 and at most 4 open: the pool never holds more than 4 open
// tasks, tasks keep arriving, and the mission runs until the abort at 300.
TEST(Simulation, ArrivalsRespectMaxOpen) {
  ScenarioDef d = small_scenario({{3.5, 3.5}, {40.5, 30.5}}, {});
  d.tasks.arrival = ArrivalDef{0.5, 4};
  d.mission.max_steps = 300;
  FakeSim f = make_greedy_sim(d, rooms(), 2);
  while (f.sim->process_next()) ASSERT_LE(f.sim->tasks().open_count(), 4);
  const RunResult r = f.sim->result();
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 300);
  EXPECT_GT(r.tasks_total, 20);
  EXPECT_GT(r.tasks_completed, 10);
  for (const TaskRecord& t : f.sim->tasks().records()) EXPECT_GE(t.created, 0);
}

// Two disconnected rooms (wall at x = 20) and a sealed one (x 31..38) with one task each.
// Agent 1 at (25.5, 10.5) is first sent to the sealed task: no path, so it stays put; at
// t = 5 it gets task 1, 6 + sqrt 2 = 7.41 px away, done at t = 13. Agent 0 does task 0,
// 12 diagonals = 16.97 px away, at t = 17. Then only the unreachable task is open: the mission
// ends at 17, not aborted, with one task counted unreachable.
TEST(Simulation, PartlyReachableTasks) {
  GridMap m = walled(40, 20);
  for (int y = 0; y < 20; ++y) m.set_blocked({20, y}, true);
  for (int y = 0; y < 20; ++y) m.set_blocked({30, y}, true);
  ScenarioDef d = small_scenario({{3.5, 3.5}, {25.5, 10.5}}, {{15.5, 15.5}, {24.5, 3.5}, {35.5, 10.5}});
  d.tasks.allow_unreachable = true;
  FakeSim f = make_fake_sim(d, m, 1, FakeParts{{}, scripted({{0, {give(0, {0}), give(1, {2})}}, {5, {give(1, {1})}}})});
  const RunResult r = f.sim->run();
  EXPECT_FALSE(f.sim->tasks().record(2).reachable);
  EXPECT_EQ(f.bidders[1]->calls.at(1).state.position, Vec2(25.5, 10.5));
  EXPECT_EQ(f.sim->tasks().record(1).completed, 13);
  EXPECT_EQ(f.sim->tasks().record(1).completed_by, 1);
  EXPECT_EQ(f.sim->tasks().record(0).completed, 17);
  EXPECT_EQ(f.sim->tasks().record(0).completed_by, 0);
  EXPECT_FALSE(f.sim->tasks().record(2).completed.has_value());
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.steps_simulated, 17);
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_EQ(r.tasks_unreachable, 1);
  EXPECT_EQ(r.makespan, 17);
}

/// Runs `f` to its end, asserting after every event that no two agent bodies of radius
/// `radius` overlap (a float tolerance of 0.05 map units).
void run_without_overlap(FakeSim& f, double radius) {
  while (f.sim->process_next()) {
    const auto& agents = f.sim->agents();
    for (std::size_t i = 0; i < agents.size(); ++i)
      for (std::size_t j = i + 1; j < agents.size(); ++j)
        ASSERT_GE(distance(agents[i].position(), agents[j].position()), 2.0 * radius - 0.05)
            << "agents " << i << ", " << j << " at t = " << f.sim->time();
  }
}

/// Six fat agents (radius 0.8, so neighbours on adjacent cells touch) with agent collisions
/// on and 30 random tasks in the rooms() map, greedy fakes, run without overlap to `max_steps`.
RunResult run_crowded_rooms(std::int64_t max_steps, std::uint64_t seed = 11) {
  ScenarioDef d = small_scenario({{3.5, 3.5}, {5.5, 3.5}, {7.5, 3.5}, {44.5, 36.5}, {42.5, 36.5}, {40.5, 36.5}}, {});
  d.map.agent_radius = 0.8;
  d.map.agent_collisions = true;
  d.tasks.initial = 30;
  d.mission.max_steps = max_steps;
  FakeSim f = make_greedy_sim(d, rooms(), seed);
  run_without_overlap(f, 0.8);
  return f.sim->result();
}

// Agent collisions on, two agents of radius 0.8 on one row swap places: 16 px apart, each
// sent to the other's start. Head on, they block each other, replan around the other's body
// and pass: both tasks done, later than the 16 steps of a free path, bodies never overlapping.
TEST(Simulation, HeadOnAgentsDetour) {
  ScenarioDef d = small_scenario({{3.5, 5.5}, {19.5, 5.5}}, {{19.5, 5.5}, {3.5, 5.5}});
  d.map.agent_radius = 0.8;
  d.map.agent_collisions = true;
  d.mission.max_steps = 200;
  FakeSim f = make_fake_sim(d, walled(24, 12), 1, FakeParts{{}, scripted({{0, {give(0, {0}), give(1, {1})}}})});
  run_without_overlap(f, 0.8);
  const RunResult r = f.sim->result();
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_EQ(f.sim->tasks().record(0).completed_by, 0);
  EXPECT_EQ(f.sim->tasks().record(1).completed_by, 1);
  EXPECT_GT(*f.sim->tasks().record(0).completed, 16);
  EXPECT_GT(*f.sim->tasks().record(1).completed, 16);
  EXPECT_GT(r.replans, 0);
}

// The crowded rooms for 1000 steps: bodies never overlap, agents really block each other
// (replans), and tasks get done meanwhile.
TEST(Simulation, CrowdedAgentsNeverOverlap) {
  const RunResult r = run_crowded_rooms(1000);
  EXPECT_GT(r.replans, 0);
  EXPECT_GE(r.tasks_completed, 20);
}

// The crowded rooms to completion finish instead of deadlocking. Seed 11 used to deadlock: two
// pairs stood still by step 5000, in each one agent a fraction of a cell from its task's
// centre with the other's body in the way, the other with its way out closed by the first.
// Stepping aside breaks it (side_steps > 0), and every seed finishes, bodies never overlapping.
TEST(Simulation, CrowdedAgentsDoNotDeadlock) {
  const RunResult r = run_crowded_rooms(5000);
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.tasks_completed, 30);
  EXPECT_GT(r.side_steps, 0);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const RunResult s = run_crowded_rooms(5000, seed);
    EXPECT_FALSE(s.aborted) << "seed " << seed;
    EXPECT_EQ(s.tasks_completed, 30) << "seed " << seed;
  }
}

// Frames: a sink asking for steps 0, 3 and 8 gets exactly those, in order, with the agent where
// the motion says (step 3: 3 px along); a sink asking every 4 steps gets 0, 4, 8 and the last
// step, 10, where the mission ends.
TEST(Simulation, DeliversRequestedFrames) {
  FrameRecorder listed, periodic;
  FakeSim f = make_fake_sim(small_scenario({{2.5, 5.5}}, {{12.5, 5.5}}), walled(20, 10), 1,
                            FakeParts{{}, scripted({{0, {give(0, {0})}}})});
  f.sim->attach({&listed, {0, 3, 8}, 0});
  f.sim->attach({&periodic, {}, 4});
  f.sim->run();
  EXPECT_EQ(listed.times, (std::vector<std::int64_t>{0, 3, 8}));
  EXPECT_NEAR(listed.positions[0].x(), 2.5, 1e-12);
  EXPECT_NEAR(listed.positions[1].x(), 5.5, 1e-12);
  EXPECT_NEAR(listed.positions[2].x(), 10.5, 1e-12);
  EXPECT_EQ(periodic.times, (std::vector<std::int64_t>{0, 4, 8, 10}));
  EXPECT_NEAR(periodic.positions[3].x(), 12.5, 1e-12);
  EXPECT_THROW(f.sim->attach({&listed, {1}, 0}), std::logic_error);
}

// What reaches the auctioneer is each bidder's bids, unchanged, in agent order, and nothing
// of the agents' states or of the bids' private breakdown; each bidder is given only its own
// agent's state and the auctioneer's announcement. Bidder i bids (i) at cost 10 + i and (0, 1)
// at 30 + i, with a private breakdown and 2 planner calls, 5 cache hits.
TEST(Simulation, AuctioneerGetsOnlyTheBids) {
  auto bidding = [](const Announcement&, const AgentState& self) {
    BidSet s;
    s.bids = {Bid{{self.id}, 10.0 + self.id}, Bid{{0, 1}, 30.0 + self.id}};
    s.details = {BidDetail{7.0, 3.0}, BidDetail{25.0, 5.0}};
    s.stats.planner_calls = 2;
    s.stats.cache_hits = 5;
    return s;
  };
  ScenarioDef d = small_scenario({{2.5, 2.5}, {2.5, 6.5}}, {{6.5, 2.5}, {6.5, 6.5}});
  FakeSim f = make_fake_sim(d, walled(12, 10), 1, FakeParts{bidding, scripted({{0, {give(0, {0}), give(1, {1})}}})});
  std::vector<RoundRecord> rounds;
  f.sim->on_round([&](const RoundRecord& round) { rounds.push_back(round); });
  const RunResult r = f.sim->run();
  ASSERT_EQ(f.auctioneer->received.size(), 1u);  // both tasks done at t = 4, before t = 5
  const std::vector<AgentBids>& got = f.auctioneer->received[0];
  ASSERT_EQ(got.size(), 2u);
  for (AgentId i = 0; i < 2; ++i) {
    const AgentBids& a = got[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.agent, i);
    ASSERT_EQ(a.bids.size(), 2u);
    EXPECT_EQ(a.bids[0].tasks, std::vector<TaskId>{i});
    EXPECT_DOUBLE_EQ(a.bids[0].cost, 10.0 + i);
    EXPECT_EQ(a.bids[1].tasks, (std::vector<TaskId>{0, 1}));
    EXPECT_DOUBLE_EQ(a.bids[1].cost, 30.0 + i);
    const testing::BidCall& call = f.bidders[static_cast<std::size_t>(i)]->calls.at(0);
    EXPECT_EQ(call.state.id, i);
    EXPECT_EQ(call.state.position, d.agents[static_cast<std::size_t>(i)].start);
    EXPECT_EQ(call.announcement.time, f.auctioneer->announced[0].time);
    ASSERT_EQ(call.announcement.tasks.size(), 2u);
    EXPECT_EQ(call.announcement.tasks[1].cell, (Cell{6, 6}));
    // The simulator's full view keeps what the auctioneer never sees.
    EXPECT_EQ(rounds.at(0).log.agents[static_cast<std::size_t>(i)].state.position, call.state.position);
    EXPECT_DOUBLE_EQ(rounds.at(0).log.agents[static_cast<std::size_t>(i)].details[0].penalty, 3.0);
  }
  EXPECT_EQ(r.planner_calls, 4);
  EXPECT_EQ(r.cache_hits, 10);
  EXPECT_EQ(r.makespan, 4);
}

// What the auctioneer reports is counted: a fallback at t = 0 and the liveness rule at t = 5
// and 10 give 3 rounds, 1 fallback, 2 liveness rounds; with a clock advancing 1 ms per read,
// every bid and every solve takes 1 ms.
TEST(Simulation, CountsWhatTheAuctioneerReports) {
  auto deciding = [](std::int64_t time, const std::vector<AgentBids>&) {
    RoundOutcome out;
    out.status = SolveStatus::Feasible;
    if (time == 0) out.assignments = {give(0, {0})};
    out.fallback = time == 0;
    out.liveness_rule = time > 0;
    return out;
  };
  TickingClock clock;
  FakeSim f = make_fake_sim(small_scenario({{2.5, 2.5}, {2.5, 4.5}}, {{14.5, 2.5}}), walled(20, 8), 1,
                            FakeParts{{}, deciding, &clock});
  const RunResult r = f.sim->run();
  EXPECT_EQ(r.rounds, 3);
  EXPECT_EQ(r.solver_fallbacks, 1);
  EXPECT_EQ(r.liveness_rounds, 2);
  EXPECT_DOUBLE_EQ(r.bid_ms, 1.0);
  EXPECT_DOUBLE_EQ(r.solve_ms, 1.0);
  EXPECT_EQ(r.makespan, 12);
}

// A Simulation needs an allocation method with an onboard half for every agent and a planner
// factory.
TEST(Simulation, RejectsMissingParts) {
  const ScenarioDef d = small_scenario({{2.5, 2.5}, {4.5, 2.5}}, {{6.5, 2.5}});
  auto parts = [&](std::size_t bidders, bool auctioneer) {
    SimulationParts p;
    p.map = std::make_shared<const GridMap>(walled(10, 6));
    p.inflated = p.map;
    std::vector<std::unique_ptr<testing::FakeBidder>> sides;
    for (std::size_t i = 0; i < bidders; ++i) sides.push_back(std::make_unique<testing::FakeBidder>());
    if (auctioneer)
      p.method =
          std::make_unique<testing::FakeMethod>(std::move(sides), std::make_unique<testing::FakeAuctioneer>(), nullptr);
    p.planner_factory = [](std::shared_ptr<const GridMap> m) { return planning::make_travel_cost("field", m); };
    return p;
  };
  EXPECT_THROW(Simulation(d, 1, parts(1, true)), std::invalid_argument);
  EXPECT_THROW(Simulation(d, 1, parts(2, false)), std::invalid_argument);
  EXPECT_NO_THROW(Simulation(d, 1, parts(2, true)));
}

}  // namespace
}  // namespace mrta::sim
