#pragma once
// The subcommands of mrtasim; each returns the process exit status.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrta::app {

/// Exit statuses shared by every command.
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,      ///< an internal failure (a bug or a broken library)
  kExitBadInput = 2,     ///< bad input: the message names the file and place
  kExitUnreachable = 3,  ///< `plan`: no path exists
};

/// --jobs as threads (0: all cores); throws mrta::InputError naming --jobs outside 0..1024.
int resolve_jobs(int jobs);

/// `mrtasim plan MAP X0 Y0 X1 Y1`: exact path cost between two points.
struct PlanArgs {
  std::string map;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double radius = 0.4;
  std::string planner;  ///< a registered planner; empty: the registry's default
};
int plan_command(const PlanArgs& args);

/// `mrtasim check SCENARIO`: validate and summarise.
struct CheckArgs {
  std::string scenario;
  std::vector<std::string> sets;
};
int check_command(const CheckArgs& args);

/// `mrtasim run SCENARIO`: many runs, results tables.
struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  int runs = -1;                      ///< -1: the scenario's `runs`
  std::optional<std::uint64_t> seed;  ///< absent: the scenario's `seed`
  std::string out;                    ///< empty: out/<name>
  int jobs = 0;                       ///< 0: all cores
  int threads = 0;                    ///< bidding threads per run; 0: from jobs (split_cores)
  bool dump_rounds = false;
  bool force = false;    ///< clear the earlier results of `out` first
  bool resume = false;   ///< keep the runs already in out/runs.csv, run the missing ones
  bool summary = false;  ///< the summary on stdout (else stderr)
  bool quiet = false;    ///< no progress, no summary
  bool no_timing = false;
  bool no_render = false;
};
int run_command(const RunArgs& args);

/// `mrtasim render SCENARIO --at T,...`: snapshots and video of a single run.
struct RenderArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::vector<std::string> at;  ///< comma-separated steps or `end`, as given
  int run = 0;
  std::string out;  ///< empty: out/<name>/render
  bool video = false;
  bool force = false;  ///< clear the earlier images and video of `out` first
  bool quiet = false;
};
int render_command(const RenderArgs& args);

/// `mrtasim maps [MAP...]`: the maps as figure images.
struct MapsArgs {
  std::vector<std::string> maps;
  std::string out = "out/figures/maps";
  int scale = 2;
};
int maps_command(const MapsArgs& args);

}  // namespace mrta::app
