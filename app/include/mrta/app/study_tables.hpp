#pragma once
// The tables of a study folder (docs/outputs.md): runs.csv, rounds.csv and tasks.csv with a
// leading `cell` column, read back for --resume and `mrtasim merge`.
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrta::app {

/// A finished run of a study: (cell name, run index).
using RunKey = std::pair<std::string, int>;

/// Whole contents of a file; throws mrta::InputError naming it when it cannot be read.
std::string read_text_file(const std::string& path);

/// Splits one CSV line (RFC 4180 quoting, no line break inside a field, no trailing newline).
std::vector<std::string> split_csv_line(std::string_view line);

/// A study table as found on disk. A last line without its newline (a torn append) is not a
/// row: it is counted in `torn` and left out.
struct StudyTable {
  std::string header;             ///< the first line with its newline; empty for a missing or empty file
  std::vector<std::string> rows;  ///< complete rows, each with its newline
  bool torn = false;
  std::size_t run_column = 0;  ///< index of the `run` field in the header
};

/// Reads a study table; throws mrta::InputError when it cannot be read or its header has no
/// `cell` first and `run` column.
StudyTable read_study_table(const std::string& path);

/// The (cell, run) of a row; throws mrta::InputError naming `path` for a malformed row.
RunKey row_key(const StudyTable& table, const std::string& row, const std::string& path);

/// The row prefixed with its cell: "cell," + row, the cell quoted if needed.
std::string with_cell(const std::string& cell, const std::string& row);
/// Every line of `rows` prefixed with the cell.
std::string with_cell_lines(const std::string& cell, const std::string& rows);

/// Shard outputs to combine into one folder.
struct MergeInput {
  std::vector<std::string> dirs;
  std::string out;
};

/// Writes OUT/runs.csv, OUT/rounds.csv, OUT/tasks.csv (when the folders have it) and
/// OUT/study.json from shard folders: rows of the same (cell, run) kept once, sorted by the
/// manifest's cell order then run; rounds and tasks rows kept only for runs present in
/// runs.csv, from the folder that gave the run. Returns the number of runs written. Throws
/// mrta::InputError when the folders' headers or cells differ.
std::size_t merge_study_dirs(const MergeInput& input);

}  // namespace mrta::app
