#include "mrta/app/study_tables.hpp"

#include "mrta/app/study_manifest.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"
#include "mrta/io/text_format.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrta::app {

namespace {

namespace fs = std::filesystem;

std::string chomp(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return std::string(line);
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

StudyTable read_study_table(const std::string& path) {
  StudyTable t;
  std::error_code ec;
  if (!fs::exists(path, ec)) return t;
  const std::string text = read_text_file(path);
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {  // no newline: the tail of an append that never finished
      t.torn = true;
      break;
    }
    std::string line = text.substr(pos, end + 1 - pos);
    pos = end + 1;
    if (t.header.empty())
      t.header = std::move(line);
    else
      t.rows.push_back(std::move(line));
  }
  if (t.header.empty()) return t;
  const std::vector<std::string> names = split_csv_line(chomp(t.header));
  const auto run = std::find(names.begin(), names.end(), "run");
  if (names.front() != "cell" || run == names.end())
    throw InputError(path, 1, 1, "not a study table: the header must start with `cell` and have a `run` column");
  t.run_column = static_cast<std::size_t>(run - names.begin());
  return t;
}

RunKey row_key(const StudyTable& table, const std::string& row, const std::string& path) {
  const std::vector<std::string> fields = split_csv_line(chomp(row));
  int run = -1;
  if (fields.size() > table.run_column) {
    const std::string& f = fields[table.run_column];
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), run);
    if (ec != std::errc() || end != f.data() + f.size()) run = -1;
  }
  if (run < 0 || fields.front().empty()) throw InputError(path, "malformed row (no cell or run): " + chomp(row));
  return {fields.front(), run};
}

std::string with_cell(const std::string& cell, const std::string& row) { return io::csv_field(cell) + "," + row; }

std::string with_cell_lines(const std::string& cell, const std::string& rows) {
  const std::string prefix = io::csv_field(cell) + ",";
  std::string out;
  out.reserve(rows.size() + rows.size() / 16);
  std::size_t pos = 0;
  while (pos < rows.size()) {
    const std::size_t end = std::min(rows.find('\n', pos), rows.size() - 1);
    out += prefix;
    out.append(rows, pos, end + 1 - pos);
    pos = end + 1;
  }
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

namespace {

// One shard folder read for merging. tasks.csv may be missing (a folder from before studies
// wrote it): then every folder must lack it, and the merge writes none.
struct ShardFolder {
  std::string dir;
  StudyTable runs;
  StudyTable rounds;
  StudyTable tasks;
  std::vector<std::string> cells;
};

ShardFolder read_shard(const std::string& dir) {
  ShardFolder s{dir, read_study_table((fs::path(dir) / "runs.csv").string()),
                read_study_table((fs::path(dir) / "rounds.csv").string()),
                read_study_table((fs::path(dir) / "tasks.csv").string()), read_manifest_cells(dir)};
  if (s.runs.header.empty())
    throw InputError((fs::path(dir) / "runs.csv").string(), "missing or empty: not a study folder");
  if (s.rounds.header.empty())
    throw InputError((fs::path(dir) / "rounds.csv").string(), "missing or empty: not a study folder");
  return s;
}

void check_same(const ShardFolder& first, const ShardFolder& s) {
  if (s.runs.header != first.runs.header)
    throw InputError((fs::path(s.dir) / "runs.csv").string(), "header differs from " + first.dir + "'s");
  if (s.rounds.header != first.rounds.header)
    throw InputError((fs::path(s.dir) / "rounds.csv").string(), "header differs from " + first.dir + "'s");
  if (s.tasks.header != first.tasks.header)
    throw InputError((fs::path(s.dir) / "tasks.csv").string(),
                     s.tasks.header.empty() || first.tasks.header.empty()
                         ? "exists in one of " + first.dir + " and " + s.dir + " only: not shards of one version"
                         : "header differs from " + first.dir + "'s");
  if (s.cells != first.cells)
    throw InputError((fs::path(s.dir) / "study.json").string(),
                     "lists other cells than " + first.dir + ": not shards of one study");
}

// Sort position of a key: the cell's index in the manifest, then the run.
using Position = std::pair<std::size_t, int>;
Position order_of(const std::vector<std::string>& cells, const RunKey& key, const std::string& dir) {
  const auto it = std::find(cells.begin(), cells.end(), key.first);
  if (it == cells.end())
    throw InputError((fs::path(dir) / "runs.csv").string(), "cell " + key.first + " is not in study.json");
  return {static_cast<std::size_t>(it - cells.begin()), key.second};
}

// The runs rows and their rounds and tasks rows, keyed by sort position; first folder wins on
// duplicates.
struct Merged {
  std::map<Position, std::string> runs;
  std::map<Position, std::string> rounds;
  std::map<Position, std::string> tasks;
};

// The rows of a per-run table (rounds.csv, tasks.csv) of the runs this folder contributed,
// in their order.
void add_run_rows(const ShardFolder& s, const StudyTable& table, const std::string& name,
                  const std::set<Position>& taken, std::map<Position, std::string>& into) {
  const std::string path = (fs::path(s.dir) / name).string();
  for (const std::string& row : table.rows) {
    const Position at = order_of(s.cells, row_key(table, row, path), s.dir);
    if (taken.count(at)) into[at] += row;
  }
}

void add_shard(const ShardFolder& s, Merged& m) {
  const std::string runs_path = (fs::path(s.dir) / "runs.csv").string();
  std::set<Position> taken;
  for (const std::string& row : s.runs.rows) {
    const Position at = order_of(s.cells, row_key(s.runs, row, runs_path), s.dir);
    if (m.runs.emplace(at, row).second) taken.insert(at);
  }
  add_run_rows(s, s.rounds, "rounds.csv", taken, m.rounds);
  add_run_rows(s, s.tasks, "tasks.csv", taken, m.tasks);
}

// Writes a merged table atomically: the header, then the rows by position.
void write_merged(const std::string& path, const std::string& header, const std::map<Position, std::string>& rows) {
  io::AtomicFile file(path);
  file.stream() << header;
  for (const auto& [at, text] : rows) file.stream() << text;
  file.commit();
}

void copy_cell_files(const std::string& dir, const std::string& out) {
  const fs::path from = fs::path(dir) / "cells";
  std::error_code ec;
  if (!fs::is_directory(from, ec) || fs::equivalent(dir, out, ec)) return;
  fs::copy(from, fs::path(out) / "cells", fs::copy_options::recursive | fs::copy_options::skip_existing, ec);
  if (ec) throw InputError(from.string(), "cannot copy to " + out + ": " + ec.message());
}

}  // namespace

std::size_t merge_study_dirs(const MergeInput& input) {
  if (input.dirs.empty()) throw InputError("merge", "give at least one study folder");
  std::vector<ShardFolder> shards;
  for (const std::string& dir : input.dirs) {
    shards.push_back(read_shard(dir));
    check_same(shards.front(), shards.back());
  }
  Merged m;
  for (const ShardFolder& s : shards) add_shard(s, m);
  io::make_dirs(input.out);
  for (const std::string& dir : input.dirs) copy_cell_files(dir, input.out);
  const std::string manifest = read_manifest_text(input.dirs.front());
  const ShardFolder& first = shards.front();
  write_merged((fs::path(input.out) / "runs.csv").string(), first.runs.header, m.runs);
  write_merged((fs::path(input.out) / "rounds.csv").string(), first.rounds.header, m.rounds);
  if (!first.tasks.header.empty())
    write_merged((fs::path(input.out) / "tasks.csv").string(), first.tasks.header, m.tasks);
  io::write_file_atomic((fs::path(input.out) / "study.json").string(), manifest);
  return m.runs.size();
}

}  // namespace mrta::app
