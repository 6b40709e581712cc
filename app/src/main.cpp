// mrtasim: the command line. Each add_* function declares one subcommand and what runs it;
// main parses, reports command-line mistakes as `error: ...` (exit 2), runs the chosen
// command and maps its errors to exit statuses.
#include "cli_errors.hpp"
#include "cli_values.hpp"
#include "mrta/app/bound_command.hpp"
#include "mrta/app/commands.hpp"
#include "mrta/app/compare.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/plugins_listing.hpp"
#include "mrta/app/solve_command.hpp"
#include "mrta/app/study.hpp"
#include "mrta/core/error.hpp"
#include "mrta/core/stop_token.hpp"
#include "mrta/io/seed_text.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <memory>
#include <optional>

namespace {

using namespace mrta::app;

// A declared subcommand and the command it runs once parsed.
struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

// Declares a subcommand whose options fill an Args; `run` gets them once parsed.
template <class Args>
Args& declare(CLI::App& app, Commands& commands, const char* name, const char* about, CLI::App*& parser,
              std::function<int(const Args&)> run) {
  auto args = std::make_shared<Args>();
  parser = app.add_subcommand(name, about);
  commands.push_back({parser, [args, run = std::move(run)] { return run(*args); }});
  return *args;
}

// Registers a subcommand that declares its own options (`add` fills an Args) and runs with
// `run`: the form for commands kept in their own files.
template <class Args>
void adopt(CLI::App& app, Commands& commands, CLI::App* (*add)(CLI::App&, Args&), int (*run)(const Args&)) {
  auto args = std::make_shared<Args>();
  CLI::App* parser = add(app, *args);
  commands.push_back({parser, [args, run] { return run(*args); }});
}

// Checked by resolve_jobs, so that every command gives the same message.
void add_jobs(CLI::App& c, int& jobs) {
  c.add_option("--jobs", jobs, "Parallel runs (0 or absent: all cores)")->check(any_integer());
}

// Checked by resolve_threads, so that run and study give the same message.
void add_threads(CLI::App& c, int& threads) {
  c.add_option("--threads", threads, "Bidding threads per run (0 or absent: the cores --jobs leaves to each run)")
      ->check(any_integer());
}

// --seed in the one range and wording the YAML `seed` has; `set` gets the parsed value.
void add_seed(CLI::App& c, std::function<void(std::optional<std::uint64_t>)> set) {
  c.add_option_function<std::string>(
       "--seed", [set = std::move(set)](const std::string& text) { set(mrta::io::parse_seed(text)); },
       "Base seed (default: the scenario's)")
      ->check(seed_value());
}

void add_plan(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a =
      declare<PlanArgs>(app, commands, "plan", "Exact grid path cost between two points of a map", c, plan_command);
  c->add_option("map", a.map, "Map image (PNG, or a Moving AI .map)")->required();
  c->add_option("x0", a.x0, "Start x (px)")->required()->check(finite_number());
  c->add_option("y0", a.y0, "Start y (px)")->required()->check(finite_number());
  c->add_option("x1", a.x1, "Goal x (px)")->required()->check(finite_number());
  c->add_option("y1", a.y1, "Goal y (px)")->required()->check(finite_number());
  c->add_option("--radius", a.radius, "Agent radius (px), inflates obstacles")
      ->capture_default_str()
      ->check(finite_number());
  c->add_option("--planner", a.planner, "A planner (see methods; default: the default one)");
}

void add_check(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a =
      declare<CheckArgs>(app, commands, "check", "Validate a scenario file and print a summary", c, check_command);
  c->add_option("scenario", a.scenario, "Scenario YAML")->required();
  c->add_option("--set", a.sets, "Override a key (repeatable)");
}

void add_run(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<RunArgs>(app, commands, "run", "Run a scenario and write results tables", c, run_command);
  c->add_option("scenario", a.scenario, "Scenario YAML")->required();
  c->add_option("--runs", a.runs, "Number of runs (default: the scenario's)")->check(integer_in(1, 100000));
  add_seed(*c, [&a](std::optional<std::uint64_t> seed) { a.seed = seed; });
  c->add_option("--out", a.out, "Output folder (default: out/<scenario name>)");
  c->add_option("--set", a.sets, "Override a key, e.g. auction.depth=6 (repeatable)");
  add_jobs(*c, a.jobs);
  add_threads(*c, a.threads);
  c->add_flag("--dump-rounds", a.dump_rounds, "Write rounds/run-K/round-T.json for every round");
  c->add_flag("--force", a.force, "Clear the earlier results of OUT first");
  c->add_flag("--resume", a.resume, "Keep the runs already in OUT/runs.csv and run the others");
  c->add_flag("--summary", a.summary, "Print the summary table on stdout instead of stderr");
  c->add_flag("--quiet", a.quiet, "No progress and no summary");
  c->add_flag("--no-timing", a.no_timing, "Write 0 in timing columns (byte-identical outputs)");
  c->add_flag("--no-render", a.no_render, "Skip snapshots and video");
  c->get_option("--force")->excludes("--resume");
}

void add_render(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<RenderArgs>(app, commands, "render", "Snapshots and video of a single run", c, render_command);
  c->add_option("scenario", a.scenario, "Scenario YAML")->required();
  c->add_option("--at", a.at, "Steps, e.g. 0,100,275,520 or 0,end (default: render.snapshots)");
  c->add_option("--run", a.run, "Run index (seed derivation)")->check(integer_in(0, 1000000));
  c->add_option("--out", a.out, "Output folder (default: out/<scenario name>); frames go to OUT/render/run-K");
  c->add_option("--set", a.sets, "Override a key (repeatable)");
  c->add_flag("--video", a.video, "Write OUT/<name>.mp4");
  c->add_flag("--force", a.force, "Clear the earlier images and video of OUT first");
  c->add_flag("--quiet", a.quiet, "No progress on stderr");
}

void add_study(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<StudyArgs>(app, commands, "study", "Run every (cell, run) of a study file (docs/studies.md)", c,
                               study_command);
  c->add_option("file", a.file, "Study YAML")->required();
  add_jobs(*c, a.jobs);
  add_threads(*c, a.threads);
  c->add_option("--out", a.out, "Output folder (default: out/<study name>)");
  c->add_option("--shard", a.shard, "I/N: run the work items whose index % N == I (0-based)");
  c->add_flag("--resume", a.resume, "Skip the runs already in OUT/runs.csv");
  c->add_flag("--summary", a.summary, "Print the summary table on stdout instead of stderr");
  c->add_flag("--quiet", a.quiet, "No progress and no summary");
  c->add_flag("--no-timing", a.no_timing, "Write 0 in timing columns (byte-identical outputs)");
  c->add_flag("--no-render", a.no_render, "Skip the cells' snapshots and videos");
  c->add_flag("--list", a.list, "Print the cells and their runs, then exit");
}

void add_merge(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<MergeArgs>(app, commands, "merge", "Combine study shard folders into one", c, merge_command);
  c->add_option("dirs", a.dirs, "Study output folders")->required();
  c->add_option("--out", a.out, "Merged folder")->required();
}

void add_methods(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  bool& markdown = declare<bool>(app, commands, "methods", "List the allocation methods, winner solvers and planners",
                                 c, [](const bool& md) { return methods_command(md); });
  c->add_flag("--markdown", markdown, "As the Markdown tables of docs/scenarios.md");
}

void add_maps(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<MapsArgs>(app, commands, "maps", "Write maps as figure images", c, maps_command);
  c->add_option("maps", a.maps, "Map images (PNG, or Moving AI .map)")->required();
  c->add_option("--out", a.out, "Output folder")->capture_default_str();
  c->add_option("--scale", a.scale, "Pixels per map pixel")->capture_default_str()->check(integer_in(1, 16));
}

void add_solve(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a = declare<SolveArgs>(app, commands, "solve",
                               "Solve a round's winner determination: a dumped round or a CATS auction", c,
                               [](const SolveArgs& args) { return solve_command(args, std::cout); });
  c->add_option("round", a.round, "Round file (run --dump-rounds) or CATS auction; docs/outputs.md")->required();
  c->add_option("--solver", a.solver, "A winner solver (see methods; default: the fallback one)");
  c->add_option("--budget", a.budget, "Work units (search nodes)")->capture_default_str();
  c->add_option("--time-limit", a.time_limit_ms,
                "Also stop after this many ms of wall time (0: none; the result then depends on the machine)");
  c->add_option("--gap", a.gap, "Stop once proved within this relative gap, e.g. 0.01 (0: prove the optimum)");
}

void add_bound(CLI::App& app, Commands& commands) {
  CLI::App* c = nullptr;
  auto& a =
      declare<BoundArgs>(app, commands, "bound",
                         "Best plan possible and a lower bound for each run of a static mission", c, bound_command);
  c->add_option("scenario", a.scenario, "Scenario YAML (no task arrivals)")->required();
  c->add_option("--runs", a.runs, "Number of runs (default: the scenario's)")->check(integer_in(1, 100000));
  add_seed(*c, [&a](std::optional<std::uint64_t> seed) {
    if (seed) a.seed = static_cast<long long>(*seed);
  });
  c->add_option("--out", a.out, "Output folder (default: out/<scenario name>)");
  c->add_option("--set", a.sets, "Override a key, e.g. tasks.initial=30 (repeatable)");
  c->add_option("--iterations", a.iterations, "Search iterations per run (reproducible budget)")
      ->capture_default_str()
      ->check(integer_in(1, 1000000000));
  c->add_option("--seconds", a.seconds,
                "Wall-time cap per run, 0: none (a cap that ends a search breaks reproducibility)")
      ->capture_default_str()
      ->check(finite_number());
  add_jobs(*c, a.jobs);
  c->add_flag("--quiet", a.quiet, "No progress on stderr");
  c->add_flag("--no-timing", a.no_timing, "Write 0 in the seconds column (byte-identical outputs)");
}

// A command's answer on stdout that did not reach its file or pipe (a full disk, a closed
// descriptor) is a failure, not a silent success: the stream is flushed and checked.
int checked_output(int status) {
  std::cout.flush();
  if (std::cout.good()) return status;
  std::cerr << "error: cannot write to standard output\n";
  return status == kExitOk ? kExitFailure : status;
}

int run_guarded(const std::function<int()>& command) {
  try {
    return checked_output(command());
  } catch (const mrta::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const mrta::Interrupted&) {
    // Stopped while loading or parsing, before any run began: nothing was written.
    return interrupt_exit_status();
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mrtasim: reactive multi-robot task allocation with selective bundle auctions"};
  app.require_subcommand(1);
  Commands commands;
  add_plan(app, commands);
  add_check(app, commands);
  add_run(app, commands);
  add_render(app, commands);
  add_study(app, commands);
  add_merge(app, commands);
  add_methods(app, commands);
  add_maps(app, commands);
  adopt<CompareArgs>(app, commands, add_compare, compare_command);
  add_solve(app, commands);
  add_bound(app, commands);
  if (const auto mistake = unknown_word_error(app, argc, argv)) {
    std::cerr << *mistake << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << parse_error_message(app, e, argc, argv) << "\n";
    return kExitBadInput;
  }
  install_interrupt_handlers();
  for (const Command& c : commands)
    if (c.parser->parsed()) return run_guarded(c.run);
  return kExitFailure;
}
