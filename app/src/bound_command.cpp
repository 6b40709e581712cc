#include "mrta/app/bound_command.hpp"

#include "mrta/allocation/reference_search.hpp"
#include "mrta/app/commands.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/steady_clock.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/app/work_pool.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"
#include "mrta/io/text_format.hpp"
#include "mrta/planning/planners.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace mrta::app {

namespace {

namespace fs = std::filesystem;
using allocation::ReferenceStatus;

/// One run's answer, as bound.csv writes it.
struct BoundRow {
  std::uint64_t seed = 0;
  int tasks = 0;
  std::int64_t lower_bound = 0;    ///< steps
  std::int64_t best_makespan = 0;  ///< steps
  double seconds = 0.0;
  std::int64_t iterations = 0;
  ReferenceStatus status = ReferenceStatus::Budget;
};

const char* status_name(ReferenceStatus s) {
  switch (s) {
    case ReferenceStatus::Optimal:
      return "optimal";
    case ReferenceStatus::Budget:
      return "budget";
    case ReferenceStatus::Capped:
      return "capped";
  }
  return "budget";
}

// Where the scenario file sets tasks.arrival, for the message (0:0 when an override set it).
YAML::Mark arrival_mark(const std::string& path) {
  try {
    const YAML::Node arrival = YAML::LoadFile(path)["tasks"]["arrival"];
    if (arrival) return arrival.Mark();
  } catch (const YAML::Exception&) {}
  return YAML::Mark::null_mark();
}

void refuse_arrivals(const std::string& path, const ScenarioDef& def) {
  if (!def.tasks.arrival) return;
  const YAML::Mark m = arrival_mark(path);
  throw InputError(path, m.line + 1, m.column + 1,
                   "tasks.arrival: `bound` plans static missions (initial and explicit tasks only); this scenario's "
                   "tasks arrive over time");
}

void check_budget(const BoundArgs& a) {
  if (a.iterations < 0) throw InputError("--iterations", "must be >= 0, got " + std::to_string(a.iterations));
  if (!std::isfinite(a.seconds) || a.seconds < 0)
    throw InputError("--seconds", "must be a number >= 0 (0: no cap), got " + io::format_number(a.seconds));
}

// The run's agents and tasks exactly as the simulator lays them out for this seed.
allocation::PricedReference price_run(const ScenarioDef& def, const SharedMaps& maps, std::uint64_t seed) {
  SteadyClock unused(false);
  const auto sim = make_simulation(def, maps, seed, &unused, {}, interrupt_token());
  std::vector<allocation::ReferenceStart> starts;
  for (const sim::AgentMotion& a : sim->agents()) starts.push_back({a.start_cell(), a.start_offset()});
  std::vector<Cell> tasks;
  for (const sim::TaskRecord& t : sim->tasks().records()) tasks.push_back(t.info.cell);
  const auto planner = planning::make_travel_cost(planning::planners().default_name(), maps.inflated);
  return allocation::price_reference(starts, tasks, *planner, interrupt_token());
}

std::optional<BoundRow> bound_run(const ScenarioDef& def, const SharedMaps& maps, const BoundArgs& a, int run) {
  SteadyClock timing(!a.no_timing);
  SteadyClock cap_clock(true);
  BoundRow row;
  row.seed = run_seed(def.seed, static_cast<std::uint64_t>(run));
  try {
    const allocation::PricedReference priced = price_run(def, maps, row.seed);
    const allocation::SearchCap cap = [&] { return a.seconds > 0 && cap_clock.now_ms() >= a.seconds * 1000.0; };
    const allocation::ReferenceSearchResult r =
        allocation::solve_reference(priced.instance, {row.seed, a.iterations}, cap, interrupt_token());
    row.tasks = priced.instance.tasks();
    if (row.tasks > 0) {
      row.lower_bound = allocation::length_to_steps(r.lower_bound);
      row.best_makespan = allocation::length_to_steps(r.makespan);
    }
    row.iterations = r.iterations;
    row.status = r.status;
  } catch (const Interrupted&) {
    return std::nullopt;
  }
  row.seconds = timing.now_ms() / 1000.0;
  return row;
}

void write_bound_csv(const std::string& path, const std::vector<std::optional<BoundRow>>& rows) {
  io::AtomicFile file(path);
  file.stream() << "run,seed,lower_bound,best_makespan,seconds,tasks,iterations,status\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!rows[k]) continue;
    const BoundRow& r = *rows[k];
    file.stream() << io::csv_row({std::to_string(k), std::to_string(r.seed), std::to_string(r.lower_bound),
                                  std::to_string(r.best_makespan),
                                  io::format_number(std::round(r.seconds * 1000.0) / 1000.0), std::to_string(r.tasks),
                                  std::to_string(r.iterations), status_name(r.status)});
  }
  file.commit();
}

}  // namespace

int bound_command(const BoundArgs& a) {
  const int jobs = resolve_jobs(a.jobs);
  check_budget(a);
  io::Scenario s = io::load_scenario(a.scenario, a.sets, interrupt_token());
  refuse_arrivals(a.scenario, s.def);
  if (a.seed >= 0) s.def.seed = static_cast<std::uint64_t>(a.seed);
  const int runs = a.runs > 0 ? a.runs : s.def.runs;
  const std::string out = a.out.empty() ? (fs::path("out") / s.def.name).string() : a.out;
  io::make_dirs(out);
  const SharedMaps maps = share_maps(s, interrupt_token());
  std::vector<std::optional<BoundRow>> rows(static_cast<std::size_t>(runs));
  run_work_pool(
      rows.size(), jobs, interrupt_token(),
      [&](std::size_t k) {
        rows[k] = bound_run(s.def, maps, a, static_cast<int>(k));
        return rows[k].has_value();
      },
      [&](std::size_t, std::size_t finished) {
        if (!a.quiet && runs > 1) std::cerr << "bound " << finished << "/" << runs << " done\n";
      });
  write_bound_csv((fs::path(out) / "bound.csv").string(), rows);
  return interrupted() ? interrupt_exit_status() : kExitOk;
}

}  // namespace mrta::app
