// Map events on the full system (the app's wiring, real bidders): paths replanned when a
// passage closes, agents pushed out of new rock, tasks cut off and reopened, sensing ranges,
// and the repaired caches giving the very run that planners without caches give.
#include "app_sim.hpp"
#include "mrta/allocation/methods.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/core/map_change.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "test_worlds.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mrta {
namespace {

using mrta::testing::make_sim;
using sim::testing::rooms;
using sim::testing::small_scenario;
using sim::testing::walled;

MapEventDef rect_event(std::int64_t at, bool block, int x0, int y0, int x1, int y1) {
  MapEventDef e;
  e.at = at;
  e.kind = block ? MapEventDef::Kind::Block : MapEventDef::Kind::Clear;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  return e;
}

// 30x12, a wall along y = 5 for x in 4..24: the upper corridor joins the lower one at both ends.
GridMap two_corridors() {
  GridMap m = walled(30, 12);
  for (int x = 4; x <= 24; ++x) m.set_blocked({x, 5}, true);
  return m;
}

// The agent runs east along the upper corridor to a task 20 cells away. At step 5 (agent at
// x = 7.5) rock fills the corridor at x = 12: knowing it at once, the agent replans then and
// goes round through the lower corridor; without the event it takes 20 steps.
TEST(MapEvents, ClosedPassageIsReplannedAtOnce) {
  ScenarioDef def = small_scenario({{2.5, 2.5}}, {{22.5, 2.5}}, "selective");
  const sim::RunResult direct = make_sim(def, two_corridors())->run();
  EXPECT_EQ(*direct.makespan, 20);
  def.map.events = {rect_event(5, true, 12, 1, 12, 4)};
  auto sim = make_sim(def, two_corridors());
  const sim::RunResult r = sim->run();
  EXPECT_EQ(r.map_events, 1);
  EXPECT_EQ(r.path_replans, 1);
  EXPECT_EQ(r.agents_pushed, 0);
  EXPECT_EQ(r.tasks_completed, 1);
  ASSERT_TRUE(r.makespan.has_value());
  EXPECT_GT(*r.makespan, 40);  // back west to x = 3, down, east to x = 25, up, west to 22
  EXPECT_TRUE(sim->snapshot().map->blocked({12, 3}));
}

// With a sensing range of 3 the agent sees the rock only from x = 9.5 on (cell centre 12.5 in
// range): it walks on for 2 steps after the event before it turns, so it arrives later.
TEST(MapEvents, SensingRangeDelaysTheReplan) {
  ScenarioDef def = small_scenario({{2.5, 2.5}}, {{22.5, 2.5}}, "selective");
  def.map.events = {rect_event(5, true, 12, 1, 12, 4)};
  const sim::RunResult global = make_sim(def, two_corridors())->run();
  def.map.sensing_range = 3.0;
  const sim::RunResult ranged = make_sim(def, two_corridors())->run();
  EXPECT_EQ(ranged.path_replans, 1);
  EXPECT_EQ(ranged.tasks_completed, 1);
  EXPECT_GT(ranged.distance_travelled, global.distance_travelled + 1.0);
  EXPECT_GT(*ranged.makespan, *global.makespan);
}

// 20x8 with the task beyond a column x = 10 that closes at step 2 and opens one cell at step
// 40: the task stays open and counted, the agent waits, the mission waits for the reopening,
// and the task is done after step 40. With no reopening the mission ends at once, unfinished.
TEST(MapEvents, CutOffTaskWaitsForTheReopening) {
  ScenarioDef def = small_scenario({{2.5, 3.5}}, {{17.5, 3.5}}, "nearest");
  def.map.events = {rect_event(2, true, 10, 1, 10, 6), rect_event(40, false, 10, 3, 10, 3)};
  auto sim = make_sim(def, walled(20, 8));
  const sim::RunResult r = sim->run();
  EXPECT_EQ(r.tasks_cut_off, 1);
  EXPECT_EQ(r.tasks_completed, 1);
  EXPECT_FALSE(r.aborted);
  ASSERT_TRUE(r.makespan.has_value());
  EXPECT_GT(*r.makespan, 40);
  EXPECT_EQ(r.path_replans, 1);
  EXPECT_DOUBLE_EQ(r.distance_travelled, 15.0);  // 2 cells, a wait in place, then 13 cells

  def.map.events.pop_back();
  const sim::RunResult stuck = make_sim(def, walled(20, 8))->run();
  EXPECT_EQ(stuck.tasks_completed, 0);
  EXPECT_EQ(stuck.tasks_unreachable, 1);
  EXPECT_FALSE(stuck.aborted);
  EXPECT_LE(stuck.steps_simulated, 3);
}

// The same with a sensing range of 3 and the gap opened at (10, 6), out of the waiting agent's
// sight: the agent walks on to x = 7.5 before it sees the rock, finds no task it can reach and
// waits; stranded, it is given the true map at the round of step 40 and goes through the gap.
TEST(MapEvents, StrandedAgentLearnsOfAReopeningOutOfSight) {
  ScenarioDef def = small_scenario({{2.5, 3.5}}, {{17.5, 3.5}}, "nearest");
  def.map.sensing_range = 3.0;
  def.map.events = {rect_event(2, true, 10, 1, 10, 6), rect_event(40, false, 10, 6, 10, 6)};
  const sim::RunResult r = make_sim(def, walled(20, 8))->run();
  EXPECT_EQ(r.tasks_completed, 1);
  EXPECT_FALSE(r.aborted);
  ASSERT_TRUE(r.makespan.has_value());
  EXPECT_GT(*r.makespan, 40);
  EXPECT_LT(*r.makespan, 70);
  EXPECT_GT(r.distance_travelled, 15.0);  // 5 cells east, then down to the gap and back up
}

// Rock falls on the moving agent at step 3 (at x = 5.5): it is pushed to the nearest free
// cell centre (4.5, 3.5), counted, and still reaches its task round the rock.
TEST(MapEvents, BuriedAgentIsPushedOut) {
  ScenarioDef def = small_scenario({{2.5, 3.5}}, {{17.5, 3.5}}, "nearest");
  def.map.events = {rect_event(3, true, 5, 2, 6, 5)};
  auto sim = make_sim(def, walled(20, 8));
  while (sim->result().map_events == 0 && sim->process_next()) {}
  EXPECT_EQ(sim->result().agents_pushed, 1);
  EXPECT_EQ(sim->agents()[0].position(), Vec2(4.5, 3.5));
  const sim::RunResult r = sim->run();
  EXPECT_EQ(r.agents_pushed, 1);
  EXPECT_EQ(r.tasks_completed, 1);
}

// Several events over the rooms map with 25 random tasks, for every registered method: agents
// whose fields were repaired (planner "field") and agents that search afresh every time
// (planner "astar") price everything alike, so the two runs end in the same state.
TEST(MapEvents, RepairedCachesGiveTheRunOfFreshSearches) {
  for (const auto& entry : allocation::methods().entries()) {
    const std::string& method = entry.name;
    ScenarioDef def = sim::testing::random_scenario(method.c_str());
    def.map.events = {rect_event(20, true, 14, 30, 20, 33), rect_event(45, true, 30, 5, 34, 8),
                      rect_event(70, false, 14, 30, 20, 31), rect_event(90, true, 1, 20, 10, 21)};
    const sim::RunResult cached = make_sim(def, rooms(), 3)->run();
    def.auction.planner = "astar";
    const sim::RunResult fresh = make_sim(def, rooms(), 3)->run();
    EXPECT_EQ(cached.state_hash, fresh.state_hash) << method;
    EXPECT_EQ(cached.makespan, fresh.makespan) << method;
    EXPECT_EQ(cached.tasks_completed, fresh.tasks_completed) << method;
    EXPECT_EQ(cached.map_events, fresh.map_events) << method;
    EXPECT_GE(cached.map_events, 3) << method;  // a quick team may finish before the fourth
  }
}

// The tunnel collapse of scenarios/dynamic: 25 free cells of the south tunnel turn to rock at
// step 150 (x 53..57 in rows 180..184), and 10 of them (x 55..56) are cleared at step 700.
TEST(MapEvents, TunnelCollapseScenarioResolves) {
  const io::Scenario s = io::load_scenario(std::string(MRTA_SOURCE_DIR) + "/scenarios/dynamic/tunnel_collapse.yaml");
  ASSERT_EQ(s.map_changes.size(), 2u);
  EXPECT_EQ(s.map_changes[0].at, 150);
  EXPECT_EQ(s.map_changes[0].blocked.size(), 25u);
  EXPECT_EQ(s.map_changes[1].cleared.size(), 10u);
  ASSERT_TRUE(s.def.map.sensing_range.has_value());
}

// A snapshot shows the cells an event flipped for render.highlight steps, then no more.
TEST(MapEvents, SnapshotsMarkChangedCellsForAWhile) {
  ScenarioDef def = small_scenario({{2.5, 2.5}}, {{22.5, 2.5}}, "nearest");
  def.map.events = {rect_event(5, true, 12, 1, 12, 4)};
  def.render.highlight = 10;
  auto sim = make_sim(def, two_corridors());
  while (sim->time() < 6 && sim->process_next()) {}
  const WorldSnapshot at6 = sim->snapshot();
  ASSERT_EQ(at6.changed.size(), 4u);
  EXPECT_TRUE(at6.changed[0].blocked);
  EXPECT_EQ(at6.changed[0].at, 5);
  while (sim->time() < 15 && sim->process_next()) {}
  EXPECT_TRUE(sim->snapshot().changed.empty());
}

}  // namespace
}  // namespace mrta
