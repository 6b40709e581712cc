// What mrtasim says at the terminal, through the real binary: the summary after run and
// study, refusing folders with earlier results (--force, --resume), render's reports, and
// command-line mistakes in the `error: ...` form.
#include "cli_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using mrta::testing::data;
using mrta::testing::Output;
using mrta::testing::run;
using mrta::testing::run_stderr;
using mrta::testing::run_stdout;
using mrta::testing::slurp;

fs::path term_scratch(const std::string& name) { return mrta::testing::scratch("mrtasim-term-", name); }

const std::string kStudy = std::string(MRTA_SOURCE_DIR) + "/tests/study/data/tiny_study.yaml";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The values of one column of a CSV file without quoted fields.
std::vector<std::string> column(const fs::path& csv, const std::string& name) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string f; std::getline(header, f, ',');) names.push_back(f);
  const auto at = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.emplace_back();
    values.push_back(at < fields.size() ? fields[at] : "");
  }
  return values;
}

std::string fixed1(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The summary's mean and median of makespan agree with runs.csv; it names every output.
TEST(CliSummary, RunPrintsTableAndOutputs) {
  const fs::path out = term_scratch("summary");
  const Output o = run_stderr("run " + data("small.yaml") + " --no-timing --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  std::vector<double> m;
  for (const std::string& v : column(out / "runs.csv", "makespan_steps")) m.push_back(std::stod(v));
  ASSERT_EQ(m.size(), 4u);
  const double mean = std::accumulate(m.begin(), m.end(), 0.0) / 4;
  std::sort(m.begin(), m.end());
  const double median = (m[1] + m[2]) / 2;
  EXPECT_TRUE(contains(o.text, "summary of small: 4 runs (4 new)")) << o.text;
  // "selective  4  makespan  MEAN  SD  MEDIAN  -": the row of the one method.
  std::istringstream lines(o.text);
  std::string row;
  while (std::getline(lines, row) && !contains(row, "  selective")) {}
  std::istringstream fields(row);
  std::string name, runs, metric, mean_text, sd_text, median_text, ms;
  fields >> name >> runs >> metric >> mean_text >> sd_text >> median_text >> ms;
  EXPECT_EQ(runs, "4") << row;
  EXPECT_EQ(metric, "makespan") << row;
  EXPECT_EQ(mean_text, fixed1(mean)) << row;
  EXPECT_EQ(median_text, fixed1(median)) << row;
  EXPECT_EQ(ms, "-") << row;  // --no-timing
  EXPECT_TRUE(contains(o.text, (out / "runs.csv").string())) << o.text;
  EXPECT_TRUE(contains(o.text, (out / "rounds.csv").string())) << o.text;
  fs::remove_all(out);
}

// --summary moves the table to stdout; --quiet prints nothing at all.
TEST(CliSummary, SummaryFlagAndQuiet) {
  const fs::path a = term_scratch("summary-stdout"), b = term_scratch("summary-quiet");
  const Output on_stdout = run_stdout("run " + data("small.yaml") + " --runs 2 --summary --out " + a.string());
  ASSERT_EQ(on_stdout.status, 0) << on_stdout.text;
  EXPECT_TRUE(contains(on_stdout.text, "summary of small: 2 runs")) << on_stdout.text;
  const Output quiet = run("run " + data("small.yaml") + " --runs 2 --quiet --out " + b.string());
  ASSERT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.text, "");
  fs::remove_all(a);
  fs::remove_all(b);
}

// An aborting scenario is summarised by its completions.
TEST(CliSummary, AbortedRunsReportCompletions) {
  const fs::path out = term_scratch("summary-abort");
  const Output o = run_stderr("run " + data("small_dynamic.yaml") + " --no-render --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  EXPECT_TRUE(contains(o.text, "completed (2 aborted)")) << o.text;
  std::vector<double> c;
  for (const std::string& v : column(out / "runs.csv", "tasks_completed")) c.push_back(std::stod(v));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(contains(o.text, fixed1((c[0] + c[1]) / 2))) << o.text;
  fs::remove_all(out);
}

// A study ends with one line per cell.
TEST(CliSummary, StudyPrintsOneLinePerCell) {
  const fs::path out = term_scratch("study-summary");
  const Output listed = run_stdout("study " + kStudy + " --list");
  ASSERT_EQ(listed.status, 0);
  const Output o = run_stdout("study " + kStudy + " --no-render --summary --jobs 1 --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.text;
  std::istringstream cells(listed.text);
  int n = 0;
  for (std::string line; std::getline(cells, line); ++n) {
    const std::string cell = line.substr(0, line.find('\t'));
    EXPECT_TRUE(contains(o.text, "  " + cell + " ")) << cell << "\n" << o.text;
  }
  EXPECT_GT(n, 1);
  fs::remove_all(out);
}

// A second run into the same folder is refused and changes nothing; --force replaces every
// earlier output, stale snapshots of runs that no longer exist included.
TEST(CliFolders, RunRefusesEarlierResultsUnlessForced) {
  const fs::path out = term_scratch("refuse");
  const std::string args = "run " + data("small_dynamic.yaml") + " --quiet --no-timing --out " + out.string();
  ASSERT_EQ(run(args).status, 0);
  const std::string before = slurp(out / "runs.csv");
  const Output again = run(args + " --runs 1");
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(
      again.text,
      "error: " + out.string() +
          ": holds earlier results (runs.csv, rounds.csv, tasks.csv, run.json, snapshots/); use --force to replace "
          "them, --resume to run only the missing runs, or another --out\n");
  EXPECT_EQ(slurp(out / "runs.csv"), before);
  const Output forced = run(args + " --runs 1 --force");
  ASSERT_EQ(forced.status, 0) << forced.text;
  EXPECT_EQ(column(out / "runs.csv", "run"), std::vector<std::string>{"0"});
  EXPECT_TRUE(fs::exists(out / "snapshots" / "run-0" / "step-0.png"));
  EXPECT_FALSE(fs::exists(out / "snapshots" / "run-1"));  // the old run 1's images are gone
  const Output both = run(args + " --force --resume");
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.text.rfind("error: run: --force excludes --resume", 0), 0u) << both.text;
  fs::remove_all(out);
}

// --resume runs only the missing runs: the tables equal those of one uninterrupted run.
TEST(CliFolders, RunResumeCompletesTheTables) {
  const fs::path whole = term_scratch("whole"), parts = term_scratch("parts");
  const std::string base = "run " + data("small.yaml") + " --no-timing --out ";
  ASSERT_EQ(run(base + whole.string() + " --quiet").status, 0);
  ASSERT_EQ(run(base + parts.string() + " --quiet --runs 2").status, 0);
  const Output resumed = run_stderr(base + parts.string() + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.text;
  EXPECT_TRUE(contains(resumed.text, "4 runs (2 new, 2 kept)")) << resumed.text;
  EXPECT_EQ(slurp(parts / "runs.csv"), slurp(whole / "runs.csv"));
  EXPECT_EQ(slurp(parts / "rounds.csv"), slurp(whole / "rounds.csv"));
  // Another seed would mix runs of two experiments: refused, nothing changed.
  const Output other = run(base + parts.string() + " --resume --seed 8");
  EXPECT_EQ(other.status, 2);
  EXPECT_TRUE(contains(other.text, "was made with another seed")) << other.text;
  EXPECT_EQ(slurp(parts / "runs.csv"), slurp(whole / "runs.csv"));
  // Fewer runs than the folder holds: refused too.
  const Output fewer = run(base + parts.string() + " --resume --runs 3");
  EXPECT_EQ(fewer.status, 2);
  EXPECT_TRUE(contains(fewer.text, "holds run 3, outside the runs asked for (0..2)")) << fewer.text;
  fs::remove_all(whole);
  fs::remove_all(parts);
}

// render writes into OUT/render/run-K, reports steps past the run's end, writes the last
// frame only for `end`, and refuses a folder it already rendered into.
TEST(CliRender, ReportsStepsPastTheEnd) {
  const fs::path out = term_scratch("render-end");
  const fs::path dir = out / "render" / "run-0";
  const std::string args = "render " + data("small_dynamic.yaml") + " --out " + out.string();
  const Output past = run(args + " --at 0,500,900");
  ASSERT_EQ(past.status, 0) << past.text;
  EXPECT_TRUE(contains(past.text,
                       "warning: run 0 ended at step 150: no frame for steps 500, 900 (--at end adds the last frame)"))
      << past.text;
  EXPECT_TRUE(fs::exists(dir / "step-0.png"));
  EXPECT_FALSE(fs::exists(dir / "step-500.png"));
  EXPECT_FALSE(fs::exists(dir / "step-150.png"));
  const Output again = run(args + " --at 0");
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(contains(again.text, "holds earlier results (run-0/)")) << again.text;
  const Output end = run(args + " --at 20,end --force");
  ASSERT_EQ(end.status, 0) << end.text;
  EXPECT_TRUE(fs::exists(dir / "step-20.png"));
  EXPECT_TRUE(fs::exists(dir / "step-150.png"));
  EXPECT_FALSE(fs::exists(dir / "step-0.png"));  // --force cleared the earlier render
  EXPECT_FALSE(contains(end.text, "warning")) << end.text;
  fs::remove_all(out);
}

// --video alone writes the video (the scenario has render.video off), and so does the key alone.
TEST(CliRender, VideoAloneWritesTheVideo) {
  const fs::path a = term_scratch("render-video"), b = term_scratch("render-video-key");
  const std::string scenario = data("small.yaml") + " --set mission.max_steps=40";
  const Output flag = run("render " + scenario + " --video --out " + a.string());
  ASSERT_EQ(flag.status, 0) << flag.text;
  EXPECT_GT(fs::file_size(a / "render" / "run-0" / "small.mp4"), 1000u);
  EXPECT_TRUE(contains(flag.text, (a / "render" / "run-0" / "small.mp4").string())) << flag.text;
  const Output key = run("render " + scenario + " --set render.video=true --out " + b.string());
  ASSERT_EQ(key.status, 0) << key.text;
  EXPECT_TRUE(fs::exists(b / "render" / "run-0" / "small.mp4"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// Malformed --at lists are refused before anything runs.
TEST(CliRender, MalformedStepListsRefused) {
  const fs::path out = term_scratch("render-bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0,,5", "error: --at: '0,,5' has an empty step: give steps as 0,100,250 (or end)\n"},
      {"0,5,", "error: --at: '0,5,' has an empty step: give steps as 0,100,250 (or end)\n"},
      {"0,x", "error: --at: 'x' is not a step: each must be an integer in 0..10000000 or end\n"},
      {"-3", "error: --at: '-3' is not a step: each must be an integer in 0..10000000 or end\n"},
  };
  for (const auto& [at, expected] : cases) {
    const Output o = run("render " + data("small.yaml") + " --at=" + at + " --out " + out.string());
    EXPECT_EQ(o.status, 2) << at;
    EXPECT_EQ(o.text, expected) << at;
    EXPECT_FALSE(fs::exists(out)) << at;
  }
}

// Every command-line mistake: `error: ...`, exit 2, with a close match where there is one.
TEST(CliMessages, CommandLineMistakes) {
  const std::string small = data("small.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"runn " + small, "error: unknown command 'runn'; did you mean 'run'?\n"},
      {"stduy x.yaml", "error: unknown command 'stduy'; did you mean 'study'?\n"},
      {"frobnicate",
       "error: unknown command 'frobnicate'; commands: plan, check, run, render, study, merge, "
       "methods, maps, compare, solve, bound\n"},
      {"",
       "error: a command is required; commands: plan, check, run, render, study, merge, methods, maps, compare, solve, "
       "bound (see "
       "mrtasim --help)\n"},
      {"run " + small + " --sed 5", "error: run: unknown option '--sed'; did you mean '--seed'?\n"},
      {"study x.yaml --resme", "error: study: unknown option '--resme'; did you mean '--resume'?\n"},
      {"run " + small + " --zzzzzz", "error: run: unknown option '--zzzzzz' (see mrtasim run --help)\n"},
      {"run " + small + " --runs 0", "error: --runs: must be in 1..100000, got 0\n"},
      {"run " + small + " --runs abc", "error: --runs: must be an integer, got 'abc'\n"},
      {"run " + small + " --seed -1", "error: --seed: must be an integer in 0..18446744073709551615, got -1\n"},
      {"run " + small + " --seed 18446744073709551616",
       "error: --seed: must be an integer in 0..18446744073709551615, got 18446744073709551616\n"},
      {"plan " + data("rooms.png") + " 1 x 2 3", "error: y0: must be a finite number, got 'x'\n"},
      {"run", "error: run: missing scenario (see mrtasim run --help)\n"},
      {"merge a b", "error: merge: --out is required (see mrtasim merge --help)\n"},
  };
  for (const auto& [args, expected] : cases) {
    const Output o = run(args);
    EXPECT_EQ(o.status, 2) << args;
    EXPECT_EQ(o.text, expected) << args;
  }
  // Whatever CLI11 says in other cases is still an `error:` line with exit 2.
  const Output missing_value = run("run " + small + " --out");
  EXPECT_EQ(missing_value.status, 2);
  EXPECT_EQ(missing_value.text.rfind("error: run: ", 0), 0u) << missing_value.text;
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("run --help").status, 0);
}

// The YAML `seed` and --seed take the same range, with the same words.
TEST(CliMessages, OneSeedRange) {
  const fs::path out = term_scratch("seed-max");
  const Output yaml = run("check " + data("small.yaml") + " --set seed=-1");
  EXPECT_EQ(yaml.status, 2);
  EXPECT_TRUE(contains(yaml.text, "seed must be an integer in 0..18446744073709551615, got -1")) << yaml.text;
  const Output max =
      run("run " + data("small.yaml") + " --runs 1 --quiet --seed 18446744073709551615 --out " + out.string());
  EXPECT_EQ(max.status, 0) << max.text;
  const Output yaml_max = run("check " + data("small.yaml") + " --set seed=18446744073709551615");
  EXPECT_EQ(yaml_max.status, 0) << yaml_max.text;
  fs::remove_all(out);
}

// A tab in a scenario's indentation is named as the cause, at its line and column.
TEST(CliMessages, TabIndentationNamed) {
  const fs::path dir = term_scratch("tab");
  fs::create_directories(dir);
  fs::copy_file(data("rooms.png"), dir / "rooms.png");
  std::ofstream(dir / "tab.yaml") << "name: tab\nmap: {image: rooms.png}\nagents: [[3.5, 3.5]]\nauction:\n"
                                     "  method: selective\n\tdepth: 3\n";
  const Output o = run("check " + (dir / "tab.yaml").string());
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.text.rfind("error: " + (dir / "tab.yaml").string() +
                             ":6:1: line 6 is indented with a tab: YAML indents with spaces only",
                         0),
            0u)
      << o.text;
  fs::remove_all(dir);
}

// plan names the body as the cause when only the radius separates the points.
TEST(CliMessages, PlanExplainsTheRadius) {
  // rooms.png: the wall at x = 16 has its only door at rows 22..30 (9 cells); radius 5 closes it.
  const Output narrow = run("plan " + data("rooms.png") + " 8.5 12.5 24.5 12.5 --radius 5");
  EXPECT_EQ(narrow.status, 3) << narrow.text;
  EXPECT_EQ(
      narrow.text,
      "unreachable\nnote: at radius 0 the goal is reachable: a passage narrower than --radius 5 closes the way\n");
  EXPECT_EQ(run("plan " + data("rooms.png") + " 8.5 12.5 24.5 12.5 --radius 4").status, 0);
  const Output close = run("plan " + data("rooms.png") + " 15.2 3.5 3.5 3.5 --radius 1");
  EXPECT_EQ(close.status, 2);
  EXPECT_TRUE(contains(close.text, "error: start: (15.2, 3.5) is too close to an obstacle for --radius 1"))
      << close.text;
}

}  // namespace
