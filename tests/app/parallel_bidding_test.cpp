// Parallel bidding end to end: the bidding threads of a run (--threads) and the split of
// --jobs between runs and threads never change an output byte; the field planner's memory
// budget changes no result on a paper map; a bad budget is refused with its place (a bad
// --threads: cli_test); the run summary and run.json carry the peak memory.
#include "cli_process.hpp"
#include "mrta/app/core_split.hpp"
#include "mrta/core/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using mrta::testing::data;
using mrta::testing::Output;
using mrta::testing::run;
using mrta::testing::slurp;

fs::path par_scratch(const std::string& name) { return mrta::testing::scratch("mrtasim-par-", name); }

const std::string kPaperS1 = std::string(MRTA_SOURCE_DIR) + "/scenarios/paper/s1_map_a.yaml";
// A slice of the paper's scenario 1 on map A: one run, its first 100 steps.
const std::string kSlice = "run " + kPaperS1 + " --runs 1 --set mission.max_steps=100 --no-timing --quiet --no-render";

// Every file under a folder, by relative path.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

// runs.csv, rounds.csv, tasks.csv, run.json and every round dump: the same bytes with 1, 2
// and 4 bidding threads.
TEST(ParallelBidding, PaperSliceIsIdenticalWhateverTheThreads) {
  std::map<std::string, std::string> first;
  for (const char* threads : {"1", "2", "4"}) {
    const fs::path out = par_scratch(std::string("slice") + threads);
    const Output o = run(kSlice + " --dump-rounds --jobs 4 --threads " + threads + " --out " + out.string());
    ASSERT_EQ(o.status, 0) << o.text;
    const std::map<std::string, std::string> files = files_under(out);
    ASSERT_GT(files.size(), 10u);  // the tables and a dump per round
    ASSERT_TRUE(files.count("rounds/run-0/round-0.json"));
    if (first.empty())
      first = files;
    else
      EXPECT_TRUE(files == first) << threads << " threads changed an output";
    fs::remove_all(out);
  }
}

// rounds.csv without one column (by name).
std::string without_column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, out;
  int drop = -1;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == name) drop = static_cast<int>(i);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (static_cast<int>(i) != drop) out += cells[i] + ",";
    out += "\n";
  }
  EXPECT_GE(drop, 0) << "no column " << name;
  return out;
}

// A budget of 1 MiB per agent (two fields of map A) drops and rebuilds fields all the time,
// yet runs.csv is the same bytes and rounds.csv differs only in the cells expanded.
TEST(ParallelBidding, MemoryBudgetChangesNoResult) {
  const fs::path a = par_scratch("unlimited"), b = par_scratch("budget");
  ASSERT_EQ(run(kSlice + " --out " + a.string()).status, 0);
  const Output o = run(kSlice + " --set auction.field.memory_mb=1 --out " + b.string());
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_EQ(slurp(a / "runs.csv"), slurp(b / "runs.csv"));
  EXPECT_EQ(slurp(a / "tasks.csv"), slurp(b / "tasks.csv"));
  EXPECT_NE(slurp(a / "rounds.csv"), slurp(b / "rounds.csv"));  // more cells expanded: fields built again
  EXPECT_EQ(without_column(slurp(a / "rounds.csv"), "expanded_cells"),
            without_column(slurp(b / "rounds.csv"), "expanded_cells"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// A bad memory budget names the file, line, column and key.
TEST(ParallelBidding, BadMemoryBudgetNamesItsPlace) {
  const fs::path dir = par_scratch("badbudget");
  fs::create_directories(dir);
  const fs::path file = dir / "budget.yaml";
  std::ofstream(file) << "map: {image: " << data("rooms.png") << "}\nagents: [[3, 3]]\ntasks: {initial: 2}\n"
                      << "auction:\n  field:\n    memory_mb: -3\n";
  const Output o = run("check " + file.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find("error: " + file.string() + ":6:16: "), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("auction.field.memory_mb"), std::string::npos) << o.text;
  const Output typo = run("check " + file.string() + " --set auction.field.memory=5");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.text.find("auction.field.memory_mb"), std::string::npos) << typo.text;  // the suggestion
  fs::remove_all(dir);
}

// The summary after a run states the peak memory, and run.json records it (null without timing).
TEST(ParallelBidding, PeakMemoryInSummaryAndManifest) {
  const fs::path a = par_scratch("peak"), b = par_scratch("peak-notiming");
  const Output o = run("run " + data("small.yaml") + " --runs 1 --no-render --out " + a.string());
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_NE(o.text.find("peak memory: "), std::string::npos) << o.text;
  EXPECT_NE(o.text.find(" MiB (the process's peak resident set)"), std::string::npos) << o.text;
  const std::string manifest = slurp(a / "run.json");
  EXPECT_NE(manifest.find("\"peak_rss_mib\": "), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("\"peak_rss_mib\": null"), std::string::npos) << manifest;
  const Output quiet = run("run " + data("small.yaml") + " --runs 1 --no-render --no-timing --out " + b.string());
  ASSERT_EQ(quiet.status, 0) << quiet.text;
  EXPECT_EQ(quiet.text.find("peak memory"), std::string::npos) << quiet.text;
  EXPECT_NE(slurp(b / "run.json").find("\"peak_rss_mib\": null"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

// The split of --jobs cores: runs first, leftover cores to each run's agents; an explicit
// --threads fixes the threads and leaves jobs / threads runs at once.
TEST(CoreSplit, SharesTheCoresBetweenRunsAndAgents) {
  using mrta::app::split_cores;
  const auto check = [](mrta::app::CoreSplit s, int runs, int threads) {
    EXPECT_EQ(s.runs, runs);
    EXPECT_EQ(s.threads, threads);
  };
  check(split_cores(2, 0, 1), 1, 2);   // one run on two cores: both bid
  check(split_cores(2, 0, 10), 2, 1);  // a study: one run per core
  check(split_cores(8, 0, 3), 3, 2);   // 3 runs, 8 cores: 2 bidding threads each
  check(split_cores(1, 0, 5), 1, 1);
  check(split_cores(4, 2, 10), 2, 2);  // --threads 2 on 4 cores: 2 runs at once
  check(split_cores(2, 4, 10), 1, 4);  // more threads than cores: still one run
  check(split_cores(16, 2, 3), 3, 2);  // never more runs than there are
  check(split_cores(2, 0, 0), 1, 2);   // nothing to do
  EXPECT_EQ(mrta::app::resolve_threads(0), 0);
  EXPECT_EQ(mrta::app::resolve_threads(256), 256);
  EXPECT_THROW(mrta::app::resolve_threads(-1), mrta::InputError);
}

}  // namespace
