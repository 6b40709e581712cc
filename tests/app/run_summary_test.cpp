// The summary after `run` and `study`: its figures from runs.csv.
#include "mrta/app/run_summary.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mrta::app {
namespace {

// bid_ms and solve_ms are each run's means per round: the group's ms/round weighs them by the
// run's rounds. Run a: 10 rounds at 1 + 2 ms, run b: 30 rounds at 3 + 1 ms -> (30 + 120) / 40.
TEST(RunSummary, MsPerRoundIsTheMeanOverEveryRound) {
  const std::string csv =
      "method,makespan_steps,tasks_completed,aborted,rounds,bid_ms,solve_ms\n"
      "selective,100,50,false,10,1,2\n"
      "selective,120,50,false,30,3,1\n"
      "nearest,90,50,false,0,0,0\n";
  const std::vector<SummaryRow> rows = summarise_runs(csv, "method", "runs.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].name, "selective");
  EXPECT_EQ(rows[0].runs, 2u);
  EXPECT_DOUBLE_EQ(rows[0].ms_per_round, 150.0 / 40.0);
  EXPECT_DOUBLE_EQ(rows[0].mean, 110.0);
  EXPECT_EQ(rows[1].name, "nearest");
  EXPECT_DOUBLE_EQ(rows[1].ms_per_round, 0.0);
}

}  // namespace
}  // namespace mrta::app
