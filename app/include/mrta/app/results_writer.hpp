#pragma once
// Output tables of `mrtasim run` (docs/outputs.md): runs.csv, rounds.csv and round dumps.
#include "mrta/core/scenario_def.hpp"
#include "mrta/sim/simulation.hpp"

#include <string>

namespace mrta::app {

/// The columns `mrtasim run` adds to runs.csv after the fixed ones, each group only where the
/// scenario uses it, so that the tables of every other scenario keep their shape.
struct RunsExtras {
  bool limits = false;      ///< tasks_missed, agents_budget_stopped: deadlines or budgets
  bool budgets = false;     ///< agents_budget_blocked, budget_left: budgets (after the limits columns)
  bool map_events = false;  ///< map_events, agents_pushed, path_replans, tasks_cut_off
};
/// Which extra column groups the scenario's runs.csv carries.
RunsExtras runs_extras(const ScenarioDef& def);
/// The header line of runs.csv (ends in a newline).
std::string runs_csv_header(RunsExtras extras = {});
/// One runs.csv row for run `run` of a scenario (with `extras`, as runs_csv_header).
std::string runs_csv_row(const ScenarioDef& def, int run, const sim::RunResult& r, bool timing, RunsExtras extras = {});

/// The header line of tasks.csv.
std::string tasks_csv_header();
/// The tasks.csv rows of run `run`: one per task of its pool, in id order.
std::string tasks_csv_rows(int run, const sim::TaskPool& pool);

/// The header line of rounds.csv.
std::string rounds_csv_header();
/// The rounds.csv rows (one per agent) of one auction round.
std::string rounds_csv_rows(int run, const sim::RoundRecord& round, bool timing);

/// The simulator's full view of one round as JSON (docs/outputs.md gives the shape).
std::string round_json(const ScenarioDef& def, const sim::RoundRecord& round);

/// The stem of the scenario's map image ("map_a" for ../maps/map_a.png).
std::string map_stem(const ScenarioDef& def);

}  // namespace mrta::app
