// End-to-end tests of the mrtasim binary: exit statuses, outputs and their determinism.
#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

using mrta::testing::data;
using mrta::testing::Output;
using mrta::testing::run;
using mrta::testing::slurp;

fs::path scratch(const std::string& name) { return mrta::testing::scratch("mrtasim-cli-", name); }

// rooms.png: a straight run of 10 free cells along row 3 costs 10 in 11 cells.
TEST(Cli, PlanPrintsCostAndLength) {
  for (const char* planner : {"astar", "field"}) {
    const Output o = run("plan " + data("rooms.png") + " 2.5 3.5 12.5 3.5 --planner " + planner);
    EXPECT_EQ(o.status, 0) << o.text;
    EXPECT_EQ(o.text, "cost 10\nlength 11\n");
  }
}

// A diagonal of 5 moves costs 5 sqrt(2) = 7.0710678118654755.
TEST(Cli, PlanDiagonal) {
  const Output o = run("plan " + data("rooms.png") + " 2.5 2.5 7.5 7.5");
  EXPECT_EQ(o.status, 0) << o.text;
  EXPECT_EQ(o.text, "cost 7.0710678118654755\nlength 6\n");
}

// split.png has two sealed rooms: no path, exit 3.
TEST(Cli, PlanUnreachableExitsThree) {
  const Output o = run("plan " + data("split.png") + " 3.5 3.5 40.5 3.5");
  EXPECT_EQ(o.status, 3);
  EXPECT_EQ(o.text, "unreachable\n");
}

// Bad input exits 2 with a message: a start in a wall, off the map, a missing map file, a bad planner.
TEST(Cli, PlanBadInputExitsTwo) {
  const std::array<std::pair<std::string, std::string>, 4> cases{{
      {"plan " + data("rooms.png") + " 16.5 3.5 3.5 3.5", "obstacle"},
      {"plan " + data("rooms.png") + " 3.5 3.5 480 3.5", "off the"},
      {"plan " + data("missing.png") + " 3.5 3.5 4.5 3.5", "missing.png"},
      {"plan " + data("rooms.png") + " 3.5 3.5 4.5 3.5 --planner dijkstra", "astar"},
  }};
  for (const auto& [args, needle] : cases) {
    const Output o = run(args);
    EXPECT_EQ(o.status, 2) << args;
    EXPECT_NE(o.text.find("error:"), std::string::npos) << o.text;
    EXPECT_NE(o.text.find(needle), std::string::npos) << o.text;
  }
}

// check prints the summary of a valid scenario and names the file and place of a bad one.
TEST(Cli, CheckValidatesScenarios) {
  const Output ok = run("check " + data("small.yaml"));
  EXPECT_EQ(ok.status, 0) << ok.text;
  EXPECT_NE(ok.text.find("48x32"), std::string::npos) << ok.text;
  EXPECT_NE(ok.text.find("agents 2"), std::string::npos) << ok.text;
  const Output bad = run("check " + data("small.yaml") + " --set auction.dpeth=6");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.text.find("depth"), std::string::npos) << bad.text;
}

// check prints the chosen method's own parameters from its registry entry (the scenario's
// value, else the default) and no other method's.
TEST(Cli, CheckPrintsTheMethodsOwnParameters) {
  const Output own = run("check " + data("small.yaml") + " --set auction.method=nearest --set auction.nearest=3");
  ASSERT_EQ(own.status, 0) << own.text;
  EXPECT_NE(own.text.find("auction nearest every 5 steps"), std::string::npos) << own.text;
  EXPECT_NE(own.text.find(", bundles 100, nearest 3, beta 0.5,"), std::string::npos) << own.text;
  const Output other = run("check " + data("small.yaml"));
  ASSERT_EQ(other.status, 0) << other.text;
  EXPECT_NE(other.text.find(", bundles 100, beta 0.5,"), std::string::npos) << other.text;
  const Output section = run("check " + data("small.yaml") + " --set auction.method=ssi");
  EXPECT_NE(section.text.find(", ssi.objective minisum, ssi.max_tasks 0,"), std::string::npos) << section.text;
}

// runs.csv has the contract columns and one row per run; every task is completed.
TEST(Cli, RunWritesTables) {
  const fs::path out = scratch("tables");
  const Output o = run("run " + data("small.yaml") + " --out " + out.string() + " --quiet");
  ASSERT_EQ(o.status, 0) << o.text;
  std::istringstream runs(slurp(out / "runs.csv"));
  std::string header, row;
  std::getline(runs, header);
  EXPECT_EQ(header.rfind("scenario,map,method,depth,run,seed,agents,tasks_total,tasks_completed,makespan_steps,"
                         "steps_simulated,aborted,distance_travelled,rounds,bid_ms,solve_ms",
                         0),
            0u);
  int rows = 0;
  while (std::getline(runs, row)) {
    ++rows;
    EXPECT_EQ(row.rfind("small,rooms,selective,3," + std::to_string(rows - 1) + ",", 0), 0u) << row;
    EXPECT_NE(row.find(",12,12,"), std::string::npos) << row;  // tasks_total, tasks_completed
  }
  EXPECT_EQ(rows, 4);
  const std::string rounds = slurp(out / "rounds.csv");
  EXPECT_EQ(rounds.rfind("run,time,agent,bids,bid_ms,solve_ms,planner_calls,cache_hits", 0), 0u);
  fs::remove_all(out);
}

// Point agents (radius 0, a valid value) run, with collisions on too, and finish every task.
TEST(Cli, PointAgentsRun) {
  const fs::path out = scratch("points");
  const Output o = run("run " + data("small.yaml") + " --runs 1 --no-render --quiet --set map.agent_radius=0" +
                       " --set map.agent_collisions=true --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_NE(slurp(out / "runs.csv").find(",12,12,"), std::string::npos);  // tasks_total, tasks_completed
  fs::remove_all(out);
}

// Same seed: byte-identical runs.csv and rounds.csv with 1 and 2 jobs (--no-timing zeroes the
// wall-clock columns, the only ones that may differ).
TEST(Cli, RunIsDeterministicAcrossJobs) {
  const fs::path a = scratch("jobs1"), b = scratch("jobs2");
  ASSERT_EQ(run("run " + data("small.yaml") + " --no-timing --quiet --jobs 1 --out " + a.string()).status, 0);
  ASSERT_EQ(run("run " + data("small.yaml") + " --no-timing --quiet --jobs 2 --out " + b.string()).status, 0);
  EXPECT_EQ(slurp(a / "runs.csv"), slurp(b / "runs.csv"));
  EXPECT_EQ(slurp(a / "rounds.csv"), slurp(b / "rounds.csv"));
  EXPECT_FALSE(slurp(a / "runs.csv").empty());
  fs::remove_all(a);
  fs::remove_all(b);
}

// --jobs 0 means all cores, as absent does: the same bytes as --jobs 1.
TEST(Cli, RunJobsZeroIsAllCores) {
  const fs::path a = scratch("jobs0"), b = scratch("jobs1of0");
  const Output zero = run("run " + data("small.yaml") + " --no-timing --quiet --jobs 0 --out " + a.string());
  ASSERT_EQ(zero.status, 0) << zero.text;
  ASSERT_EQ(run("run " + data("small.yaml") + " --no-timing --quiet --jobs 1 --out " + b.string()).status, 0);
  EXPECT_EQ(slurp(a / "runs.csv"), slurp(b / "runs.csv"));
  EXPECT_EQ(slurp(a / "rounds.csv"), slurp(b / "rounds.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// A negative or too large --jobs or --threads is refused by run and study with one message,
// exit 2, and nothing is written.
TEST(Cli, BadJobsRefusedAlikeByEveryCommand) {
  const std::string study = std::string(MRTA_SOURCE_DIR) + "/tests/study/data/tiny_study.yaml";
  struct Case {
    std::string option, value, expected;
  };
  const std::vector<Case> cases = {
      {"--jobs", "-1", "must be in 0..1024 (0 or absent: all cores), got -1"},
      {"--jobs", "1025", "must be in 0..1024 (0 or absent: all cores), got 1025"},
      {"--threads", "-1", "must be in 0..256 (0 or absent: from --jobs), got -1"},
      {"--threads", "257", "must be in 0..256 (0 or absent: from --jobs), got 257"},
  };
  for (const Case& c : cases) {
    const fs::path out = scratch("bad" + c.option.substr(2) + c.value);
    for (const std::string& command : {"run " + data("small.yaml"), "study " + study}) {
      const Output o = run(command + " --quiet " + c.option + " " + c.value + " --out " + out.string());
      EXPECT_EQ(o.status, 2) << command;
      EXPECT_EQ(o.text, "error: " + c.option + ": " + c.expected + "\n") << command;
      EXPECT_FALSE(fs::exists(out)) << command;
    }
  }
}

// --dump-rounds writes one JSON per round in the documented shape.
TEST(Cli, DumpRoundsShape) {
  const fs::path out = scratch("dump");
  ASSERT_EQ(run("run " + data("small.yaml") + " --runs 1 --dump-rounds --quiet --out " + out.string()).status, 0);
  const std::string j = slurp(out / "rounds" / "run-0" / "round-0.json");
  for (const char* key :
       {"\"time\": 0", "\"params\"", "\"reward\": 300", "\"alpha\": 0.7", "\"tasks\"", "\"agents\"",
        "\"current_task\": null", "\"planner_calls\"", "\"cache_hits\"", "\"bids\"", "\"travel_cost\"", "\"penalty\"",
        "\"utility\"", "\"assignment\"", "\"objective\"", "\"solver\": \"exact\"", "\"status\": \"optimal\""})
    EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j.substr(0, 400);
  EXPECT_TRUE(fs::exists(out / "rounds" / "run-0" / "round-5.json"));
  fs::remove_all(out);
}

// The dynamic scenario aborts at 150 and writes its snapshots per run.
TEST(Cli, DynamicRunAbortsAndSnapshots) {
  const fs::path out = scratch("dynamic");
  const Output o = run("run " + data("small_dynamic.yaml") + " --quiet --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  const std::string runs = slurp(out / "runs.csv");
  EXPECT_NE(runs.find(",150,true,"), std::string::npos) << runs;  // steps_simulated, aborted
  EXPECT_TRUE(fs::exists(out / "snapshots" / "run-0" / "step-0.png"));
  EXPECT_TRUE(fs::exists(out / "snapshots" / "run-1" / "step-50.png"));
  fs::remove_all(out);
}

// render writes exactly the asked steps of one run into its own folder, and maps writes one
// figure per map at map size x scale.
TEST(Cli, RenderAndMapsCommands) {
  const fs::path out = scratch("render");
  const Output r = run("render " + data("small.yaml") + " --at 0,7,30 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.text;
  for (const char* f : {"step-0.png", "step-7.png", "step-30.png"})
    EXPECT_TRUE(fs::exists(out / "render" / "run-0" / f)) << f;
  EXPECT_FALSE(fs::exists(out / "snapshots"));
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
  const Output m = run("maps " + data("rooms.png") + " " + data("split.png") + " --scale 3 --out " + out.string());
  ASSERT_EQ(m.status, 0) << m.text;
  const std::string png = slurp(out / "rooms.png");
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) |
           (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 48u * 3);  // IHDR width
  EXPECT_EQ(be32(20), 32u * 3);  // IHDR height
  EXPECT_TRUE(fs::exists(out / "split.png"));
  fs::remove_all(out);
  // Two maps of one stem would write one figure: refused, nothing written.
  const Output clash =
      run("maps " + data("rooms.png") + " " + data("split.png") + " " + data("rooms.png") + " --out " + out.string());
  EXPECT_EQ(clash.status, 2) << clash.text;
  EXPECT_NE(clash.text.find("rooms.png's is; rename one of the two maps"), std::string::npos) << clash.text;
  EXPECT_FALSE(fs::exists(out));
  // A bad map anywhere in the list: exit 2 before any figure is written.
  const Output bad = run("maps " + data("rooms.png") + " " + data("missing.png") + " --out " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.text;
  EXPECT_FALSE(fs::exists(out / "rooms.png"));
}

// Snapshots of a map too large to draw at its render.scale: exit 2 at render.scale with the
// largest scale that draws, before any run (nothing written); --no-render runs.
TEST(Cli, FrameTooLargeToDrawIsRefusedBeforeTheRuns) {
  const fs::path out = scratch("frame-limit");
  const std::string scenario = std::string(MRTA_SOURCE_DIR) + "/scenarios/scale/map_1024.yaml";
  const Output o = run("render " + scenario + " --at 0 --set render.scale=12 --out " + out.string());
  EXPECT_EQ(o.status, 2) << o.text;
  EXPECT_NE(o.text.find("error: render.scale: the 1024x1024 map at render.scale 12"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("render.scale 11 or less draws it"), std::string::npos) << o.text;
  EXPECT_FALSE(fs::exists(out));
  const Output plain = run("run " + scenario +
                           " --runs 1 --set render.scale=12 --set mission.max_steps=1 --quiet "
                           "--no-render --out " +
                           out.string());
  EXPECT_EQ(plain.status, 0) << plain.text;
  fs::remove_all(out);
}

// An output folder that cannot be created is a clear error, exit 2, nothing written.
TEST(Cli, UnwritableOutputFolder) {
  const Output o = run("run " + data("small.yaml") + " --quiet --out /proc/mrtasim-cannot-write");
  EXPECT_EQ(o.status, 2) << o.text;
  EXPECT_NE(o.text.find("/proc/mrtasim-cannot-write"), std::string::npos) << o.text;
}

// An answer that cannot be written (stdout on a full device) fails with a message on stderr
// instead of exiting 0; a bad input keeps its own status.
TEST(Cli, UnwritableStandardOutputFails) {
  for (const std::string& args :
       std::vector<std::string>{"methods", "plan " + data("rooms.png") + " 2.5 3.5 12.5 3.5"}) {
    const Output o = mrta::testing::run_redirected(args, "2>&1 >/dev/full");
    EXPECT_EQ(o.status, 1) << args << ": " << o.text;
    EXPECT_EQ(o.text, "error: cannot write to standard output\n") << args;
  }
  const Output bad = mrta::testing::run_redirected("plan " + data("missing.png") + " 1 1 2 2", "2>&1 >/dev/full");
  EXPECT_EQ(bad.status, 2) << bad.text;
  EXPECT_EQ(run("methods").status, 0);
}

// SIGINT or SIGTERM during a long run: exit 130 / 143, and runs.csv holds the header and
// only complete rows of runs that finished (fewer than asked for); no temporary file is left.
TEST(Cli, InterruptKeepsFinishedRuns) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path out = scratch("interrupt" + std::to_string(sig));
    const std::string exe = MRTASIM_EXE, scenario = data("small.yaml"), dir = out.string();
    std::vector<std::string> args = {exe, "run", scenario, "--runs", "100000", "--jobs", "1", "--quiet", "--out", dir};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    std::istringstream runs(slurp(out / "runs.csv"));
    std::string line;
    std::getline(runs, line);
    EXPECT_EQ(line.rfind("scenario,map,", 0), 0u);
    int rows = 0;
    while (std::getline(runs, line)) {
      ++rows;
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), 22) << line;
    }
    EXPECT_GT(rows, 0);
    EXPECT_LT(rows, 100000);
    for (const auto& entry : fs::directory_iterator(out))
      EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    fs::remove_all(out);
  }
}

}  // namespace
