// Winner determination on real rounds: every round file (`mrtasim run --dump-rounds`) and
// every CATS auction (docs/outputs.md) in the given folders is solved by each solver, in one process and one run, so
// that solvers are compared on the same instances. Writes one CSV row per (round, solver) and prints a summary per
// (folder, solver): median, p95 and max time, optimal rounds, worst gap.
//
//   bench_rounds [--solvers exact,cbc] [--budget N] [--time-limit MS] [--gap G] [--repeat R] [--out FILE] DIR...
//
// `--gap` lets each solve stop once proved within that relative gap (`auction.solve_gap`).
// `--time-limit` adds the solvers' wall-clock cap (`auction.solve_time_ms`), which makes
// results depend on the machine: for measuring what a round reaches within a time, not for
// reference results.
//
// The time is the solve call alone (reading and converting the file are not counted), the
// best of R repeats, as the thread's CPU time (`cpu_ms`: what the summary uses, as steady as
// it gets on a shared machine) and as wall time (`ms`). docs/performance.md explains the
// workloads and how to compare.
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/app/round_program.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"
#include "mrta/io/cats_reader.hpp"
#include "mrta/io/round_reader.hpp"
#include "mrta/io/text_format.hpp"

#include <time.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace fs = std::filesystem;
using mrta::allocation::SolveResult;

struct Options {
  std::vector<std::string> solvers{"exact", "cbc"};
  std::int64_t budget = mrta::kDefaultSolveBudget;
  double time_limit_ms = 0.0;  // none
  double gap = 0.0;            // prove the optimum
  int repeat = 1;
  std::string out;
  std::vector<std::string> dirs;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// The value of option `name`, the whole text a number of type T, else an error naming the option.
template <class T>
T number(const std::string& name, const std::string& text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || text.empty())
    throw std::invalid_argument(name + ": expected a number, got '" + text + "'");
  return v;
}

constexpr const char* kUsage =
    "usage: bench_rounds [--solvers exact,cbc] [--budget N] [--time-limit MS] [--gap G] [--repeat R] [--out FILE] "
    "DIR...\n";

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--solvers") {
      o.solvers = split(next());
      if (o.solvers.empty() || std::find(o.solvers.begin(), o.solvers.end(), "") != o.solvers.end())
        throw std::invalid_argument("--solvers: expected names separated by commas, got an empty one");
    } else if (a == "--budget") {
      o.budget = number<std::int64_t>(a, next());
      if (o.budget < 0) throw std::invalid_argument("--budget: must be >= 0, got " + std::to_string(o.budget));
    } else if (a == "--time-limit") {
      o.time_limit_ms = number<double>(a, next());
      if (!(o.time_limit_ms >= 0.0 && std::isfinite(o.time_limit_ms)))
        throw std::invalid_argument("--time-limit: must be a finite number >= 0");
    } else if (a == "--gap") {
      o.gap = number<double>(a, next());
      if (!(o.gap >= 0.0 && o.gap <= 1.0)) throw std::invalid_argument("--gap: must be a number in [0, 1]");
    } else if (a == "--repeat") {
      o.repeat = number<int>(a, next());
      if (o.repeat < 1) throw std::invalid_argument("--repeat: must be >= 1");
    } else if (a == "--out") {
      o.out = next();
    } else if (a.size() > 1 && a[0] == '-') {
      throw std::invalid_argument("unknown option '" + a + "'\n" + kUsage);
    } else {
      o.dirs.push_back(a);
    }
  }
  if (o.dirs.empty()) throw std::invalid_argument(std::string("no round folder given\n") + kUsage);
  return o;
}

// The round files (round-T.json) of a folder and its run-K subfolders, by run and time; the
// run's other JSON files (run.json, the manifest) are not rounds.
bool is_round_file(const fs::path& p) {
  const std::string stem = p.stem().string();
  return p.extension() == ".json" && stem.size() > 6 && stem.compare(0, 6, "round-") == 0 &&
         stem.find_first_not_of("0123456789", 6) == std::string::npos;
}

// A combinatorial auction in the CATS format (*.txt, *.cats; docs/outputs.md), so that a CATS
// suite is benchmarked the same way.
bool is_cats_file(const fs::path& p) {
  if (p.extension() != ".txt" && p.extension() != ".cats") return false;
  std::ifstream in(p, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return mrta::io::looks_like_cats(head);
}

std::vector<fs::path> round_files(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && (is_round_file(e.path()) || is_cats_file(e.path()))) out.push_back(e.path());
  // Rounds by run and time, auctions by name.
  auto key = [](const fs::path& p) {
    const std::string stem = p.stem().string();
    const long long t = is_round_file(p) ? std::stoll(stem.substr(stem.find('-') + 1)) : -1;
    return std::make_tuple(p.parent_path().string(), t, p.filename().string());
  };
  std::sort(out.begin(), out.end(), [&](const fs::path& a, const fs::path& b) { return key(a) < key(b); });
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(k, v.size() - 1)];
}

struct Row {
  double ms = 0.0;
  double cpu_ms = 0.0;
  SolveResult result;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

Row timed_solve(const std::string& solver, const mrta::allocation::SolverDef& def, int repeat,
                const mrta::allocation::WdpProblem& problem) {
  Row best;
  best.cpu_ms = 1e300;
  for (int r = 0; r < repeat; ++r) {
    auto s = mrta::allocation::make_solver(solver, def);
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    SolveResult result = s->solve(problem);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = thread_cpu_ms() - c0;
    if (cpu < best.cpu_ms) best = Row{ms, cpu, std::move(result)};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    // The table goes to a temporary beside --out, renamed over it once complete: an error or an
    // interrupt leaves the old file (or none), never half a table.
    std::optional<mrta::io::AtomicFile> file;
    if (!o.out.empty()) file.emplace(o.out);
    std::ostream& csv = file ? file->stream() : std::cout;
    csv << "workload,round,agents,tasks,bids,columns,solver,budget,ms,cpu_ms,objective,bound,gap,status,work\n";
    std::cout << "workload,solver,rounds,median_ms,p95_ms,max_ms,optimal,max_gap,over_1pct\n";
    for (const std::string& dir : o.dirs) {
      fs::path folder = fs::path(dir).lexically_normal();
      if (folder.filename().empty()) folder = folder.parent_path();  // "DIR/"
      const std::string workload = folder.filename().string();
      std::vector<std::vector<double>> times(o.solvers.size());
      std::vector<int> optimal(o.solvers.size(), 0), over(o.solvers.size(), 0);
      std::vector<double> worst(o.solvers.size(), 0.0);
      for (const fs::path& path : round_files(dir)) {
        const mrta::io::RoundFile round = mrta::io::read_round(path.string());
        const mrta::app::RoundProgram program = mrta::app::round_program(round);
        for (std::size_t s = 0; s < o.solvers.size(); ++s) {
          const Row row = timed_solve(o.solvers[s],
                                      {.budget = o.budget, .time_limit_ms = o.time_limit_ms, .gap = o.gap, .stop = {}},
                                      o.repeat, program.problem);
          const double gap = mrta::allocation::relative_gap(row.result);
          times[s].push_back(row.cpu_ms);
          optimal[s] += row.result.status == mrta::SolveStatus::Optimal ? 1 : 0;
          over[s] += gap > 0.01 ? 1 : 0;
          worst[s] = std::max(worst[s], gap);
          csv << workload << "," << path.parent_path().filename().string() << "/" << path.stem().string() << ","
              << round.agents.size() << "," << round.tasks.size() << "," << round.bids.size() << ","
              << program.problem.columns.size() << "," << o.solvers[s] << "," << o.budget << ","
              << mrta::io::format_number(row.ms) << "," << mrta::io::format_number(row.cpu_ms) << ","
              << mrta::io::format_number(row.result.objective) << "," << mrta::io::format_number(row.result.bound)
              << "," << mrta::io::format_number(gap) << "," << mrta::to_string(row.result.status) << ","
              << row.result.nodes << "\n";
        }
      }
      for (std::size_t s = 0; s < o.solvers.size(); ++s) {
        std::cout << workload << "," << o.solvers[s] << "," << times[s].size() << ","
                  << mrta::io::format_number(quantile(times[s], 0.5)) << ","
                  << mrta::io::format_number(quantile(times[s], 0.95)) << ","
                  << mrta::io::format_number(quantile(times[s], 1.0)) << "," << optimal[s] << ","
                  << mrta::io::format_number(worst[s]) << "," << over[s] << "\n";
      }
    }
    if (file) file->commit();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
