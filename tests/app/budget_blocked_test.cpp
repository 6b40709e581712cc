// `agents_budget_blocked` with every registered method: one agent whose travel budget affords
// exactly two of three tasks in a row ends idle with the third open, and is counted; runs.csv
// carries the column only when a scenario has budgets.
#include "mrta/allocation/methods.hpp"
#include "mrta/app/results_writer.hpp"
#include "mrta/app/wiring.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mrta {
namespace {

// A free row of cells 1..19 between walls, y = 1..4 free; the agent at (2.5, 2.5), tasks 8,
// 12 and 16 px of path ahead of it. A budget of 13 px affords tasks 0 and 1 (12 px) and no
// bundle with task 2 (16 px at the least).
GridMap row_map() {
  GridMap m(21, 6);
  for (int x = 0; x < 21; ++x) m.set_blocked({x, 0}, true), m.set_blocked({x, 5}, true);
  for (int y = 0; y < 6; ++y) m.set_blocked({0, y}, true), m.set_blocked({20, y}, true);
  return m;
}

ScenarioDef row_scenario(const std::string& method) {
  ScenarioDef d;
  d.name = "row";
  d.map.image = "row.png";
  d.agents.push_back(AgentDef{{2.5, 2.5}, 13.0});
  d.tasks.points = {{10.5, 2.5}, {14.5, 2.5}, {18.5, 2.5}};
  d.auction.method = method;
  d.auction.solver = "exact";
  d.auction.depth = 3;
  d.auction.bundles = 200;
  d.mission.max_steps = 100;
  return d;
}

class BudgetBlocked : public ::testing::TestWithParam<std::string> {};

TEST_P(BudgetBlocked, AgentThatAffordsTwoOfThreeTasksIsCounted) {
  const ScenarioDef d = row_scenario(GetParam());
  const GridMap map = row_map();
  auto sim = app::make_simulation(d, app::share_maps(map, d.map.agent_radius), 1, nullptr);
  const sim::RunResult r = sim->run();
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_TRUE(sim->tasks().is_open(2));
  EXPECT_FALSE(r.aborted) << "no agent can afford the last task: the mission ends";
  EXPECT_EQ(r.agents_budget_stopped, 0) << "1 px is left: the agent never spent its budget";
  EXPECT_EQ(r.agents_budget_blocked, 1);
  EXPECT_NEAR(r.budget_left, 1.0, 1e-9);
  const std::string row = app::runs_csv_row(d, 0, r, false, app::runs_extras(d));
  EXPECT_NE(row.find(",0,0,1,1\n"), std::string::npos) << "tasks_missed, stopped, blocked, budget_left: " << row;
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, BudgetBlocked, ::testing::ValuesIn(allocation::methods().names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// The budget columns come after the limits columns and only with budgets; deadlines alone
// keep the limits columns, and a scenario with neither the fixed header.
TEST(BudgetBlockedColumns, OnlyWithBudgets) {
  ScenarioDef d = row_scenario("nearest");
  const std::string fixed = app::runs_csv_header();
  EXPECT_EQ(
      app::runs_csv_header(app::runs_extras(d)),
      fixed.substr(0, fixed.size() - 1) + ",tasks_missed,agents_budget_stopped,agents_budget_blocked,budget_left\n");
  d.agents[0].budget.reset();
  EXPECT_EQ(app::runs_csv_header(app::runs_extras(d)), fixed);
  d.tasks.point_deadlines = {50, std::nullopt, std::nullopt};
  EXPECT_EQ(app::runs_csv_header(app::runs_extras(d)),
            fixed.substr(0, fixed.size() - 1) + ",tasks_missed,agents_budget_stopped\n");
}

}  // namespace
}  // namespace mrta
