// Contract suite over every registered allocation method: whatever a method does inside its
// round, the engine may rely on what is tested here. The list of methods comes from the
// registry, so a new method is tested by registering it.
#include "mrta/allocation/methods.hpp"
#include "mrta/app/results_writer.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/core/error.hpp"
#include "mrta/core/travel_time.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "mrta/planning/planners.hpp"
#include "test_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <thread>

namespace mrta {
namespace {

using sim::testing::random_scenario;
using sim::testing::rooms;
using sim::testing::walled;

std::vector<std::string> method_names() { return allocation::methods().names(); }

class MethodContract : public ::testing::TestWithParam<std::string> {
 protected:
  ScenarioDef scenario() const {
    ScenarioDef d = random_scenario(GetParam().c_str());
    return d;
  }
  static std::unique_ptr<sim::Simulation> make(const ScenarioDef& def, const GridMap& map, std::uint64_t seed) {
    return app::make_simulation(def, app::share_maps(map, def.map.agent_radius), seed, nullptr);
  }
};

// Every round: one Assignment per agent in agent order; no task in two assignments; every
// assigned task announced in that round; and every task is completed exactly once.
TEST_P(MethodContract, AssignmentsAreConflictFreeAndMissionsFinish) {
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    auto sim = make(scenario(), rooms(), seed);
    int rounds = 0;
    sim->on_round([&](const sim::RoundRecord& round) {
      ++rounds;
      ASSERT_EQ(round.outcome.assignments.size(), 3u);
      std::set<TaskId> announced, taken;
      for (const TaskInfo& t : round.announcement.tasks) announced.insert(t.id);
      for (std::size_t i = 0; i < round.outcome.assignments.size(); ++i) {
        const Assignment& a = round.outcome.assignments[i];
        EXPECT_EQ(a.agent, static_cast<AgentId>(i));
        for (TaskId t : a.tasks) {
          EXPECT_TRUE(announced.count(t)) << "task " << t << " was not announced";
          EXPECT_TRUE(taken.insert(t).second) << "task " << t << " assigned twice at t = " << round.time;
        }
      }
      EXPECT_EQ(round.log.agents.size(), 3u);
    });
    const sim::RunResult r = sim->run();
    EXPECT_GT(rounds, 0);
    EXPECT_FALSE(r.aborted) << GetParam() << " seed " << seed;
    EXPECT_EQ(r.tasks_completed, r.tasks_total);
    ASSERT_TRUE(r.makespan.has_value());
    for (TaskId t = 0; t < static_cast<TaskId>(r.tasks_total); ++t) {
      EXPECT_TRUE(sim->tasks().record(t).completed_by.has_value());
    }
  }
}

// Deadlines (in the announcement) and budgets (in each agent's private state) are honoured:
// in every round each assigned bundle, priced with the engine's planner from the state the
// agent was given, completes every task by its deadline (the engine's step-time conversion)
// and fits the agent's remaining budget; no task is completed late, no agent travels past
// its budget, and the mission ends on its own. The limits are tight enough that tasks expire
// and budgets run out, so dropping is exercised.
TEST_P(MethodContract, HonoursDeadlinesAndBudgets) {
  ScenarioDef d = scenario();
  d.tasks.deadline = DeadlineDef{15, 90};
  const double budgets[] = {120.0, 60.0, 200.0};
  for (std::size_t i = 0; i < d.agents.size(); ++i) d.agents[i].budget = budgets[i];
  const GridMap map = rooms();
  const app::SharedMaps maps = app::share_maps(map, d.map.agent_radius);
  auto planner = planning::make_travel_cost("field", maps.inflated);
  int missed = 0, completed = 0, bundles = 0;
  for (std::uint64_t seed : {3u, 4u}) {
    auto sim = app::make_simulation(d, maps, seed, nullptr);
    sim->on_round([&](const sim::RoundRecord& round) {
      for (const Assignment& a : round.outcome.assignments) {
        if (a.tasks.empty()) continue;
        ++bundles;
        const AgentState& self = round.log.agents.at(static_cast<std::size_t>(a.agent)).state;
        double travel = self.start_offset;
        Cell from = self.start;
        for (TaskId id : a.tasks) {
          const auto it = std::find_if(round.announcement.tasks.begin(), round.announcement.tasks.end(),
                                       [&](const TaskInfo& t) { return t.id == id; });
          ASSERT_NE(it, round.announcement.tasks.end());
          const CostResult c = planner->cost(from, it->cell);
          ASSERT_TRUE(c.ok());
          travel += c.cost;
          from = it->cell;
          ASSERT_TRUE(it->deadline.has_value());
          EXPECT_LE(completion_step(round.time, travel), *it->deadline)
              << "agent " << a.agent << " was given task " << id << " it cannot reach in time, t = " << round.time;
        }
        ASSERT_TRUE(self.budget.has_value());
        EXPECT_LE(travel, *self.budget + 1e-6) << "agent " << a.agent << " at t = " << round.time;
      }
    });
    const sim::RunResult r = sim->run();
    EXPECT_FALSE(r.aborted) << GetParam() << " seed " << seed;
    for (const sim::TaskRecord& t : sim->tasks().records()) {
      if (t.completed) {
        EXPECT_LE(*t.completed, *t.info.deadline) << "task " << t.info.id;
      }
      EXPECT_FALSE(t.completed && t.expired);
    }
    for (std::size_t i = 0; i < sim->agents().size(); ++i)
      EXPECT_LE(sim->agents()[i].travelled(), budgets[i] + 1e-6) << "agent " << i;
    missed += r.tasks_missed;
    completed += r.tasks_completed;
  }
  EXPECT_GT(bundles, 0);
  EXPECT_GT(completed, 0);
  EXPECT_GT(missed, 0) << "the deadlines are too loose to test anything";
}

// Two regions no path joins, with tasks in both and agents in one: the tasks of the other
// region are never assigned, the reachable ones all finish, and the mission ends.
TEST_P(MethodContract, DisconnectedTasksAreNeverAssigned) {
  GridMap map = walled(40, 12);
  for (int y = 0; y < 12; ++y) map.set_blocked({20, y}, true);
  ScenarioDef d = sim::testing::small_scenario({{2.5, 2.5}, {3.5, 8.5}}, {{10.5, 5.5}, {16.5, 9.5}, {30.5, 5.5}},
                                               GetParam().c_str());
  d.tasks.allow_unreachable = true;
  auto sim = make(d, map, 1);
  sim->on_round([&](const sim::RoundRecord& round) {
    for (const Assignment& a : round.outcome.assignments)
      EXPECT_EQ(std::count(a.tasks.begin(), a.tasks.end(), 2), 0) << "the unreachable task was assigned";
  });
  const sim::RunResult r = sim->run();
  EXPECT_FALSE(r.aborted);
  EXPECT_EQ(r.tasks_completed, 2);
  EXPECT_EQ(r.tasks_unreachable, 1);
}

// Same inputs, same run: twice in a row and twice at once on two threads give equal results
// (final-state hash, makespan, rounds).
TEST_P(MethodContract, Deterministic) {
  auto run = [&] { return make(scenario(), rooms(), 7)->run(); };
  const sim::RunResult a = run();
  const sim::RunResult b = run();
  sim::RunResult c, d;
  std::thread t1([&] { c = run(); });
  std::thread t2([&] { d = run(); });
  t1.join();
  t2.join();
  for (const sim::RunResult* r : std::vector<const sim::RunResult*>{&b, &c, &d}) {
    EXPECT_EQ(r->state_hash, a.state_hash);
    EXPECT_EQ(r->makespan, a.makespan);
    EXPECT_EQ(r->rounds, a.rounds);
    EXPECT_EQ(r->planner_calls, a.planner_calls);
  }
}

// Agents bid on a pool of threads, and the number of threads changes nothing: rounds.csv
// rows, round dumps and the runs.csv row (timing off) are the same bytes with 1, 2 and 4
// threads, over a team larger than the pool and arrivals during the mission.
TEST_P(MethodContract, ThreadCountChangesNothing) {
  ScenarioDef d = scenario();
  d.agents.push_back(AgentDef{Vec2(10.5, 30.5)});
  d.agents.push_back(AgentDef{Vec2(40.5, 5.5)});
  d.agents.push_back(AgentDef{Vec2(30.5, 30.5)});
  d.agents.push_back(AgentDef{Vec2(5.5, 20.5)});
  d.tasks.arrival = ArrivalDef{0.3, 30};
  d.mission.max_steps = 400;
  const GridMap map = rooms();
  const app::SharedMaps maps = app::share_maps(map, d.map.agent_radius);
  auto outputs = [&](int threads) {
    auto sim = app::make_simulation(d, maps, 9, nullptr, "field", {}, threads);
    std::string out;
    int rounds = 0;
    sim->on_round([&](const sim::RoundRecord& round) {
      ++rounds;
      out += app::rounds_csv_rows(0, round, false) + app::round_json(d, round);
    });
    const sim::RunResult r = sim->run();
    EXPECT_GT(rounds, 3);
    return out + app::runs_csv_row(d, 0, r, false);
  };
  const std::string one = outputs(1);
  EXPECT_EQ(outputs(2), one) << GetParam();
  EXPECT_EQ(outputs(4), one) << GetParam();
}

// The round log names only declared columns: every per-agent and per-round figure a method
// reports is one of its registered ColumnSpecs (so the writers can document it).
TEST_P(MethodContract, ReportsOnlyDeclaredColumns) {
  const allocation::MethodEntry& entry = allocation::methods().at(GetParam());
  auto declared = [&](const std::string& name, FigureScope scope) {
    return std::any_of(entry.columns.begin(), entry.columns.end(),
                       [&](const ColumnSpec& c) { return c.name == name && c.scope == scope; });
  };
  auto sim = make(scenario(), rooms(), 3);
  sim->on_round([&](const sim::RoundRecord& round) {
    for (const auto& [name, value] : round.log.figures.values())
      EXPECT_TRUE(declared(name, FigureScope::Round)) << name;
    for (const AgentRoundLog& a : round.log.agents)
      for (const auto& [name, value] : a.figures.values()) EXPECT_TRUE(declared(name, FigureScope::Agent)) << name;
  });
  sim->run();
}

// Every parameter under the method's own keys (its section `auction.<name>`, or a key of its
// own directly under `auction:`) is validated by the scenario loader: a value outside its
// range (or choices) is refused with the file, line and column of the value.
TEST_P(MethodContract, BadParametersAreRefusedWithTheirPlace) {
  const allocation::MethodEntry& entry = allocation::methods().at(GetParam());
  const std::string prefix = "auction." + entry.name + ".";
  int checked = 0;
  for (const ParamSpec& p : entry.params) {
    if (io::is_common_auction_key(p.key)) continue;
    const bool in_section = p.key.rfind(prefix, 0) == 0;
    std::string bad;
    if (p.type == mrta::ParamType::Choice)
      bad = "no_such_choice";
    else if (p.type == mrta::ParamType::Boolean)
      bad = "maybe";
    else
      bad = "-1e9";
    const std::string key = p.key.substr(in_section ? prefix.size() : std::string("auction.").size());
    const std::string text =
        "map: {image: " + std::string(MRTA_SOURCE_DIR) +
        "/tests/app/data/rooms.png}\nagents: [[3, 3]]\ntasks: {initial: 2}\nauction:\n  method: " + entry.name +
        (in_section ? "\n  " + entry.name + ":\n    " : "\n  ") + key + ": " + bad + "\n";
    try {
      io::load_scenario_text(text, "contract.yaml");
      ADD_FAILURE() << p.key << " = " << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(in_section ? "contract.yaml:7:" : "contract.yaml:6:"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(p.key), std::string::npos) << e.what();
    }
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << entry.name << " has no parameters of its own";
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, MethodContract, ::testing::ValuesIn(method_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// The registry refuses an unknown name with the registered ones listed.
TEST(MethodRegistry, UnknownNameListsTheRegistered) {
  try {
    allocation::methods().at("greedy");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(allocation::methods().joined_names()), std::string::npos) << e.what();
  }
  EXPECT_NE(allocation::methods().find("nearest"), nullptr);
  EXPECT_NE(allocation::methods().find("selective"), nullptr);
}

}  // namespace
}  // namespace mrta
