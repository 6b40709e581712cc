// The run's shared distance fields (SharedMaps::share_fields, on by default) change no output:
// runs.csv, rounds.csv (planner calls and expanded cells per agent and round included) and
// tasks.csv are the same bytes with every planner building its own fields, whatever the
// bidding threads, with a field memory budget that bites, and with map events seen through
// a sensing range (planners leave the store at their first map change).
#include "mrta/app/results_writer.hpp"
#include "mrta/app/runner.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/io/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using mrta::app::RunOutput;

// runs.csv row, rounds.csv and tasks.csv rows of run `run`, `--no-timing`.
std::string tables(const mrta::io::Scenario& scenario, bool share, int threads, int run) {
  mrta::app::SharedMaps maps = mrta::app::share_maps(scenario);
  maps.share_fields = share;
  mrta::app::RunRequest request;
  request.quiet = true;
  request.snapshots = false;
  request.tables = false;
  request.timing = false;
  request.threads = threads;
  const std::optional<RunOutput> out = mrta::app::run_one(scenario, maps, request, run);
  if (!out) return "interrupted";
  return mrta::app::runs_csv_row(scenario.def, run, out->result, false, mrta::app::runs_extras(scenario.def)) +
         out->rounds + out->tasks;
}

void expect_same_tables(const std::string& file, const std::vector<std::string>& set, int run) {
  const auto scenario = mrta::io::load_scenario(std::string(MRTA_SOURCE_DIR) + "/" + file, set);
  const std::string own = tables(scenario, false, 1, run);
  ASSERT_GT(own.size(), 1000u);
  EXPECT_EQ(tables(scenario, true, 1, run), own) << "1 thread";
  EXPECT_EQ(tables(scenario, true, 2, run), own) << "2 threads";
}

// The paper's scenario 1 on map A, its first 120 steps (24 rounds of four agents).
TEST(SharedFields, PaperRunIsIdentical) {
  expect_same_tables("scenarios/paper/s1_map_a.yaml", {"mission.max_steps=120"}, 1);
}

// A budget of 2 MiB per agent (five fields of map A): fields are dropped and taken again.
TEST(SharedFields, MemoryBudgetRunIsIdentical) {
  expect_same_tables("scenarios/paper/s1_map_a.yaml", {"mission.max_steps=100", "auction.field.memory_mb=2"}, 0);
}

// The tunnel collapse: a block at step 150 and a clearing at step 700, learnt within 20 px
// (one known map per agent) and, in the second case, by every agent at once.
TEST(SharedFields, MapEventRunIsIdentical) {
  expect_same_tables("scenarios/dynamic/tunnel_collapse.yaml", {"mission.max_steps=760"}, 0);
  expect_same_tables("scenarios/dynamic/tunnel_collapse.yaml", {"mission.max_steps=760", "map.sensing=global"}, 0);
}

}  // namespace
