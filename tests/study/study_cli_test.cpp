// `mrtasim study` and `mrtasim merge` end to end: shards, merge, resume, SIGKILL, SIGINT,
// bad study files and the per-task table, on small studies of a small 48x32 scenario.
#include "cli_process.hpp"
#include "mrta/app/study_tables.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

using mrta::testing::data;
using mrta::testing::Output;
using mrta::testing::run;
using mrta::testing::slurp;

fs::path scratch(const std::string& name) { return mrta::testing::scratch("mrtasim-study-", name); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The rows of a table (header dropped), sorted.
std::vector<std::string> sorted_rows(const fs::path& table) {
  std::vector<std::string> rows = lines(slurp(table));
  if (!rows.empty()) rows.erase(rows.begin());
  std::sort(rows.begin(), rows.end());
  return rows;
}

// (cell, run) -> how many runs.csv rows have it; the cells of tiny and long have no comma.
std::map<std::string, int> key_counts(const fs::path& table) {
  std::map<std::string, int> counts;
  for (const std::string& row : sorted_rows(table)) {
    std::vector<std::string> f;
    std::istringstream in(row);
    for (std::string field; std::getline(in, field, ',');) f.push_back(field);
    ++counts[f.at(0) + "#" + f.at(5)];
  }
  return counts;
}

// Every row has as many fields as the header and the file ends in a newline.
void expect_untorn(const fs::path& table) {
  const std::string text = slurp(table);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << table;
  const std::vector<std::string> all = lines(text);
  const auto commas = std::count(all[0].begin(), all[0].end(), ',');
  for (const std::string& l : all) EXPECT_EQ(std::count(l.begin(), l.end(), ','), commas) << l;
}

// The distinct (cell, run) keys of rounds.csv's or tasks.csv's rows (cell and run are their
// first two fields).
std::map<std::string, int> round_keys(const fs::path& table) {
  std::map<std::string, int> keys;
  for (const std::string& row : sorted_rows(table)) {
    const std::size_t a = row.find(','), b = row.find(',', a + 1);
    keys[row.substr(0, a) + "#" + row.substr(a + 1, b - a - 1)] = 1;
  }
  return keys;
}

std::size_t row_count(const fs::path& table) {
  const std::string text = slurp(table);
  const auto n = std::count(text.begin(), text.end(), '\n');
  return n > 0 ? static_cast<std::size_t>(n - 1) : 0;
}

// Starts the binary in the background, output to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    std::vector<char*> argv{const_cast<char*>(MRTASIM_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(MRTASIM_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until `table` has at least `rows` rows (or 60 s pass).
void wait_for_rows(const fs::path& table, std::size_t rows) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (row_count(table) < rows && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

// tiny: 2 cells x 2 runs -> 4 rows, each (cell, run) once; rounds rows for exactly those
// runs; the manifest lists both cells; progress lines on a non-terminal stderr.
TEST(StudyCli, EndToEnd) {
  const fs::path out = scratch("e2e");
  const Output o = run("study " + data("tiny_study.yaml") + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_NE(o.text.find("study tiny: 2 cells, 4 runs, 0 already done, 4 to run on 2 threads"), std::string::npos)
      << o.text;
  EXPECT_NE(o.text.find("study: 4/4 (100.0%)"), std::string::npos) << o.text;
  const std::map<std::string, int> keys = key_counts(out / "runs.csv");
  EXPECT_EQ(keys, (std::map<std::string, int>{
                      {"variant=d3#0", 1}, {"variant=d3#1", 1}, {"variant=nearest#0", 1}, {"variant=nearest#1", 1}}));
  EXPECT_EQ(round_keys(out / "rounds.csv").size(), 4u);
  EXPECT_EQ(lines(slurp(out / "runs.csv"))[0].rfind("cell,scenario,map,method,depth,run,", 0), 0u);
  EXPECT_EQ(lines(slurp(out / "rounds.csv"))[0].rfind("cell,run,time,agent,", 0), 0u);
  const std::string manifest = slurp(out / "study.json");
  EXPECT_LT(manifest.find("\"variant=nearest\""), manifest.find("\"variant=d3\""));
  expect_untorn(out / "runs.csv");
  EXPECT_EQ(run("study " + data("tiny_study.yaml") + " --out " + out.string() + " --quiet").text.find("--resume") !=
                std::string::npos,
            true);
  fs::remove_all(out);
}

// Shards 0/2 and 1/2 merged: the same rows as one full run (timing off), and byte-identical
// to the full run's own merge (sorted by manifest cell order, then run).
TEST(StudyCli, MergedShardsEqualFullRun) {
  const fs::path base = scratch("shards");
  const std::string study = "study " + data("tiny_study.yaml") + " --no-timing --quiet --out " + base.string();
  ASSERT_EQ(run(study + "/full").status, 0);
  ASSERT_EQ(run(study + "/s0 --shard 0/2").status, 0);
  ASSERT_EQ(run(study + "/s1 --shard 1/2").status, 0);
  EXPECT_EQ(row_count(base / "s0/runs.csv"), 2u);
  EXPECT_EQ(row_count(base / "s1/runs.csv"), 2u);
  const Output m = run("merge " + (base / "s0").string() + " " + (base / "s1").string() + " " + (base / "s0").string() +
                       " --out " + (base / "merged").string());
  ASSERT_EQ(m.status, 0) << m.text;
  EXPECT_NE(m.text.find("merged 4 runs from 3 folders"), std::string::npos) << m.text;
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"})
    EXPECT_EQ(sorted_rows(base / "merged" / table), sorted_rows(base / "full" / table)) << table;
  ASSERT_EQ(run("merge " + (base / "full").string() + " --out " + (base / "full_sorted").string()).status, 0);
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"})
    EXPECT_EQ(slurp(base / "merged" / table), slurp(base / "full_sorted" / table)) << table;
  EXPECT_EQ(row_count(base / "merged/tasks.csv"), 4u * 12u) << "12 tasks in each of the 4 runs";
  const std::vector<std::string> merged = lines(slurp(base / "merged/runs.csv"));
  EXPECT_EQ(merged[1].rfind("variant=nearest,small,rooms,nearest,,0,", 0), 0u) << merged[1];
  EXPECT_EQ(merged[4].rfind("variant=d3,small,rooms,selective,3,1,", 0), 0u) << merged[4];
  fs::remove_all(base);
}

// A partial study (shard 0/2) resumed as the full study: each (cell, run) exactly once and
// the same rows as an uninterrupted run.
TEST(StudyCli, ResumeFinishesThePartialStudy) {
  const fs::path base = scratch("resume");
  const std::string study = "study " + data("tiny_study.yaml") + " --no-timing --quiet --out ";
  ASSERT_EQ(run(study + (base / "full").string()).status, 0);
  ASSERT_EQ(run(study + (base / "part").string() + " --shard 0/2").status, 0);
  const Output o = run("study " + data("tiny_study.yaml") + " --no-timing --resume --out " + (base / "part").string());
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_NE(o.text.find("2 already done, 2 to run"), std::string::npos) << o.text;
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"})
    EXPECT_EQ(sorted_rows(base / "part" / table), sorted_rows(base / "full" / table)) << table;
  const Output again = run("study " + data("tiny_study.yaml") + " --resume --out " + (base / "part").string());
  EXPECT_NE(again.text.find("4 already done, 0 to run"), std::string::npos) << again.text;
  EXPECT_EQ(row_count(base / "part/runs.csv"), 4u);
  fs::remove_all(base);
}

// A folder from before studies wrote tasks.csv (shard 0/2 without the file) resumed: the
// file gets its header and the rows of the runs of this session, which are those of a
// clean study; the kept runs have none.
TEST(StudyCli, ResumeOfAFolderWithoutTasksTable) {
  const fs::path base = scratch("no-tasks");
  const std::string study = "study " + data("tiny_study.yaml") + " --no-timing --quiet --out ";
  ASSERT_EQ(run(study + (base / "full").string()).status, 0);
  ASSERT_EQ(run(study + (base / "old").string() + " --shard 0/2").status, 0);
  fs::remove(base / "old/tasks.csv");
  ASSERT_EQ(run(study + (base / "old").string() + " --resume").status, 0);
  EXPECT_EQ(lines(slurp(base / "old/tasks.csv"))[0], lines(slurp(base / "full/tasks.csv"))[0]);
  ASSERT_EQ(run(study + (base / "s1").string() + " --shard 1/2").status, 0);
  EXPECT_EQ(sorted_rows(base / "old/tasks.csv"), sorted_rows(base / "s1/tasks.csv")) << "the runs of shard 1/2 only";
  EXPECT_EQ(sorted_rows(base / "old/runs.csv"), sorted_rows(base / "full/runs.csv"));
  fs::remove_all(base);
}

// The leftovers a kill could leave: rounds rows of a run missing from runs.csv (killed
// between its two appends) and a torn last line. --resume drops both and ends with the same
// rows as a clean study.
TEST(StudyCli, ResumeDropsLeftoversOfAKill) {
  const fs::path base = scratch("leftovers");
  const std::string study = "study " + data("tiny_study.yaml") + " --no-timing --quiet --out ";
  ASSERT_EQ(run(study + (base / "clean").string()).status, 0);
  ASSERT_EQ(run(study + (base / "dirty").string() + " --shard 1/2").status, 0);
  std::ofstream(base / "dirty/rounds.csv", std::ios::app)
      << "variant=nearest,0,0,0,6,0,0,0,6,0,7932,6,0,1,586,optimal,exact,false,false\n";
  std::ofstream(base / "dirty/tasks.csv", std::ios::app) << "variant=nearest,0,0,16.5,24.5,0,,43,0,false,false\n"
                                                         << "variant=nearest,0,1,25.5";
  std::ofstream(base / "dirty/runs.csv", std::ios::app) << "variant=nearest,small,rooms,nea";
  ASSERT_EQ(run(study + (base / "dirty").string() + " --resume").status, 0);
  expect_untorn(base / "dirty/runs.csv");
  expect_untorn(base / "dirty/tasks.csv");
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"})
    EXPECT_EQ(sorted_rows(base / "dirty" / table), sorted_rows(base / "clean" / table)) << table;
  fs::remove_all(base);
}

// long: 2 cells x 30 runs on one thread, SIGKILLed after >= 3 rows: no torn row, rounds.csv
// holds at most the killed run's extra rows; resumed, every run is there exactly once and
// the rows equal an uninterrupted study's.
TEST(StudyCli, KilledStudyResumesWithEveryRunOnce) {
  const fs::path base = scratch("kill");
  const fs::path out = base / "killed";
  const pid_t pid = spawn({"study", data("long_study.yaml"), "--jobs", "1", "--no-timing", "--out", out.string()},
                          base.string() + ".log");
  wait_for_rows(out / "runs.csv", 3);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::size_t before = row_count(out / "runs.csv");
  EXPECT_GE(before, 3u);
  EXPECT_LT(before, 60u) << "the study finished before it was killed";
  expect_untorn(out / "runs.csv");
  const Output o =
      run("study " + data("long_study.yaml") + " --jobs 2 --no-timing --quiet --resume --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  const std::map<std::string, int> keys = key_counts(out / "runs.csv");
  EXPECT_EQ(keys.size(), 60u);
  for (const auto& [key, n] : keys) EXPECT_EQ(n, 1) << key;
  EXPECT_EQ(round_keys(out / "rounds.csv").size(), 60u);
  EXPECT_EQ(row_count(out / "tasks.csv"), 60u * 30u) << "each run's 30 tasks once";
  ASSERT_EQ(run("study " + data("long_study.yaml") + " --no-timing --quiet --out " + (base / "clean").string()).status,
            0);
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"})
    EXPECT_EQ(sorted_rows(out / table), sorted_rows(base / "clean" / table)) << table;
  fs::remove_all(base);
  fs::remove(base.string() + ".log");
}

// SIGINT mid-way: exit 130, the finished runs kept with their rounds rows and nothing of
// the dropped ones; a resume completes the study.
TEST(StudyCli, InterruptExits130WithConsistentFiles) {
  const fs::path base = scratch("sigint");
  const fs::path out = base / "out";
  const pid_t pid =
      spawn({"study", data("long_study.yaml"), "--jobs", "2", "--out", out.string()}, base.string() + ".log");
  wait_for_rows(out / "runs.csv", 3);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(slurp(base.string() + ".log").find("continue with --resume"), std::string::npos);
  const std::map<std::string, int> keys = key_counts(out / "runs.csv");
  EXPECT_GE(keys.size(), 3u);
  EXPECT_LT(keys.size(), 60u);
  std::map<std::string, int> expected;
  for (const auto& [key, n] : keys) expected[key] = 1;
  EXPECT_EQ(round_keys(out / "rounds.csv"), expected);
  EXPECT_EQ(round_keys(out / "tasks.csv"), expected);
  expect_untorn(out / "runs.csv");
  expect_untorn(out / "rounds.csv");
  expect_untorn(out / "tasks.csv");
  ASSERT_EQ(run("study " + data("long_study.yaml") + " --quiet --resume --out " + out.string()).status, 0);
  EXPECT_EQ(key_counts(out / "runs.csv").size(), 60u);
  fs::remove_all(base);
  fs::remove(base.string() + ".log");
}

// A table's rows as fields by column name (header dropped), in file order.
std::vector<std::map<std::string, std::string>> records(const fs::path& table) {
  const std::vector<std::string> all = lines(slurp(table));
  if (all.empty()) return {};
  const std::vector<std::string> names = mrta::app::split_csv_line(all[0]);
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const std::vector<std::string> f = mrta::app::split_csv_line(all[i]);
    EXPECT_EQ(f.size(), names.size()) << all[i];
    std::map<std::string, std::string> r;
    for (std::size_t k = 0; k < std::min(f.size(), names.size()); ++k) r[names[k]] = f[k];
    out.push_back(std::move(r));
  }
  return out;
}

// tasks.csv of a study: per (cell, run) as many rows as runs.csv's tasks_total, the completed
// ones as many as tasks_completed, the last completion its makespan, ids 0.. in order, and
// each completed task done by one of the run's agents; a cell's rows (without `cell`) are
// those `mrtasim run` writes for the cell's scenario. Static and deadline cells both.
TEST(StudyCli, TasksTableMatchesTheRuns) {
  const fs::path base = scratch("tasks");
  const std::string study = "study " + data("tasks_study.yaml") + " --no-timing --quiet --jobs 2 --out ";
  ASSERT_EQ(run(study + (base / "s").string()).status, 0);
  EXPECT_EQ(lines(slurp(base / "s/tasks.csv"))[0],
            "cell,run,task,x,y,arrival_step,deadline_step,completed_step,agent,expired,unreachable");
  std::map<std::string, std::vector<std::map<std::string, std::string>>> by_run;
  for (auto& t : records(base / "s/tasks.csv")) by_run[t["cell"] + "#" + t["run"]].push_back(t);
  const auto runs = records(base / "s/runs.csv");
  ASSERT_EQ(runs.size(), 8u);
  ASSERT_EQ(by_run.size(), 8u);
  int expired = 0, arrived = 0;
  for (const auto& r : runs) {
    const auto& tasks = by_run[r.at("cell") + "#" + r.at("run")];
    ASSERT_EQ(tasks.size(), std::stoul(r.at("tasks_total"))) << r.at("cell");
    int completed = 0, last = -1;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto& t = tasks[i];
      EXPECT_EQ(t.at("task"), std::to_string(i));
      if (t.at("completed_step").empty()) {
        EXPECT_EQ(t.at("agent"), "");
      } else {
        ++completed;
        last = std::max(last, std::stoi(t.at("completed_step")));
        EXPECT_LT(std::stoi(t.at("agent")), std::stoi(r.at("agents")));
        if (!t.at("deadline_step").empty()) {
          EXPECT_LE(std::stoi(t.at("completed_step")), std::stoi(t.at("deadline_step")));
        }
      }
      expired += t.at("expired") == "true";
      arrived += t.at("arrival_step") != "0";
    }
    EXPECT_EQ(completed, std::stoi(r.at("tasks_completed"))) << r.at("cell");
    if (!r.at("makespan_steps").empty()) {
      EXPECT_EQ(last, std::stoi(r.at("makespan_steps"))) << r.at("cell");
    }
    EXPECT_EQ(r.at("makespan_steps").empty(), r.at("cell").find("deadlines") != std::string::npos)
        << "the static cells run to completion, the deadline cells to step 150";
  }
  EXPECT_GT(expired, 0);
  EXPECT_GT(arrived, 0);
  // The cell's own run, as `mrtasim run` writes it: the same rows after the cell column.
  const std::string cell = "\"world=deadlines,variant=d3\",";
  ASSERT_EQ(run("run " + data("small.yaml") + " --runs 2 --no-timing --quiet --out " + (base / "r").string() +
                " --set 'tasks.deadline={min: 20, max: 40}' --set 'tasks.arrival={probability: 0.2, max_open: 20}'" +
                " --set mission.max_steps=150 --set auction.depth=3")
                .status,
            0);
  std::vector<std::string> own;
  for (const std::string& row : lines(slurp(base / "s/tasks.csv")))
    if (row.rfind(cell, 0) == 0) own.push_back(row.substr(cell.size()));
  std::sort(own.begin(), own.end());
  EXPECT_FALSE(own.empty());
  EXPECT_EQ(own, sorted_rows(base / "r/tasks.csv"));
  fs::remove_all(base);
}

// With --no-timing the tables do not depend on --jobs: one thread writes them in work-list
// order, which is the order `merge` sorts any folder into.
TEST(StudyCli, TasksTableIsTheSameForAnyJobs) {
  const fs::path base = scratch("tasks-jobs");
  const std::string study = "study " + data("tasks_study.yaml") + " --no-timing --quiet --out ";
  ASSERT_EQ(run(study + (base / "one").string() + " --jobs 1").status, 0);
  ASSERT_EQ(run(study + (base / "two").string() + " --jobs 2").status, 0);
  ASSERT_EQ(run("merge " + (base / "two").string() + " --out " + (base / "sorted").string()).status, 0);
  for (const char* table : {"runs.csv", "rounds.csv", "tasks.csv"}) {
    EXPECT_EQ(sorted_rows(base / "one" / table), sorted_rows(base / "two" / table)) << table;
    EXPECT_EQ(slurp(base / "one" / table), slurp(base / "sorted" / table)) << table;
  }
  fs::remove_all(base);
}

// Bad study files and options exit 2 with the study file's FILE:LINE:COL.
TEST(StudyCli, BadStudiesExitTwo) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  const std::string small = data("small.yaml");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"name: b\nscenario: " + small + "\nruns: 2\naxes:\n  v: {ok: {}, bad: {set: [auction.depth=0]}}\n",
       "bad.yaml:5:15: cell v=bad: "},
      {"name: b\nscenario: missing.yaml\n", "bad.yaml:1:1: cell base: "},
      {"name: b\nscenario: " + small + "\nrunz: 2\n", "bad.yaml:3:1: unknown key 'runz'"},
      {"name: b\nscenario: " + small + "\naxes: [a, b]\n", "bad.yaml:3:7: axes must be a map"},
      {"name: b\nscenario: " + small + "\n# " + std::string(1 << 20, '-') + "\n",
       "bad.yaml: study file is larger than 1 MiB"},
  };
  for (const auto& [text, needle] : cases) {
    std::ofstream(dir / "bad.yaml") << text;
    const Output o = run("study " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(o.status, 2) << o.text;
    EXPECT_NE(o.text.find(needle), std::string::npos) << o.text;
    EXPECT_FALSE(fs::exists(dir / "out")) << "a bad cell must fail before any output";
  }
  EXPECT_EQ(run("study " + data("tiny_study.yaml") + " --shard 2/2 --out " + (dir / "out").string()).status, 2);
  EXPECT_EQ(run("study " + (dir / "none.yaml").string()).status, 2);
  fs::remove_all(dir);
}

// merge refuses folders whose headers differ, and folders that are not study outputs.
TEST(StudyCli, MergeRefusesMismatchedFolders) {
  const fs::path base = scratch("mismatch");
  ASSERT_EQ(run("study " + data("tiny_study.yaml") + " --quiet --out " + (base / "a").string()).status, 0);
  fs::create_directories(base / "b");
  fs::copy(base / "a", base / "b", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::string runs = slurp(base / "b/runs.csv");
  runs.replace(runs.find("state_hash"), 10, "state_hsh");
  std::ofstream(base / "b/runs.csv") << runs;
  Output o = run("merge " + (base / "a").string() + " " + (base / "b").string() + " --out " + (base / "m").string());
  EXPECT_EQ(o.status, 2) << o.text;
  EXPECT_NE(o.text.find("runs.csv: header differs"), std::string::npos) << o.text;
  fs::copy_file(base / "a/runs.csv", base / "b/runs.csv", fs::copy_options::overwrite_existing);
  fs::remove(base / "b/tasks.csv");
  o = run("merge " + (base / "a").string() + " " + (base / "b").string() + " --out " + (base / "m").string());
  EXPECT_EQ(o.status, 2) << o.text;
  EXPECT_NE(o.text.find("tasks.csv: exists in one of"), std::string::npos) << o.text;
  o = run("merge " + (base / "nothing").string() + " --out " + (base / "m").string());
  EXPECT_EQ(o.status, 2) << o.text;
  // A damaged manifest is refused at its place.
  fs::copy_file(base / "a/tasks.csv", base / "b/tasks.csv", fs::copy_options::overwrite_existing);
  const std::vector<std::pair<std::string, std::string>> manifests = {
      {R"({"cells": [{"nam": "x"}]})", "study.json:1:12: malformed manifest: cells[0] has no 'name'"},
      {R"({"cells": [{"name": 5}]})", "study.json:1:21: malformed manifest: cells[0].name must be a string, got '5'"},
      {R"({"cells": []})", "study.json:1:11: malformed manifest: no cells"},
      {R"({"cell": []})", "study.json:1:1: malformed manifest: no 'cells' list"},
      {"{\"cells\": [\n", "study.json:2:1: JSON syntax error: the text ends"},
  };
  for (const auto& [text, expected] : manifests) {
    std::ofstream(base / "b/study.json") << text;
    o = run("merge " + (base / "a").string() + " " + (base / "b").string() + " --out " + (base / "m").string());
    EXPECT_EQ(o.status, 2) << text << "\n" << o.text;
    EXPECT_NE(o.text.find(expected), std::string::npos) << text << "\n" << o.text;
  }
  fs::remove_all(base);
}

}  // namespace
