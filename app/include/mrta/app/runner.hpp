#pragma once
// Runs the runs of a scenario on a pool of threads and writes runs.csv, rounds.csv, round
// dumps, snapshots and the video.
#include "mrta/app/run_progress.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "mrta/sim/simulation.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mrta::app {

/// What `mrtasim run` and `mrtasim render` ask for.
struct RunRequest {
  int runs = 1;                                 ///< runs first_run .. first_run+runs-1
  int first_run = 0;                            ///< index of the first run (seed derivation)
  std::string out;                              ///< output folder
  int jobs = 1;                                 ///< cores: runs at once times bidding threads (split_cores)
  int threads = 0;                              ///< bidding threads per run; 0: from jobs (split_cores)
  bool dump_rounds = false;                     ///< write rounds/run-K/round-T.json
  bool quiet = false;                           ///< no progress on stderr
  ProgressStyle progress = ProgressStyle::Off;  ///< how progress is shown when not quiet
  bool timing = true;                           ///< false: timing columns read 0 (byte-identical outputs)
  bool snapshots = true;                        ///< write the scenario's render.snapshots
  bool final_snapshot = false;                  ///< also write the frame of the run's last step
  std::string snapshots_dir;                    ///< run K's snapshots go to SNAPSHOTS_DIR/run-K; empty: OUT/snapshots
  bool video = false;                           ///< write the video of the first run
  std::string video_path;                       ///< where the video goes
  bool tables = true;                           ///< write runs.csv, rounds.csv and tasks.csv
};

/// The folder of run `run`'s snapshots.
std::string snapshot_dir(const RunRequest& request, int run);

/// One finished run: its result, its rounds.csv and its tasks.csv rows.
struct RunOutput {
  sim::RunResult result;
  std::string rounds;  ///< rounds.csv rows, no header
  std::string tasks;   ///< tasks.csv rows, no header
};

/// Called with the status of a run as it goes (after each event, and before the video's
/// final flush with the activity "encoding video").
using StatusObserver = std::function<void(const RunStatus&)>;

/// Throws mrta::InputError (at render.scale) when the request draws frames (snapshots or a
/// video) that the renderer cannot draw for the scenario's map at its render.scale.
void check_drawable(const io::Scenario& scenario, const RunRequest& request);

/// Runs run number `run` of a scenario (seed run_seed(seed, run)) with the request's
/// rendering and dump options; nullopt when SIGINT/SIGTERM stopped it before the end.
std::optional<RunOutput> run_one(const io::Scenario& scenario, const SharedMaps& maps, const RunRequest& request,
                                 int run, const StatusObserver& observe = {});

/// Runs kept from an earlier session (`run --resume`): runs.csv and rounds.csv rows by run.
struct KeptRuns {
  std::map<int, std::string> runs;    ///< one runs.csv row each
  std::map<int, std::string> rounds;  ///< the rounds.csv rows of each
  std::map<int, std::string> tasks;   ///< the tasks.csv rows of each
};

/// What run_scenario did.
struct RunReport {
  int status = 0;    ///< the process exit status
  int finished = 0;  ///< runs finished in this session
  bool video_written = false;
  std::vector<std::optional<RunOutput>> outputs;  ///< by run - first_run; empty for kept or unfinished runs
};

/// Runs the request's runs that `kept` lacks; status 130/143 when interrupted, after writing
/// the tables of the runs that finished (kept ones included, in run order). Throws
/// mrta::InputError for an output folder that cannot be written.
RunReport run_scenario(const io::Scenario& scenario, const RunRequest& request, const KeptRuns& kept = {});

}  // namespace mrta::app
