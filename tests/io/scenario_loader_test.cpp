#include "scenario_fixture.hpp"

#include <gmock/gmock.h>

#include <filesystem>

namespace mrta::io {
namespace {

using test::kBase;
using ::testing::HasSubstr;

class ScenarioLoader : public test::ScenarioFixture {};

// The example of docs/scenarios.md plus every extra key, with the scenario in scenarios/ and
// the map in maps/: each key lands in its ScenarioDef field, the map path is resolved
// against the scenario's folder, and the 320x320 map with one obstacle has 102399 free cells.
TEST_F(ScenarioLoader, FullExample) {
  std::filesystem::create_directories(dir_.path() / "scenarios");
  std::filesystem::create_directories(dir_.path() / "maps");
  GridMap map(320, 320);
  map.set_blocked({100, 100}, true);
  save_map_png(dir_.file("maps/map_a.png"), map);
  test::write_bytes(dir_.file("scenarios/s1.yaml"), R"(name: s1-map-a
seed: 7                     # base seed
runs: 100
map: {image: ../maps/map_a.png, agent_radius: 0.4, agent_collisions: true}
agents:                     # start positions in px
  - [16, 16]
  - [304, 304.5]
tasks:
  initial: 50
  points: [[40, 52]]
  arrival: {probability: 0.1, max_open: 40}
  placement: wall
  allow_unreachable: true
mission: {max_steps: 600}
auction:
  period: 5
  method: nearest
  reward: 250
  alpha: 0.6
  widths: [6, 5, 4, 3, 3, 3, 2, 1, 1]
  depth: 8
  bundles: 1200
  nearest: 4
  beta: 0.25
  gamma: 0.01
  solver: exact
  solve_gap: 0.01
  planner: astar
render: {snapshots: [0, 100, 275, 520], video: true, scale: 3, every: 2, fps: 24, step_counter: false, legend: true}
)");
  const Scenario s = load_scenario(dir_.file("scenarios/s1.yaml"));
  const ScenarioDef& d = s.def;
  EXPECT_EQ(d.name, "s1-map-a");
  EXPECT_EQ(d.source, dir_.file("scenarios/s1.yaml"));
  EXPECT_EQ(d.seed, 7u);
  EXPECT_EQ(d.runs, 100);
  EXPECT_EQ(d.map.image, dir_.file("maps/map_a.png"));
  EXPECT_DOUBLE_EQ(d.map.agent_radius, 0.4);
  EXPECT_TRUE(d.map.agent_collisions);
  ASSERT_EQ(d.agents.size(), 2u);
  EXPECT_EQ(d.agents[1].start, Vec2(304, 304.5));
  EXPECT_EQ(d.tasks.initial, 50);
  ASSERT_EQ(d.tasks.points.size(), 1u);
  EXPECT_EQ(d.tasks.points[0], Vec2(40, 52));
  ASSERT_TRUE(d.tasks.arrival.has_value());
  EXPECT_DOUBLE_EQ(d.tasks.arrival->probability, 0.1);
  EXPECT_EQ(d.tasks.arrival->max_open, 40);
  EXPECT_EQ(d.tasks.placement, "wall");
  EXPECT_TRUE(d.tasks.allow_unreachable);
  EXPECT_EQ(d.mission.max_steps, std::optional<std::int64_t>(600));
  EXPECT_EQ(d.auction.period, 5);
  EXPECT_EQ(d.auction.method, "nearest");
  EXPECT_DOUBLE_EQ(d.auction.reward, 250);
  EXPECT_DOUBLE_EQ(d.auction.alpha, 0.6);
  EXPECT_EQ(d.auction.widths, (std::vector<int>{6, 5, 4, 3, 3, 3, 2, 1, 1}));
  EXPECT_EQ(d.auction.depth, 8);
  EXPECT_EQ(d.auction.bundles, 1200);
  EXPECT_EQ(d.auction.params.at("auction.nearest"), "4");  // the method's own key
  EXPECT_DOUBLE_EQ(d.auction.beta, 0.25);
  EXPECT_DOUBLE_EQ(d.auction.gamma, 0.01);
  EXPECT_EQ(d.auction.solver, "exact");
  EXPECT_DOUBLE_EQ(d.auction.solve_gap, 0.01);
  EXPECT_EQ(d.auction.planner, "astar");
  EXPECT_EQ(d.render.snapshots, (std::vector<std::int64_t>{0, 100, 275, 520}));
  EXPECT_TRUE(d.render.video);
  EXPECT_EQ(d.render.scale, 3);
  EXPECT_EQ(d.render.every, 2);
  EXPECT_EQ(d.render.fps, 24);
  EXPECT_FALSE(d.render.step_counter);
  EXPECT_TRUE(d.render.legend);
  EXPECT_EQ(s.map.width(), 320);
  EXPECT_EQ(s.map.free_count(), 320u * 320u - 1u);
}

// The smallest scenario takes every default of ScenarioDef; the name is the file stem and
// without `mission` the run goes to completion (no max_steps).
TEST_F(ScenarioLoader, DefaultsFromScenarioDef) {
  const Scenario s = load(kBase);
  const ScenarioDef defaults;
  EXPECT_EQ(s.def.name, "s");
  EXPECT_EQ(s.def.paper, "");  // not one of the paper's scenarios
  EXPECT_EQ(s.def.seed, defaults.seed);
  EXPECT_EQ(s.def.runs, defaults.runs);
  EXPECT_DOUBLE_EQ(s.def.map.agent_radius, 0.4);
  EXPECT_FALSE(s.def.mission.max_steps.has_value());
  EXPECT_FALSE(s.def.tasks.arrival.has_value());
  EXPECT_EQ(s.def.tasks.initial, 0);
  EXPECT_EQ(s.def.tasks.placement, "uniform");
  EXPECT_EQ(s.def.auction.widths, defaults.auction.widths);
  EXPECT_EQ(s.def.auction.depth, 9);
  EXPECT_EQ(s.def.auction.bundles, 1500);
  EXPECT_DOUBLE_EQ(s.def.auction.alpha, 0.7);
  // The plug-ins' defaults come from the registries and are written in (outputs name them).
  EXPECT_EQ(defaults.auction.method, "");
  EXPECT_EQ(s.def.auction.method, "selective");
  EXPECT_EQ(s.def.auction.solver, "cbc");
  EXPECT_EQ(s.def.auction.planner, "field");
  EXPECT_TRUE(s.def.auction.params.empty());  // own keys absent: their schemas' defaults
  EXPECT_EQ(s.def.render.scale, 2);
  EXPECT_EQ(s.def.render.fps, 30);
  EXPECT_TRUE(s.def.render.step_counter);
  EXPECT_FALSE(s.def.render.legend);
  EXPECT_EQ(s.map.free_count(), 199u);
}

// YAML spellings that are accepted: 1e3 as an integer (1000), +7 and 0x10 (16), the full 64-bit seed, null
// sections and a null max_steps (run to completion), an arrival with only a probability
// (max_open stays 50), and an explicit task at the far edge (19.99, 9.99) of the 20x10 map.
TEST_F(ScenarioLoader, AcceptedSpellings) {
  const Scenario s = load(kBase + R"(runs: 1e3
seed: 18446744073709551615
render: ~
mission: {max_steps: ~}
tasks: {arrival: {probability: 0.1}, points: [[19.99, 9.99]]}
auction: {period: +7, bundles: 0x10, alpha: 5e-1}
)");
  EXPECT_EQ(s.def.runs, 1000);
  EXPECT_EQ(s.def.auction.period, 7);
  EXPECT_EQ(s.def.auction.bundles, 16);
  EXPECT_DOUBLE_EQ(s.def.auction.alpha, 0.5);
  EXPECT_EQ(s.def.seed, 18446744073709551615ull);
  EXPECT_FALSE(s.def.mission.max_steps.has_value());
  ASSERT_TRUE(s.def.tasks.arrival.has_value());
  EXPECT_EQ(s.def.tasks.arrival->max_open, 50);
  EXPECT_EQ(s.def.tasks.points.at(0), Vec2(19.99, 9.99));
}

// `paper` marks one of the paper's own scenario files; a --set can mark or unmark a copy.
TEST_F(ScenarioLoader, PaperMarker) {
  EXPECT_EQ(load(kBase + "paper: s2\n").def.paper, "s2");
  EXPECT_EQ(load(kBase, {"paper=s3"}).def.paper, "s3");
  EXPECT_EQ(load(kBase + "paper: s2\n", {"paper=~"}).def.paper, "");
}

// --set values are parsed as YAML and replace keys, creating missing sections.
TEST_F(ScenarioLoader, OverridesApply) {
  const Scenario s =
      load(kBase + "auction: {depth: 9, method: selective}\n",
           {"auction.depth=6", "agents=[[1,2],[3,4]]", "auction.method=nearest", "mission.max_steps=600",
            "tasks.arrival.probability=0.2", "render={video: true}", "map.agent_radius=0", "name=quick-run"});
  EXPECT_EQ(s.def.auction.depth, 6);
  ASSERT_EQ(s.def.agents.size(), 2u);
  EXPECT_EQ(s.def.agents[1].start, Vec2(3, 4));
  EXPECT_EQ(s.def.auction.method, "nearest");
  EXPECT_EQ(s.def.mission.max_steps, std::optional<std::int64_t>(600));
  ASSERT_TRUE(s.def.tasks.arrival.has_value());
  EXPECT_DOUBLE_EQ(s.def.tasks.arrival->probability, 0.2);
  EXPECT_TRUE(s.def.render.video);
  EXPECT_DOUBLE_EQ(s.def.map.agent_radius, 0.0);
  EXPECT_EQ(s.def.name, "quick-run");
  EXPECT_EQ(s.def.map.image, dir_.file("open.png"));
}

// The loaded scenario carries its map inflated at the (overridden) agent radius, made once
// while loading: exactly mrta::inflate of its map.
TEST_F(ScenarioLoader, CarriesTheMapInflatedAtTheAgentRadius) {
  for (const char* radius : {"map.agent_radius=0", "map.agent_radius=0.4", "map.agent_radius=2"}) {
    const Scenario s = load(kBase, {radius, "agents=[[14.5, 5.5]]"});
    ASSERT_NE(s.inflated, nullptr) << radius;
    const GridMap expected = inflate(s.map, s.def.map.agent_radius);
    EXPECT_EQ(s.inflated->cells(), expected.cells()) << radius;
    EXPECT_EQ(s.inflated->width(), s.map.width());
  }
  EXPECT_LT(load(kBase, {"map.agent_radius=2", "agents=[[14.5, 5.5]]"}).inflated->free_count(),
            load(kBase, {"map.agent_radius=0"}).inflated->free_count());
}

// The last of two overrides of one key wins; an override may replace a whole section.
TEST_F(ScenarioLoader, LaterOverrideWins) {
  const Scenario s = load(kBase, {"runs=5", "runs=7", "auction={widths: [2, 2], depth: 2}"});
  EXPECT_EQ(s.def.runs, 7);
  EXPECT_EQ(s.def.auction.widths, (std::vector<int>{2, 2}));
  EXPECT_EQ(s.def.auction.depth, 2);
}

// On rooms.png the agent is in the left room; a task at (15.5, 5.5) in the right room is an
// error, or kept when tasks.allow_unreachable is true.
TEST_F(ScenarioLoader, AllowUnreachableKeepsTask) {
  const std::string text = "map: {image: rooms.png}\nagents: [[1.5, 1.5]]\ntasks: {points: [[15.5, 5.5]]}\n";
  EXPECT_THAT(error_of(text), HasSubstr("unreachable from every agent"));
  const Scenario s = load(text, {"tasks.allow_unreachable=true"});
  ASSERT_EQ(s.def.tasks.points.size(), 1u);
  EXPECT_EQ(s.def.tasks.points[0], Vec2(15.5, 5.5));
}

// A second agent in the right room makes the same task reachable.
TEST_F(ScenarioLoader, TaskReachableFromAnyAgent) {
  const Scenario s = load("map: {image: rooms.png}\nagents: [[1.5, 1.5], [18, 8]]\ntasks: {points: [[15.5, 5.5]]}\n");
  EXPECT_EQ(s.def.agents.size(), 2u);
}

// Map events in file order 2, 0, 1 by step: resolved in time order against the map each
// leaves. open.png has rock only at (3, 3); rooms.png adds the wall x = 10 (10 cells). The
// block [2, 2, 3, 3] adds 3 cells (3, 3 was rock); the image then adds the wall; the clear
// [10, 4, 10, 5] frees 2 of its cells.
TEST_F(ScenarioLoader, MapEventsResolveInTimeOrder) {
  const Scenario s = load(
      "map:\n  image: open.png\n  sensing: 4\n  events:\n"
      "    - {at: 30, clear: [10, 5, 10, 4]}\n"
      "    - {at: 10, block: [2, 2, 3, 3]}\n"
      "    - {at: 20, image: rooms.png}\n"
      "agents: [[1.5, 1.5]]\nrender: {highlight: 60}\n");
  ASSERT_EQ(s.def.map.events.size(), 3u);
  ASSERT_TRUE(s.def.map.sensing_range.has_value());
  EXPECT_EQ(*s.def.map.sensing_range, 4.0);
  EXPECT_EQ(s.def.render.highlight, 60);
  ASSERT_EQ(s.map_changes.size(), 3u);
  EXPECT_EQ(s.map_changes[0].event, 1u);
  EXPECT_EQ(s.map_changes[0].at, 10);
  EXPECT_EQ(s.map_changes[0].blocked, (std::vector<Cell>{{2, 2}, {3, 2}, {2, 3}}));
  EXPECT_EQ(s.map_changes[1].at, 20);
  EXPECT_EQ(s.map_changes[1].blocked.size(), 10u);
  EXPECT_EQ(s.map_changes[1].cleared, (std::vector<Cell>{{2, 2}, {3, 2}, {2, 3}}));  // the image lacks the block
  EXPECT_EQ(s.map_changes[2].cleared, (std::vector<Cell>{{10, 4}, {10, 5}}));
  EXPECT_TRUE(s.map_changes[2].blocked.empty());
  const Scenario global = load("map: {image: open.png, sensing: global}\nagents: [[1.5, 1.5]]\n");
  EXPECT_FALSE(global.def.map.sensing_range.has_value());
  EXPECT_TRUE(global.map_changes.empty());
}

// A scenario file that does not exist, and a folder, are errors naming the path.
TEST_F(ScenarioLoader, UnreadableScenarioFile) {
  const std::string missing = dir_.file("none.yaml");
  try {
    load_scenario(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read scenario: no such file");
  }
  EXPECT_THROW(load_scenario(dir_.path().string()), InputError);
}

// Deadlines and budgets in each written form: a fixed `tasks.deadline` or a min..max range,
// a point's own deadline (the other points have none of their own), a team budget in the map
// form of `agents` that an agent's own budget replaces, and plain [x, y] agents without one.
TEST_F(ScenarioLoader, DeadlinesAndBudgets) {
  const Scenario fixed = load(kBase + "tasks: {initial: 2, deadline: 30}\n");
  ASSERT_TRUE(fixed.def.tasks.deadline.has_value());
  EXPECT_EQ(fixed.def.tasks.deadline->min, 30);
  EXPECT_EQ(fixed.def.tasks.deadline->max, 30);
  EXPECT_FALSE(fixed.def.agents[0].budget.has_value());
  EXPECT_FALSE(has_budgets(fixed.def.agents));

  const Scenario s = load(
      "map: {image: open.png}\n"
      "agents:\n"
      "  budget: 120\n"
      "  starts:\n"
      "    - [1.5, 1.5]\n"
      "    - {start: [5.5, 5.5], budget: 40.5}\n"
      "tasks:\n"
      "  deadline: {min: 200, max: 400}\n"
      "  points: [[8.5, 2.5], {position: [9.5, 7.5], deadline: 25}, [2.5, 8.5]]\n");
  ASSERT_EQ(s.def.agents.size(), 2u);
  EXPECT_EQ(s.def.agents[0].start, Vec2(1.5, 1.5));
  EXPECT_EQ(s.def.agents[0].budget, 120.0);
  EXPECT_EQ(s.def.agents[1].start, Vec2(5.5, 5.5));
  EXPECT_EQ(s.def.agents[1].budget, 40.5);
  ASSERT_TRUE(s.def.tasks.deadline.has_value());
  EXPECT_EQ(s.def.tasks.deadline->min, 200);
  EXPECT_EQ(s.def.tasks.deadline->max, 400);
  ASSERT_EQ(s.def.tasks.points.size(), 3u);
  EXPECT_EQ(s.def.tasks.points[1], Vec2(9.5, 7.5));
  ASSERT_EQ(s.def.tasks.point_deadlines.size(), 2u);
  EXPECT_FALSE(s.def.tasks.point_deadlines[0].has_value());
  EXPECT_EQ(s.def.tasks.point_deadlines[1], 25);
  EXPECT_TRUE(s.def.tasks.has_deadlines());
}

}  // namespace
}  // namespace mrta::io
