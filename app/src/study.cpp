#include "mrta/app/study.hpp"

#include "mrta/app/commands.hpp"
#include "mrta/app/core_split.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/results_writer.hpp"
#include "mrta/app/run_summary.hpp"
#include "mrta/app/runner.hpp"
#include "mrta/app/study_manifest.hpp"
#include "mrta/app/study_progress.hpp"
#include "mrta/app/study_tables.hpp"
#include "mrta/app/work_pool.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <set>

namespace mrta::app {

namespace {

namespace fs = std::filesystem;

int parse_int(std::string_view text) {
  int v = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty() ? v : -1;
}

// Every cell's scenario is loaded before the first run, so a bad cell fails the study at once.
std::vector<LoadedCell> load_cells(const StudyDef& study) {
  std::vector<LoadedCell> cells;
  cells.reserve(study.cells.size());
  for (const StudyCell& c : study.cells) {
    try {
      io::Scenario s = io::load_scenario(c.scenario, c.sets, interrupt_token());
      const int runs = c.runs > 0 ? c.runs : s.def.runs;
      cells.push_back({&c, std::move(s), runs});
    } catch (const InputError& e) {
      throw InputError(study.source, c.line, c.col, "cell " + c.name + ": " + e.what());
    }
  }
  return cells;
}

// Keeps the rows of `path` (a table a run appends to before its runs.csv row) whose run is in
// `done`, and rewrites the file when a row had to go, a line was torn or the file was missing
// or empty (a folder from before the table existed gets its header; its kept runs have no rows).
void keep_finished_rows(const std::string& path, const std::string& header, const std::string& name,
                        const std::set<RunKey>& done) {
  const StudyTable table = read_study_table(path);
  if (!table.header.empty() && table.header != header)
    throw InputError(path, 1, 1, "its header is not this version's " + name + " header: use another --out");
  std::string kept = header;
  bool dropped = table.torn || table.header.empty();
  for (const std::string& row : table.rows) {
    if (done.count(row_key(table, row, path)))
      kept += row;
    else
      dropped = true;
  }
  if (dropped) io::write_file_atomic(path, kept);
}

// runs.csv is the record of what finished: a run's rounds and tasks rows are appended before
// its runs row, so after a kill the rounds and tasks rows of a run missing from runs.csv are
// the only possible leftover, and they are dropped here.
std::set<RunKey> recover(const std::string& out, const std::vector<LoadedCell>& cells) {
  const std::string runs_path = (fs::path(out) / "runs.csv").string();
  const StudyTable runs = read_study_table(runs_path);
  if (runs.header != "cell," + runs_csv_header())
    throw InputError(runs_path, 1, 1, "its header is not this version's runs.csv header: use another --out");
  std::set<std::string> names;
  for (const LoadedCell& c : cells) names.insert(c.cell->name);
  std::set<RunKey> done;
  for (const std::string& row : runs.rows) {
    RunKey key = row_key(runs, row, runs_path);
    if (!names.count(key.first))
      throw InputError(runs_path, "has cell " + key.first + ", which the study does not define: use another --out");
    done.insert(std::move(key));
  }
  if (runs.torn) {
    std::string text = runs.header;
    for (const std::string& row : runs.rows) text += row;
    io::write_file_atomic(runs_path, text);
  }
  keep_finished_rows((fs::path(out) / "rounds.csv").string(), "cell," + rounds_csv_header(), "rounds.csv", done);
  keep_finished_rows((fs::path(out) / "tasks.csv").string(), "cell," + tasks_csv_header(), "tasks.csv", done);
  return done;
}

std::set<RunKey> open_output(const std::string& out, const StudyDef& study, const std::vector<LoadedCell>& cells,
                             const StudyArgs& a) {
  io::make_dirs(out);
  const std::string runs_path = (fs::path(out) / "runs.csv").string();
  std::error_code ec;
  const bool started = fs::exists(runs_path, ec) && fs::file_size(runs_path, ec) > 0;
  if (started && !a.resume)
    throw InputError(runs_path, "already exists: use --resume to continue this study, or --out for a new folder");
  std::set<RunKey> done;
  if (started) {
    done = recover(out, cells);
  } else {
    io::write_file_atomic((fs::path(out) / "rounds.csv").string(), "cell," + rounds_csv_header());
    io::write_file_atomic((fs::path(out) / "tasks.csv").string(), "cell," + tasks_csv_header());
    io::write_file_atomic(runs_path, "cell," + runs_csv_header());
  }
  io::write_file_atomic((fs::path(out) / "study.json").string(), manifest_json(study, cells, !a.no_timing));
  return done;
}

struct Job {
  std::size_t cell = 0;
  int run = 0;
};

// What the workers share, read-only.
struct Workload {
  const std::vector<LoadedCell>* cells = nullptr;
  std::vector<SharedMaps> maps;
  std::vector<RunRequest> requests;
  std::vector<Job> jobs;
  std::string runs_path;
  std::string rounds_path;
  std::string tasks_path;
  std::size_t total = 0;  // (cell, run) pairs of the whole study
};

RunRequest cell_request(const std::string& out, const LoadedCell& c, const StudyArgs& a) {
  RunRequest r;
  r.runs = c.runs;
  r.out = (fs::path(out) / cell_folder(*c.cell)).string();
  r.quiet = true;
  r.timing = !a.no_timing;
  r.snapshots = !a.no_render;
  r.video = !a.no_render && c.scenario.def.render.video;
  r.video_path = (fs::path(r.out) / (c.scenario.def.name + ".mp4")).string();
  r.tables = false;
  return r;
}

// The work list: every (cell, run) in cell order then run order, numbered from 0; the shard
// keeps the numbers i with i % count == index, minus the pairs already done.
Workload make_workload(const std::string& out, const std::vector<LoadedCell>& cells, const StudyArgs& a,
                       const Shard& shard, const std::set<RunKey>& done) {
  Workload w;
  w.cells = &cells;
  w.runs_path = (fs::path(out) / "runs.csv").string();
  w.rounds_path = (fs::path(out) / "rounds.csv").string();
  w.tasks_path = (fs::path(out) / "tasks.csv").string();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    w.requests.push_back(cell_request(out, cells[c], a));
    check_drawable(cells[c].scenario, w.requests.back());
    w.maps.push_back(share_maps(cells[c].scenario, interrupt_token()));
    for (int run = 0; run < cells[c].runs; ++run, ++w.total) {
      if (static_cast<int>(w.total % static_cast<std::size_t>(shard.count)) != shard.index) continue;
      if (!done.count({cells[c].cell->name, run})) w.jobs.push_back({c, run});
    }
  }
  return w;
}

// One run, appended in three single writes: its rounds rows, its tasks rows, then its runs row.
bool run_job(const Workload& w, const Job& job) {
  const LoadedCell& c = (*w.cells)[job.cell];
  const RunRequest& req = w.requests[job.cell];
  const std::optional<RunOutput> out = run_one(c.scenario, w.maps[job.cell], req, job.run);
  if (!out) return false;
  if (!out->rounds.empty()) io::append_line(w.rounds_path, with_cell_lines(c.cell->name, out->rounds));
  if (!out->tasks.empty()) io::append_line(w.tasks_path, with_cell_lines(c.cell->name, out->tasks));
  io::append_line(w.runs_path, with_cell(c.cell->name, runs_csv_row(c.scenario.def, job.run, out->result, req.timing)));
  return true;
}

// Progress is shown as runs finish; an unfinished bar line is ended before an error is shown.
std::size_t run_pool(const Workload& w, int jobs, Progress& progress) {
  std::size_t finished = 0;
  progress.update(0);  // the bar shows from the start
  try {
    finished = run_work_pool(
        w.jobs.size(), jobs, interrupt_token(), [&](std::size_t i) { return run_job(w, w.jobs[i]); },
        [&](std::size_t, std::size_t count) {
          finished = count;
          progress.update(count);
        });
  } catch (...) {
    progress.finish(finished);
    throw;
  }
  progress.finish(finished);
  return finished;
}

// One line per cell, over every run now in runs.csv (earlier sessions' included).
// In one write: stderr is unbuffered, and a shared log would get it interleaved otherwise.
void print_summary(std::ostream& os, const Workload& w, bool timing) {
  const std::vector<SummaryRow> rows = summarise_runs(read_text_file(w.runs_path), "cell", w.runs_path);
  os << ("summary (" + w.runs_path + "):\n" + summary_table(rows, "cell", timing)) << std::flush;
}

void list_cells(const std::vector<LoadedCell>& cells) {
  for (const LoadedCell& c : cells) {
    std::cout << c.cell->name << "\t" << c.runs << " runs\t" << c.cell->scenario;
    for (const std::string& s : c.cell->sets) std::cout << " --set " << s;
    std::cout << "\n";
  }
}

}  // namespace

Shard parse_shard(const std::string& text) {
  if (text.empty()) return {};
  const std::size_t slash = text.find('/');
  const int index = slash == std::string::npos ? -1 : parse_int(std::string_view(text).substr(0, slash));
  const int count = slash == std::string::npos ? -1 : parse_int(std::string_view(text).substr(slash + 1));
  if (index < 0 || count < 1 || index >= count)
    throw InputError("--shard", "must be I/N with 0 <= I < N (0-based), e.g. 3/10, got '" + text + "'");
  return {index, count};
}

int study_command(const StudyArgs& a) {
  const StudyDef study = load_study(a.file, interrupt_token());
  const Shard shard = parse_shard(a.shard);
  const std::vector<LoadedCell> cells = load_cells(study);
  if (a.list) {
    list_cells(cells);
    return kExitOk;
  }
  const std::string out = a.out.empty() ? (fs::path("out") / study.name).string() : a.out;
  const int jobs = resolve_jobs(a.jobs);
  const int bidding = resolve_threads(a.threads);
  const std::set<RunKey> done = open_output(out, study, cells, a);
  Workload w = make_workload(out, cells, a, shard, done);
  const CoreSplit split = split_cores(jobs, bidding, w.jobs.size());
  for (RunRequest& r : w.requests) r.threads = split.threads;
  const int threads = pool_workers(split.runs, w.jobs.size());
  if (!a.quiet)
    std::cerr << "study " << study.name << ": " << cells.size() << " cells, " << w.total << " runs, "
              << (shard.count > 1 ? "shard " + a.shard + ", " : "") << done.size() << " already done, " << w.jobs.size()
              << " to run on " << threads << " threads (" << split.threads << " bidding per run) into " << out << "\n";
  Progress progress(w.jobs.size(), progress_style_for_stderr(a.quiet), std::cerr);
  const std::size_t finished = run_pool(w, split.runs, progress);
  if (interrupted()) {
    if (!a.quiet) std::cerr << "interrupted: " << finished << " runs finished and kept; continue with --resume\n";
    return interrupt_exit_status();
  }
  if (!a.quiet) print_summary(a.summary ? std::cout : std::cerr, w, !a.no_timing);
  return kExitOk;
}

int merge_command(const MergeArgs& a) {
  const std::size_t runs = merge_study_dirs({a.dirs, a.out});
  if (!a.quiet) std::cerr << "merged " << runs << " runs from " << a.dirs.size() << " folders into " << a.out << "\n";
  return kExitOk;
}

}  // namespace mrta::app
