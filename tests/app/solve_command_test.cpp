// `mrtasim solve ROUND.json` end to end: dumped rounds solve again to the run's objective,
// a combinatorial auction written by hand solves to its known optimum with every solver,
// and malformed files or arguments exit 2 naming the place.
#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

using mrta::testing::data;
using mrta::testing::Output;
using mrta::testing::run;
using mrta::testing::slurp;

fs::path solve_scratch(const std::string& name) { return mrta::testing::scratch("mrtasim-solve-", name); }

// The text after "KEY: " on its line of `text`, or "" when absent.
std::string field(const std::string& text, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("(^|\n)" + key + ": ([^\n]*)"))) return "";
  return m[2];
}

// The recorded program objective of a dump: `"program": {"objective": X`.
std::string dumped_objective(const std::string& json) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"program\": \\{\\s*\"objective\": ([^,\\s]+)"))) return "";
  return m[1];
}

// Every round of a run, dumped and solved again by `solve` with the run's solver (exact):
// the same objective, digit for digit; CBC agrees to 1e-6.
TEST(SolveCommand, DumpedRoundsSolveToTheRunsObjective) {
  const fs::path out = solve_scratch("roundtrip");
  ASSERT_EQ(
      run("run " + data("small.yaml") + " --runs 1 --dump-rounds --quiet --no-render --out " + out.string()).status, 0);
  int rounds = 0;
  for (const auto& e : fs::directory_iterator(out / "rounds" / "run-0")) {
    const std::string want = dumped_objective(slurp(e.path()));
    ASSERT_FALSE(want.empty()) << e.path();
    const Output exact = run("solve " + e.path().string());
    ASSERT_EQ(exact.status, 0) << exact.text;
    EXPECT_EQ(field(exact.text, "objective"), want) << e.path() << "\n" << exact.text;
    EXPECT_EQ(field(exact.text, "status"), "optimal") << exact.text;
    EXPECT_EQ(field(exact.text, "gap"), "0") << exact.text;
    const Output cbc = run("solve " + e.path().string() + " --solver cbc");
    ASSERT_EQ(cbc.status, 0) << cbc.text;
    EXPECT_NEAR(std::stod(field(cbc.text, "objective")), std::stod(want), 1e-6) << cbc.text;
    ++rounds;
  }
  EXPECT_GT(rounds, 3);
  fs::remove_all(out);
}

// Goods 10-13 as tasks, bidders 0-3 as agents, XOR bids (solver_contract_test.cpp has the
// same auction): the unique optimum 12.5 takes bids 1, 4, 5 and 7.
const char* kAuction = R"({
  "tasks": [{"id": 10}, {"id": 11}, {"id": 12}, {"id": 13}],
  "agents": [{"id": 0}, {"id": 1}, {"id": 2}, {"id": 3}],
  "bids": [
    {"agent": 0, "tasks": [10, 11], "utility": 6},
    {"agent": 0, "tasks": [12], "utility": 3},
    {"agent": 0, "tasks": [10, 11, 12, 13], "utility": 10},
    {"agent": 1, "tasks": [11, 12], "utility": 5},
    {"agent": 1, "tasks": [13], "utility": 4},
    {"agent": 2, "tasks": [10], "utility": 3},
    {"agent": 2, "tasks": [12, 13], "utility": 6},
    {"agent": 3, "tasks": [11], "utility": 2.5},
    {"agent": 3, "tasks": [13], "utility": 4.2}
  ]
}
)";

TEST(SolveCommand, CombinatorialAuctionKnownOptimumWithEverySolver) {
  const fs::path dir = solve_scratch("auction");
  fs::create_directories(dir);
  const std::string file = (dir / "auction.json").string();
  std::ofstream(file) << kAuction;
  for (const char* solver : {"exact", "cbc"}) {
    const Output o = run("solve " + file + " --solver " + solver);
    ASSERT_EQ(o.status, 0) << o.text;
    EXPECT_EQ(field(o.text, "objective"), "12.5") << solver << "\n" << o.text;
    EXPECT_EQ(field(o.text, "bound"), "12.5") << solver << "\n" << o.text;
    EXPECT_EQ(field(o.text, "status"), "optimal") << solver;
    EXPECT_EQ(field(o.text, "chosen"), "4 bids") << solver;
    for (const char* line : {"bid 1: agent 0, tasks [12], utility 3\n", "bid 4: agent 1, tasks [13], utility 4\n",
                             "bid 5: agent 2, tasks [10], utility 3\n", "bid 7: agent 3, tasks [11], utility 2.5\n"})
      EXPECT_NE(o.text.find(line), std::string::npos) << solver << ": " << line << o.text;
  }
  // A wall-clock cap that the solve does not reach changes nothing, and is stated.
  for (const char* solver : {"exact", "cbc"}) {
    const Output capped = run("solve " + file + " --solver " + solver + " --time-limit 60000");
    ASSERT_EQ(capped.status, 0) << capped.text;
    EXPECT_EQ(field(capped.text, "objective"), "12.5") << solver << "\n" << capped.text;
    EXPECT_EQ(field(capped.text, "status"), "optimal") << solver;
    EXPECT_EQ(field(capped.text, "solver"), std::string(solver) + ", budget 500000, time limit 60000 ms");
  }
  // A gap tolerance is stated, and whatever it stops at is within it, with a bound covering 12.5.
  for (const char* solver : {"exact", "cbc"}) {
    const Output loose = run("solve " + file + " --solver " + solver + " --gap 0.5");
    ASSERT_EQ(loose.status, 0) << loose.text;
    EXPECT_EQ(field(loose.text, "solver"), std::string(solver) + ", budget 500000, gap tolerance 0.5");
    EXPECT_GE(std::stod(field(loose.text, "bound")), 12.5 - 1e-9) << loose.text;
    EXPECT_LE(std::stod(field(loose.text, "objective")), 12.5 + 1e-9) << loose.text;
    EXPECT_LE(std::stod(field(loose.text, "gap")), 0.5) << loose.text;
  }
  // A budget of 0 nodes: whatever is returned is feasible, and the bound covers 12.5.
  const Output limited = run("solve " + file + " --budget 0");
  ASSERT_EQ(limited.status, 0) << limited.text;
  EXPECT_GE(std::stod(field(limited.text, "bound")), 12.5 - 1e-9) << limited.text;
  fs::remove_all(dir);
}

// The same kind of auction in the CATS format: bidder 0 (dummy good 4) bids 10 on {0, 1}
// and 9 on {2, 3}, bidder 1 (dummy 5) 8 on {2, 3} and 3 on {3}, and lone bids 6 on {0}, 6 on
// {1} and 4 on {2}. The optimum takes bidder 0's {2, 3} and both lone 6s: 21.
const char* const kCatsAuction =
    "%% a CATS file\n\ngoods 4\nbids 7\ndummy 2\n\n"
    "100\t10\t0\t1\t4\t#\n101\t9\t2\t3\t4\t#\n102\t6\t0\t#\n103\t6\t1\t#\n"
    "104\t8\t2\t3\t5\t#\n105\t3\t3\t5\t#\n106\t4\t2\t#\n";

TEST(SolveCommand, CatsAuctionSolvesWithEverySolver) {
  const fs::path dir = solve_scratch("cats");
  fs::create_directories(dir);
  const std::string file = (dir / "auction.txt").string();
  std::ofstream(file) << kCatsAuction;
  for (const char* solver : {"exact", "cbc"}) {
    const Output o = run("solve " + file + " --solver " + solver);
    ASSERT_EQ(o.status, 0) << o.text;
    EXPECT_EQ(field(o.text, "auction"),
              file + " (CATS, 4 goods, 2 dummy): 5 bidders, 4 goods in bids, 7 bids, 7 columns")
        << o.text;
    EXPECT_EQ(field(o.text, "objective"), "21") << solver << "\n" << o.text;
    EXPECT_EQ(field(o.text, "status"), "optimal") << solver;
    EXPECT_EQ(field(o.text, "chosen"), "3 bids") << solver;
    for (const char* line : {"bid 101: bidder 0, goods [2, 3], price 9\n", "bid 102: bidder 1, goods [0], price 6\n",
                             "bid 103: bidder 2, goods [1], price 6\n"})
      EXPECT_NE(o.text.find(line), std::string::npos) << solver << ": " << line << o.text;
  }
  std::ofstream(file) << "goods 4\nbids 1\n0 5 9 #\n";
  const Output bad = run("solve " + file);
  EXPECT_EQ(bad.status, 2) << bad.text;
  EXPECT_NE(bad.text.find("error: " + file + ":3:5: good 9 is out of range"), std::string::npos) << bad.text;
  fs::remove_all(dir);
}

TEST(SolveCommand, MalformedInputExitsTwoNamingThePlace) {
  const fs::path dir = solve_scratch("bad");
  fs::create_directories(dir);
  const std::string file = (dir / "bad.json").string();
  std::ofstream(file) << "{\n  \"tasks\": [{\"id\": 1}],\n  \"agents\": [{\"id\": 0}],\n"
                         "  \"bids\": [{\"agent\": 0, \"tasks\": [2], \"utility\": 5}]\n}\n";
  const Output bad = run("solve " + file);
  EXPECT_EQ(bad.status, 2) << bad.text;
  EXPECT_NE(bad.text.find("error: " + file + ":4:"), std::string::npos) << bad.text;
  EXPECT_NE(bad.text.find("task 2 is not announced"), std::string::npos) << bad.text;
  const Output missing = run("solve " + (dir / "none.json").string());
  EXPECT_EQ(missing.status, 2) << missing.text;
  const Output solver = run("solve " + file + " --solver gurobi");
  EXPECT_EQ(solver.status, 2) << solver.text;
  EXPECT_NE(solver.text.find("registered: cbc, exact"), std::string::npos) << solver.text;
  for (const char* limit : {"-5", "nan", "inf"}) {
    const Output bad_limit = run("solve " + file + " --time-limit " + limit);
    EXPECT_EQ(bad_limit.status, 2) << limit << ": " << bad_limit.text;
    EXPECT_NE(bad_limit.text.find("--time-limit"), std::string::npos) << bad_limit.text;
  }
  for (const char* budget : {"-1", "2000000000000"}) {  // the scenario key's range, 0..1e12
    const Output bad_budget = run("solve " + file + " --budget " + budget);
    EXPECT_EQ(bad_budget.status, 2) << budget << ": " << bad_budget.text;
    EXPECT_NE(bad_budget.text.find("--budget: must be in 0..1000000000000"), std::string::npos) << bad_budget.text;
  }
  for (const char* gap : {"-0.1", "1.5", "nan"}) {
    const Output bad_gap = run("solve " + file + " --gap " + gap);
    EXPECT_EQ(bad_gap.status, 2) << gap << ": " << bad_gap.text;
    EXPECT_NE(bad_gap.text.find("--gap"), std::string::npos) << bad_gap.text;
  }
  fs::remove_all(dir);
}

}  // namespace
