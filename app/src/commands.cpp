#include "mrta/app/commands.hpp"

#include "mrta/allocation/methods.hpp"

#include "mrta/app/core_split.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/output_folder.hpp"
#include "mrta/app/peak_memory.hpp"
#include "mrta/app/run_resume.hpp"
#include "mrta/app/run_summary.hpp"
#include "mrta/app/runner.hpp"
#include "mrta/app/study_tables.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/atomic_file.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/text_format.hpp"
#include "mrta/planning/planners.hpp"
#include "mrta/render/renderer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace mrta::app {

namespace fs = std::filesystem;

namespace {

// A point must be on the map, outside obstacles and outside their inflation by the body.
void check_point(const GridMap& map, const GridMap& inflated, double radius, const std::string& what, double x,
                 double y) {
  const Cell c = cell_of(Vec2(x, y));
  std::string at = "(";  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that form
  at += io::format_number(x) + ", " + io::format_number(y) + ")";
  if (!std::isfinite(x) || !std::isfinite(y) || !map.in_bounds(c))
    throw InputError(what,
                     at + " is off the " + std::to_string(map.width()) + "x" + std::to_string(map.height()) + " map");
  if (map.blocked(c)) throw InputError(what, at + " is in an obstacle");
  if (inflated.blocked(c))
    throw InputError(what, at + " is too close to an obstacle for --radius " + io::format_number(radius));
}

io::Scenario load(const std::string& path, const std::vector<std::string>& sets) {
  return io::load_scenario(path, sets, interrupt_token());
}

}  // namespace

int plan_command(const PlanArgs& a) {
  if (!std::isfinite(a.radius) || a.radius < 0 || a.radius > 32)
    throw InputError("--radius", "must be a number in [0, 32], got " + io::format_number(a.radius));
  const GridMap raw = io::load_map(a.map);
  const auto map = std::make_shared<const GridMap>(inflate(raw, a.radius));
  check_point(raw, *map, a.radius, "start", a.x0, a.y0);
  check_point(raw, *map, a.radius, "goal", a.x1, a.y1);
  std::unique_ptr<TravelCost> planner;
  try {
    planner = planning::make_travel_cost(a.planner, map);
  } catch (const std::invalid_argument& e) {
    throw InputError("--planner", e.what());
  }
  const PlanResult r = planner->plan(cell_of(Vec2(a.x0, a.y0)), cell_of(Vec2(a.x1, a.y1)));
  if (!r.ok()) {
    std::cout << "unreachable\n";
    // The cause, when it is the body: at radius 0 the two points share a component.
    std::vector<int> labels;
    label_components(raw, labels);
    if (a.radius > 0 && labels[raw.index(cell_of(Vec2(a.x0, a.y0)))] == labels[raw.index(cell_of(Vec2(a.x1, a.y1)))])
      std::cerr << "note: at radius 0 the goal is reachable: a passage narrower than --radius "
                << io::format_number(a.radius) << " closes the way\n";
    return kExitUnreachable;
  }
  std::cout << "cost " << io::format_number(r.cost) << "\nlength " << r.path.size() << "\n";
  return kExitOk;
}

namespace {

// ", key value" for each parameter the method keeps under its own keys (its defaults where
// the scenario sets none), the key without its `auction.` prefix.
std::string own_params_text(const AuctionDef& auction) {
  const allocation::MethodEntry& entry = allocation::methods().at(auction.method);
  std::string out;
  for (const ParamSpec& p : entry.params)
    if (!io::is_common_auction_key(p.key))
      out += ", " + p.key.substr(p.key.find('.') + 1) + " " + allocation::param_text(auction, entry, p.key);
  return out;
}

}  // namespace

int check_command(const CheckArgs& a) {
  const std::string& path = a.scenario;
  const io::Scenario s = load(path, a.sets);
  const ScenarioDef& d = s.def;
  const GridMap& inflated = *s.inflated;
  std::cout << "scenario " << d.name << " (" << path << ")\n"
            << "map " << d.map.image << ": " << s.map.width() << "x" << s.map.height() << ", " << s.map.free_count()
            << " free cells, " << inflated.free_count() << " at agent radius " << io::format_number(d.map.agent_radius)
            << "\n";
  if (!s.map_changes.empty()) {
    std::size_t rock = 0, cleared = 0;
    for (const MapChange& c : s.map_changes) rock += c.blocked.size(), cleared += c.cleared.size();
    std::cout << "map events " << s.map_changes.size() << " (" << rock << " cells to rock, " << cleared
              << " cleared), sensing "
              << (d.map.sensing_range ? "range " + io::format_number(*d.map.sensing_range) : std::string("global"))
              << "\n";
  }
  std::cout << "agents " << d.agents.size() << (d.map.agent_collisions ? " (agent collisions on)" : "") << "\n"
            << "tasks initial " << d.tasks.initial << ", explicit " << d.tasks.points.size() << ", placement "
            << d.tasks.placement;
  if (d.tasks.arrival)
    std::cout << ", arrival p=" << io::format_number(d.tasks.arrival->probability) << " max_open "
              << d.tasks.arrival->max_open;
  std::cout << "\nmission "
            << (d.mission.max_steps ? "abort at step " + std::to_string(*d.mission.max_steps)
                                    : std::string("until all tasks are done"))
            << "\nauction " << d.auction.method << " every " << d.auction.period << " steps, R_t "
            << io::format_number(d.auction.reward) << ", alpha " << io::format_number(d.auction.alpha) << ", depth "
            << d.auction.depth << ", bundles " << d.auction.bundles << own_params_text(d.auction) << ", beta "
            << io::format_number(d.auction.beta) << ", gamma " << io::format_number(d.auction.gamma) << ", solver "
            << d.auction.solver << ", planner " << d.auction.planner << "\nruns " << d.runs << ", seed " << d.seed
            << "\nok\n";
  return kExitOk;
}

// Every command that runs in parallel resolves --jobs here, so they accept the same values.
int resolve_jobs(int jobs) {
  constexpr int kMaxJobs = 1024;
  if (jobs < 0 || jobs > kMaxJobs)
    throw InputError("--jobs", "must be in 0.." + std::to_string(kMaxJobs) + " (0 or absent: all cores), got " +
                                   std::to_string(jobs));
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

// The entries `run` writes into its folder (the video only when it goes there).
OutputFolder run_folder(const std::string& out, const std::string& video_path) {
  OutputFolder f{out, {"runs.csv", "rounds.csv", "tasks.csv", "run.json", "rounds", "snapshots"}};
  if (fs::path(video_path).parent_path() == fs::path(out)) f.owned.push_back(fs::path(video_path).filename().string());
  return f;
}

// "  runs.csv     out/x/runs.csv (4 runs)": where each output went.
void print_outputs(std::ostream& os, const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::size_t width = 0;
  for (const auto& [what, where] : outputs) width = std::max(width, what.size());
  os << "outputs:\n";
  for (const auto& [what, where] : outputs)
    os << "  " << what << std::string(width - what.size() + 2, ' ') << where << "\n";
}

}  // namespace

int run_command(const RunArgs& a) {
  const int jobs = resolve_jobs(a.jobs);
  const int threads = resolve_threads(a.threads);
  io::Scenario s = load(a.scenario, a.sets);
  if (a.seed) s.def.seed = *a.seed;
  const ScenarioDef& def = s.def;
  RunRequest req;
  req.runs = a.runs > 0 ? a.runs : def.runs;
  req.out = a.out.empty() ? (fs::path("out") / def.name).string() : a.out;
  req.jobs = jobs;
  req.threads = threads;
  req.dump_rounds = a.dump_rounds;
  req.quiet = a.quiet;
  req.progress = progress_style_for_stderr(a.quiet);
  req.timing = !a.no_timing;
  req.snapshots = !a.no_render;
  req.video = !a.no_render && def.render.video;
  req.video_path = a.out.empty() ? (fs::path("videos") / (def.name + ".mp4")).string()
                                 : (fs::path(a.out) / (def.name + ".mp4")).string();
  const OutputFolder folder = run_folder(req.out, req.video_path);
  claim_output_folder(folder,
                      a.force    ? EarlierResults::Replace
                      : a.resume ? EarlierResults::Keep
                                 : EarlierResults::Refuse,
                      "use --force to replace them, --resume to run only the missing runs, or another --out");
  const KeptRuns kept = a.resume ? read_finished_runs(req.out, def, req.first_run, req.runs) : KeptRuns{};
  // The runs to do again start clean: no images or round dumps of an unfinished attempt.
  for (int run = req.first_run; run < req.first_run + req.runs; ++run)
    if (a.resume && !kept.runs.count(run)) {
      std::error_code ec;
      fs::remove_all(snapshot_dir(req, run), ec);
      fs::remove_all(fs::path(req.out) / "rounds" / ("run-" + std::to_string(run)), ec);
    }
  const RunReport report = run_scenario(s, req, kept);
  if (a.quiet) return report.status;
  // The summary is written in one piece: stderr is unbuffered, and a log shared with other
  // jobs would otherwise get it in dozens of small writes, interleaved.
  std::ostringstream os;
  const std::string runs_path = (fs::path(req.out) / "runs.csv").string();
  const std::string runs_csv = read_text_file(runs_path);
  const std::vector<SummaryRow> rows = summarise_runs(runs_csv, "method", runs_path);
  std::size_t total = 0;
  for (const SummaryRow& r : rows) total += r.runs;
  os << "summary of " << def.name << ": " << total << " runs (" << report.finished << " new"
     << (kept.runs.empty() ? "" : ", " + std::to_string(kept.runs.size()) + " kept") << ")"
     << (report.status != 0 ? ", interrupted: continue with --resume" : "") << "\n"
     << summary_table(rows, "method", req.timing);
  if (req.timing)
    if (const auto peak = peak_rss_bytes())
      os << "peak memory: " << io::format_number(std::round(static_cast<double>(*peak) / (1024.0 * 1024.0)))
         << " MiB (the process's peak resident set)\n";
  std::vector<std::pair<std::string, std::string>> outputs = {{"runs", runs_path},
                                                              {"rounds", (fs::path(req.out) / "rounds.csv").string()},
                                                              {"tasks", (fs::path(req.out) / "tasks.csv").string()},
                                                              {"manifest", (fs::path(req.out) / "run.json").string()}};
  if (req.dump_rounds) outputs.emplace_back("round dumps", (fs::path(req.out) / "rounds" / "run-K").string());
  if (req.snapshots && !def.render.snapshots.empty())
    outputs.emplace_back("snapshots", (fs::path(req.out) / "snapshots" / "run-K" / "step-T.png").string());
  if (report.video_written) outputs.emplace_back("video", req.video_path);
  print_outputs(os, outputs);
  (a.summary ? std::cout : std::cerr) << os.str() << std::flush;
  return report.status;
}

namespace {

// --at: comma-separated steps, or `end` for the run's last step; every item must be one.
struct Steps {
  std::vector<std::int64_t> steps;
  bool end = false;
};

Steps parse_steps(const std::vector<std::string>& items) {
  constexpr std::int64_t kMaxStep = 10000000;
  Steps out;
  for (const std::string& item : items) {
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = item.find(',', begin);
      const std::string word = item.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      if (word == "end") {
        out.end = true;
      } else {
        std::int64_t v = -1;
        const auto [p, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (word.empty())
          throw InputError("--at", "'" + item + "' has an empty step: give steps as 0,100,250 (or end)");
        if (ec != std::errc() || p != word.data() + word.size() || v < 0 || v > kMaxStep)
          throw InputError("--at", "'" + word + "' is not a step: each must be an integer in 0.." +
                                       std::to_string(kMaxStep) + " or end");
        out.steps.push_back(v);
      }
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  }
  std::sort(out.steps.begin(), out.steps.end());
  out.steps.erase(std::unique(out.steps.begin(), out.steps.end()), out.steps.end());
  return out;
}

}  // namespace

int render_command(const RenderArgs& a) {
  io::Scenario s = load(a.scenario, a.sets);
  const Steps at = parse_steps(a.at);
  if (!a.at.empty()) s.def.render.snapshots = at.steps;
  const ScenarioDef& def = s.def;
  const std::string base = a.out.empty() ? (fs::path("out") / def.name).string() : a.out;
  RunRequest req;
  req.runs = 1;
  req.first_run = a.run;
  req.out = base;
  req.quiet = a.quiet;
  req.progress = progress_style_for_stderr(a.quiet);
  req.snapshots_dir = (fs::path(base) / "render").string();
  req.final_snapshot = at.end;
  req.video = a.video || def.render.video;
  const std::string dir = snapshot_dir(req, a.run);
  req.video_path = (fs::path(dir) / (def.name + ".mp4")).string();
  req.tables = false;
  if (def.render.snapshots.empty() && !req.final_snapshot && !req.video)
    throw InputError("render", "nothing to draw: give --at steps (e.g. --at 0,100,end), --video, or render.snapshots");
  claim_output_folder({(fs::path(base) / "render").string(), {"run-" + std::to_string(a.run)}},
                      a.force ? EarlierResults::Replace : EarlierResults::Refuse,
                      "use --force to replace them, or another --out");
  const RunReport report = run_scenario(s, req);
  if (report.status != 0 || !report.outputs.front()) return report.status;
  const std::int64_t last = report.outputs.front()->result.steps_simulated;
  std::vector<std::string> written, missing;
  for (const std::int64_t t : def.render.snapshots)
    (fs::exists(fs::path(dir) / ("step-" + std::to_string(t) + ".png")) ? written : missing)
        .push_back(std::to_string(t));
  if (at.end) written.push_back(std::to_string(last) + " (end)");
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    std::cerr << "warning: run " << a.run << " ended at step " << last << ": no frame for step"
              << (missing.size() > 1 ? "s " : " ") << list << (at.end ? "" : " (--at end adds the last frame)") << "\n";
  }
  if (!a.quiet) {
    std::vector<std::pair<std::string, std::string>> outputs;
    if (!written.empty()) {
      std::string list;
      for (const std::string& w : written) list += (list.empty() ? "" : ", ") + w;
      outputs.emplace_back("snapshots", (fs::path(dir) / "step-T.png").string() + " for T = " + list);
    }
    if (report.video_written) outputs.emplace_back("video", req.video_path);
    print_outputs(std::cerr, outputs);
  }
  return kExitOk;
}

int maps_command(const MapsArgs& a) {
  const int scale = a.scale;
  const std::string& out = a.out;
  if (scale < 1 || scale > 16) throw InputError("--scale", "must be in 1..16, got " + std::to_string(scale));
  // Each figure is OUT/<file stem>.png: two maps of one stem (arena.png and arena.map, or
  // a/x.png and b/x.png) would write one file, so they are refused before anything is written.
  std::map<std::string, std::string> by_stem;
  for (const std::string& path : a.maps) {
    const auto [it, fresh] = by_stem.emplace(fs::path(path).stem().string(), path);
    if (!fresh)
      throw InputError(path, "its figure would be " + (fs::path(out) / (it->first + ".png")).string() + ", as " +
                                 it->second + "'s is; rename one of the two maps");
  }
  // Every map is read before any figure is written: a bad one leaves no figures behind.
  std::vector<GridMap> maps;
  for (const std::string& path : a.maps) {
    maps.push_back(io::load_map(path));
    const std::string problem =
        render::frame_size_problem(maps.back().width(), maps.back().height(), render::RenderStyle{scale, false});
    if (!problem.empty())
      throw InputError(path, "at --scale " + std::to_string(scale) + " " + problem + "; lower --scale");
  }
  io::make_dirs(out);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    render::Renderer renderer(maps[i].width(), maps[i].height(), render::RenderStyle{scale, false});
    WorldSnapshot snap;
    snap.map = &maps[i];
    const std::string target = (fs::path(out) / (fs::path(a.maps[i]).stem().string() + ".png")).string();
    render::write_png(target, renderer.draw(snap));
    std::cout << target << "\n";
  }
  return kExitOk;
}

}  // namespace mrta::app
