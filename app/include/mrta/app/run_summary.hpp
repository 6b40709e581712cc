#pragma once
// The summary printed after `mrtasim run` and `mrtasim study`: per group of runs (a method,
// a cell) the count, mean / sd / median of the scenario's metric and the mean computation
// per round, read back from the runs.csv just written so that resumed runs count too.
#include <cstddef>
#include <string>
#include <vector>

namespace mrta::app {

/// The figures of one group of runs.
struct SummaryRow {
  std::string name;                     ///< the group: a method, a cell
  std::size_t runs = 0;                 ///< rows in the group
  std::size_t aborted = 0;              ///< runs that ended at mission.max_steps
  bool makespan = true;                 ///< the metric: makespan when every run finished every task, else completions
  double mean = 0, sd = 0, median = 0;  ///< of the metric; sd is the sample standard deviation (0 for one run)
  double ms_per_round =
      0;  ///< mean of bid_ms + solve_ms over all the group's rounds (each run weighted by its rounds); 0 without rounds
};

/// Groups the rows of runs.csv text by column `group` (in order of first appearance).
/// Throws mrta::InputError naming `path` when a needed column is missing or a value is not
/// a number.
std::vector<SummaryRow> summarise_runs(const std::string& csv_text, const std::string& group, const std::string& path);

/// The rows as an aligned table with a header line; `timing` false prints "-" for ms/round.
std::string summary_table(const std::vector<SummaryRow>& rows, const std::string& group_title, bool timing);

}  // namespace mrta::app
