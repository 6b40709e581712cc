#include "mrta/app/runner.hpp"

#include "mrta/app/core_split.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/peak_memory.hpp"
#include "mrta/app/progress_heartbeat.hpp"
#include "mrta/app/results_writer.hpp"
#include "mrta/app/run_manifest.hpp"
#include "mrta/app/wiring.hpp"
#include "mrta/app/work_pool.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"
#include "mrta/render/frame_sinks.hpp"
#include "mrta/render/renderer.hpp"

#include <filesystem>
#include <iostream>

namespace mrta::app {

namespace {

namespace fs = std::filesystem;

// Frame sinks of one run; created only when something is rendered, so a run without
// rendering never creates a GL context.
struct RunSinks {
  std::unique_ptr<render::SnapshotSink> snapshots;
  std::unique_ptr<render::VideoSink> video;
};

render::RenderStyle render_style(const RenderDef& r) {
  render::RenderStyle style;
  style.scale = r.scale;
  style.step_counter = r.step_counter;
  style.legend = r.legend;
  return style;
}

RunSinks attach_sinks(sim::Simulation& sim, const ScenarioDef& def, const GridMap& map, const RunRequest& req,
                      int run) {
  RunSinks sinks;
  const render::RenderStyle style = render_style(def.render);
  if (req.snapshots && (!def.render.snapshots.empty() || req.final_snapshot)) {
    const std::string dir = snapshot_dir(req, run);
    io::make_dirs(dir);
    sinks.snapshots = std::make_unique<render::SnapshotSink>(dir, map.width(), map.height(), style);
    if (!def.render.snapshots.empty()) sim.attach({sinks.snapshots.get(), def.render.snapshots, 0});
  }
  if (req.video && run == req.first_run) {
    io::make_dirs(fs::path(req.video_path).parent_path().string());
    sinks.video = std::make_unique<render::VideoSink>(req.video_path, map.width(), map.height(), style, def.render.fps,
                                                      interrupt_token());
    sim.attach({sinks.video.get(), {}, def.render.every});
  }
  return sinks;
}

// The largest render.scale whose frame the renderer can draw for this map (0: none).
int largest_drawable_scale(const GridMap& map, render::RenderStyle style) {
  for (; style.scale > 0; --style.scale)
    if (render::frame_size_problem(map.width(), map.height(), style).empty()) return style.scale;
  return 0;
}

RunStatus status_of(const sim::Simulation& sim, const ScenarioDef& def) {
  RunStatus s;
  s.step = sim.time();
  s.last_step = def.mission.max_steps;
  s.tasks_done = sim.tasks().completed_count();
  s.tasks_total = static_cast<int>(sim.tasks().records().size());
  return s;
}

}  // namespace

void check_drawable(const io::Scenario& scenario, const RunRequest& req) {
  const bool draws = (req.snapshots && (!scenario.def.render.snapshots.empty() || req.final_snapshot)) || req.video;
  if (!draws) return;
  const render::RenderStyle style = render_style(scenario.def.render);
  const std::string problem = render::frame_size_problem(scenario.map.width(), scenario.map.height(), style);
  if (problem.empty()) return;
  const int fits = largest_drawable_scale(scenario.map, style);
  throw InputError("render.scale", "the " + std::to_string(scenario.map.width()) + "x" +
                                       std::to_string(scenario.map.height()) + " map at render.scale " +
                                       std::to_string(style.scale) + ": " + problem +
                                       (fits > 1    ? "; render.scale " + std::to_string(fits) + " or less draws it"
                                        : fits == 1 ? "; render.scale 1 draws it"
                                                    : "; a map this large cannot be drawn") +
                                       " (or leave out the snapshots and video: --no-render)");
}

std::string snapshot_dir(const RunRequest& req, int run) {
  const fs::path base = req.snapshots_dir.empty() ? fs::path(req.out) / "snapshots" : fs::path(req.snapshots_dir);
  return (base / ("run-" + std::to_string(run))).string();
}

std::optional<RunOutput> run_one(const io::Scenario& scenario, const SharedMaps& maps, const RunRequest& req, int run,
                                 const StatusObserver& observe) {
  const ScenarioDef& def = scenario.def;
  SteadyClock clock(req.timing);
  // A watcher keeps the progress line alive through long calls (see progress_heartbeat.hpp):
  // building the world of a large map, a long round.
  std::optional<ProgressHeartbeat> beat;
  if (observe) {
    beat.emplace(observe);
    RunStatus building;
    building.last_step = def.mission.max_steps;
    building.tasks_total = def.tasks.initial + static_cast<int>(def.tasks.points.size());
    building.activity = "building the world";
    beat->publish(building);
  }
  auto sim = make_simulation(def, maps, run_seed(def.seed, static_cast<std::uint64_t>(run)), &clock, {},
                             interrupt_token(), std::max(req.threads, 1));
  RunSinks sinks = attach_sinks(*sim, def, scenario.map, req, run);
  RunOutput out;
  const std::string dump_dir = (fs::path(req.out) / "rounds" / ("run-" + std::to_string(run))).string();
  if (req.dump_rounds) io::make_dirs(dump_dir);
  if (beat) {
    beat->publish(status_of(*sim, def));
    sim->on_round_start([&beat](std::int64_t step) { beat->round_started(step); });
  }
  sim->on_round([&](const sim::RoundRecord& round) {
    out.rounds += rounds_csv_rows(run, round, req.timing);
    if (req.dump_rounds)
      io::write_file_atomic(dump_dir + "/round-" + std::to_string(round.time) + ".json", round_json(def, round));
  });
  // A stop is seen between events and, through the token, inside a long round (bidding,
  // winner determination) or the video's final flush: the unfinished run is dropped, never
  // half-written.
  try {
    while (!interrupted() && sim->process_next())
      if (beat) beat->publish(status_of(*sim, def));
    if (interrupted()) return std::nullopt;
    out.result = sim->result();
    out.tasks = tasks_csv_rows(run, sim->tasks());
    // The last frame, unless a listed step already drew it.
    if (req.final_snapshot && sinks.snapshots &&
        !fs::exists(fs::path(snapshot_dir(req, run)) / ("step-" + std::to_string(sim->time()) + ".png")))
      sinks.snapshots->on_frame(sim->snapshot());
    if (sinks.video) {
      if (beat) {
        RunStatus s = status_of(*sim, def);
        s.activity = "encoding video";
        beat->publish(s);
      }
      sinks.video->finish();
    }
  } catch (const Interrupted&) {
    return std::nullopt;
  }
  return out;
}

namespace {

void write_tables(const ScenarioDef& def, const RunRequest& req, const std::vector<std::optional<RunOutput>>& outputs,
                  const KeptRuns& kept) {
  // The deadline, budget and map-event columns only when the scenario uses them: the tables
  // of every other scenario stay as they were.
  const RunsExtras extras = runs_extras(def);
  io::AtomicFile runs((fs::path(req.out) / "runs.csv").string());
  io::AtomicFile rounds((fs::path(req.out) / "rounds.csv").string());
  io::AtomicFile tasks((fs::path(req.out) / "tasks.csv").string());
  runs.stream() << runs_csv_header(extras);
  rounds.stream() << rounds_csv_header();
  tasks.stream() << tasks_csv_header();
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const int run = req.first_run + static_cast<int>(i);
    if (const auto k = kept.runs.find(run); k != kept.runs.end()) {
      runs.stream() << k->second;
      if (const auto r = kept.rounds.find(run); r != kept.rounds.end()) rounds.stream() << r->second;
      if (const auto t = kept.tasks.find(run); t != kept.tasks.end()) tasks.stream() << t->second;
      continue;
    }
    if (!outputs[i]) continue;  // interrupted before it finished
    runs.stream() << runs_csv_row(def, run, outputs[i]->result, req.timing, extras);
    rounds.stream() << outputs[i]->rounds;
    tasks.stream() << outputs[i]->tasks;
  }
  runs.commit();
  rounds.commit();
  tasks.commit();
  io::write_file_atomic((fs::path(req.out) / "run.json").string(),
                        run_manifest_json(def, req.first_run, req.runs, req.timing, peak_rss_bytes()));
}

}  // namespace

RunReport run_scenario(const io::Scenario& scenario, const RunRequest& req, const KeptRuns& kept) {
  check_drawable(scenario, req);
  io::make_dirs(req.out);
  const SharedMaps maps = share_maps(scenario, interrupt_token());
  RunReport report;
  report.outputs.resize(static_cast<std::size_t>(req.runs));
  std::vector<int> todo;
  for (int i = 0; i < req.runs; ++i)
    if (!kept.runs.count(req.first_run + i)) todo.push_back(i);
  const ProgressStyle style = req.quiet ? ProgressStyle::Off : req.progress;
  // One run: its steps; several: the runs, as a study shows them.
  RunProgress steps(todo.size() == 1 ? "run " + std::to_string(req.first_run + todo.front()) : "run", style, std::cerr);
  Progress runs(todo.size(), todo.size() > 1 ? style : ProgressStyle::Off, std::cerr, "run", 2.0);
  const StatusObserver observe = [&](const RunStatus& s) { steps.update(s); };
  const CoreSplit split = split_cores(req.jobs, req.threads, todo.size());
  RunRequest each = req;
  each.threads = split.threads;
  try {
    report.finished = static_cast<int>(run_work_pool(
        todo.size(), split.runs, interrupt_token(),
        [&](std::size_t k) {
          const auto i = static_cast<std::size_t>(todo[k]);
          report.outputs[i] = run_one(scenario, maps, each, req.first_run + static_cast<int>(i),
                                      todo.size() == 1 ? observe : StatusObserver{});
          return report.outputs[i].has_value();
        },
        [&](std::size_t, std::size_t finished) { runs.update(finished); }));
  } catch (...) {
    steps.finish();
    runs.finish(report.finished);
    throw;
  }
  steps.finish();
  runs.finish(static_cast<std::size_t>(report.finished));
  report.video_written = req.video && !todo.empty() && todo.front() == 0 && report.outputs.front().has_value();
  if (req.tables) write_tables(scenario.def, req, report.outputs, kept);
  report.status = interrupted() ? interrupt_exit_status() : 0;
  return report;
}

}  // namespace mrta::app
