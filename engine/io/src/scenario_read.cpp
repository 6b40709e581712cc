#include "scenario_read.hpp"

#include "mrta/allocation/methods.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/io/text_format.hpp"
#include "mrta/planning/planners.hpp"
#include "schema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

namespace mrta::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kMaxSteps = 10'000'000;  // mission.max_steps and snapshot steps

// A section of `parent`: a map, or absent / null (all defaults). Anything else is an error.
Section section(const Section& parent, const char* key) {
  const YAML::Node node = parent.at(key);
  if (node.IsDefined() && !node.IsMap() && !node.IsNull())
    parent.reporter().fail(node, parent.path(key) + " must be a map of keys, got " + describe(node));
  return Section(parent.reporter(), node.IsDefined() ? node : YAML::Node(), parent.path(key));
}

// The section's node, required; a missing key is reported at the parent's position.
YAML::Node required(const Section& parent, const char* key, const std::string& hint) {
  if (!parent.has(key)) parent.reporter().fail(parent.node(), "missing required key '" + parent.path(key) + "'" + hint);
  return parent.at(key);
}

Vec2 read_point(const Reporter& rep, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 2) {
    const std::string got = node.IsSequence()
                                ? "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items")
                                : describe(node);
    rep.fail(node, what + " needs [x, y], a list of two numbers such as [3.5, 4.5], got " + got);
  }
  const double x = read_real(rep, node[0], what + ".x", RealRange{});  // x first: errors in reading order
  const double y = read_real(rep, node[1], what + ".y", RealRange{});
  return Vec2(x, y);
}

// Output folders are named after the scenario: keep names to one safe path component.
bool safe_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; }

bool safe_name(const std::string& s) {
  if (s.empty() || s == "." || s == ".." || s.size() > 128) return false;
  return std::all_of(s.begin(), s.end(), safe_char);
}

std::string default_name(const std::string& source) {
  std::string stem = std::filesystem::path(source).stem().string();
  for (char& c : stem)
    if (!safe_char(c)) c = '_';
  return safe_name(stem) ? stem : std::string("scenario");
}

void read_top(const Section& top, const std::string& source, ScenarioDef& def) {
  def.source = source;
  def.name = default_name(source);
  if (top.has("name")) {
    def.name = read_string(top.reporter(), top.at("name"), "name");
    if (!safe_name(def.name))
      top.reporter().fail(top.at("name"),
                          "name must be 1..128 characters of A-Z a-z 0-9 - _ . (it names output "
                          "folders), got '" +
                              def.name + "'");
  }
  // Which of the paper's scenarios the file is; null (or absent) for any other scenario.
  if (top.has("paper") && !top.at("paper").IsNull())
    def.paper = read_choice(top.reporter(), top.at("paper"), "paper", {"s1", "s2", "s3"});
  if (top.has("seed")) def.seed = read_u64(top.reporter(), top.at("seed"), "seed");
  def.runs = top.integer("runs", 1, 100000, def.runs);
}

void read_map(const Section& top, const std::string& source, ScenarioDef& def, ScenarioNodes& nodes) {
  const YAML::Node node = required(top, "map", " (map: {image: FILE.png} or {image: FILE.map})");
  if (!node.IsMap()) top.reporter().fail(node, "map must be a map of keys, got " + describe(node));
  const Section m(top.reporter(), node, "map");
  nodes.image.reset(
      required(m, "image", " (the map file, a PNG image or a Moving AI .map, relative to the scenario file)"));
  const std::string image = read_string(m.reporter(), nodes.image, "map.image");
  if (image.empty())
    m.reporter().fail(nodes.image,
                      "map.image must name a map file (a PNG image or a Moving AI .map), got an empty string");
  std::filesystem::path path(image);
  if (path.is_relative()) path = std::filesystem::path(source).parent_path() / path;
  def.map.image = path.lexically_normal().string();
  def.map.agent_radius = m.real("agent_radius", RealRange{0.0, 32.0}, def.map.agent_radius);
  def.map.agent_collisions = m.boolean("agent_collisions", def.map.agent_collisions);
  read_map_events(m, source, def, nodes);
}

// One agent: `[x, y]`, or `{start: [x, y], budget: B}`; `budget` is the team's default.
AgentDef read_agent(const Reporter& rep, const YAML::Node& node, const std::string& what, std::optional<double> budget,
                    ScenarioNodes& nodes) {
  AgentDef a;
  a.budget = budget;
  if (!node.IsMap()) {
    nodes.agents.push_back(node);
    a.start = read_point(rep, node, what);
    return a;
  }
  const Section e(rep, node, what);
  const YAML::Node start = required(e, "start", " (the start position [x, y])");
  nodes.agents.push_back(start);
  a.start = read_point(rep, start, what + ".start");
  if (e.has("budget")) a.budget = read_real(rep, e.at("budget"), what + ".budget", RealRange{0.0, kInf});
  return a;
}

// `agents:` a list of agents, or `{budget: B, starts: [...]}` with a budget for every agent.
void read_agents(const Section& top, ScenarioDef& def, ScenarioNodes& nodes) {
  YAML::Node node = required(top, "agents", " (a list of start positions [x, y])");
  std::string what = "agents";
  std::optional<double> budget;
  if (node.IsMap()) {
    const Section a(top.reporter(), node, "agents");
    if (a.has("budget")) budget = read_real(a.reporter(), a.at("budget"), "agents.budget", RealRange{0.0, kInf});
    node = required(a, "starts", " (the list of agents: start positions [x, y])");
    what = "agents.starts";
  }
  if (node.IsNull() || (node.IsSequence() && node.size() == 0))
    top.reporter().fail(node, "no agents: " + what + " must list 1..256 start positions [x, y]");
  require_list(top.reporter(), node, what, 1, 256);
  for (std::size_t i = 0; i < node.size(); ++i)
    def.agents.push_back(read_agent(top.reporter(), node[i], what + "[" + std::to_string(i) + "]", budget, nodes));
}

// `tasks.deadline:` steps after arrival, a fixed number or `{min: A, max: B}`.
DeadlineDef read_deadline(const Reporter& rep, const YAML::Node& node) {
  DeadlineDef d;
  if (!node.IsMap()) {
    d.min = d.max = read_int(rep, node, "tasks.deadline", 1, kMaxSteps);
    return d;
  }
  const Section s(rep, node, "tasks.deadline");
  d.min = read_int(rep, required(s, "min", " (the shortest deadline, steps)"), "tasks.deadline.min", 1, kMaxSteps);
  d.max = read_int(rep, required(s, "max", " (the longest deadline, steps)"), "tasks.deadline.max", 1, kMaxSteps);
  if (d.min > d.max)
    rep.fail(s.at("max"), "tasks.deadline.max is " + std::to_string(d.max) + " but tasks.deadline.min is " +
                              std::to_string(d.min) + "; min must be <= max");
  return d;
}

// One explicit task: `[x, y]`, or `{position: [x, y], deadline: N}` with its own deadline.
void read_task_point(const Reporter& rep, const YAML::Node& node, std::size_t i, TasksDef& tasks,
                     ScenarioNodes& nodes) {
  const std::string what = "tasks.points[" + std::to_string(i) + "]";
  if (!node.IsMap()) {
    nodes.points.push_back(node);
    tasks.points.push_back(read_point(rep, node, what));
    return;
  }
  const Section e(rep, node, what);
  const YAML::Node position = required(e, "position", " (the task's position [x, y])");
  nodes.points.push_back(position);
  tasks.points.push_back(read_point(rep, position, what + ".position"));
  if (!e.has("deadline")) return;
  tasks.point_deadlines.resize(tasks.points.size());
  tasks.point_deadlines.back() = read_int(rep, e.at("deadline"), what + ".deadline", 1, kMaxSteps);
}

void read_tasks(const Section& top, ScenarioDef& def, ScenarioNodes& nodes) {
  const Section t = section(top, "tasks");
  def.tasks.initial = t.integer("initial", 0, 100000, def.tasks.initial);
  nodes.initial.reset(t.at("initial"));
  if (t.has("points")) {
    const YAML::Node points = t.at("points");
    require_list(t.reporter(), points, "tasks.points", 0, 100000);
    for (std::size_t i = 0; i < points.size(); ++i) read_task_point(t.reporter(), points[i], i, def.tasks, nodes);
  }
  if (t.has("deadline") && !t.at("deadline").IsNull())
    def.tasks.deadline = read_deadline(t.reporter(), t.at("deadline"));
  if (t.has("arrival") && !t.at("arrival").IsNull()) {
    const Section a = section(t, "arrival");
    ArrivalDef arrival;
    arrival.probability = a.real("probability", RealRange{0.0, 1.0}, arrival.probability);
    arrival.max_open = a.integer("max_open", 1, 100000, arrival.max_open);
    def.tasks.arrival = arrival;
  }
  def.tasks.placement = t.choice("placement", {"uniform", "wall"}, def.tasks.placement);
  def.tasks.allow_unreachable = t.boolean("allow_unreachable", def.tasks.allow_unreachable);
}

void read_mission(const Section& top, ScenarioDef& def) {
  const Section m = section(top, "mission");
  if (m.has("max_steps") && !m.at("max_steps").IsNull())
    def.mission.max_steps = read_int(m.reporter(), m.at("max_steps"), "mission.max_steps", 1, kMaxSteps);
}

// D_T may not exceed the widths given (K_D per depth) nor 16 levels.
void read_tree_shape(const Section& a, AuctionDef& auction) {
  if (a.has("widths")) {
    const YAML::Node widths = a.at("widths");
    require_list(a.reporter(), widths, "auction.widths", 1, 16);
    auction.widths.clear();
    for (std::size_t i = 0; i < widths.size(); ++i)
      auction.widths.push_back(
          static_cast<int>(read_int(a.reporter(), widths[i], "auction.widths[" + std::to_string(i) + "]", 1, 64)));
  }
  auction.depth = a.integer("depth", 1, 16, auction.depth);
  if (static_cast<std::size_t>(auction.depth) > auction.widths.size()) {
    const YAML::Node at = a.has("depth") ? a.at("depth") : a.at("widths");
    a.reporter().fail(at, "auction.depth is " + std::to_string(auction.depth) + " but auction.widths gives only " +
                              std::to_string(auction.widths.size()) + " levels; depth must be in 1..len(widths)");
  }
}

// Names of a registry's entries as views into its (immutable) storage.
template <class Factory>
std::vector<std::string_view> names_of(const Registry<Factory>& registry) {
  std::vector<std::string_view> out;
  for (const auto& e : registry.entries()) out.emplace_back(e.name);
  return out;
}

// One method parameter, checked against its schema and kept as normalised text.
std::string read_param(const Reporter& rep, const YAML::Node& node, const ParamSpec& p) {
  switch (p.type) {
    case ParamType::Integer:
      return std::to_string(
          read_int(rep, node, p.key, static_cast<std::int64_t>(p.lo), static_cast<std::int64_t>(p.hi)));
    case ParamType::Real:
      return format_number(read_real(rep, node, p.key, RealRange{p.lo, p.hi}));
    case ParamType::Boolean:
      return read_bool(rep, node, p.key) ? "true" : "false";
    case ParamType::Choice: {
      const std::vector<std::string_view> allowed(p.choices.begin(), p.choices.end());
      return read_choice(rep, node, p.key, allowed);
    }
  }
  return {};
}

// The plug-ins' own keys directly under `auction:`, then the sections `auction.<name>` of
// every registered method and planner (any may be present, so that a study can switch methods
// with --set): each present key read by its schema.
void read_method_params(const Section& auction_section, AuctionDef& auction) {
  for (const ParamSpec* p : own_auction_params()) {
    const std::string key = p->key.substr(p->key.find('.') + 1);  // "auction.<key>"
    if (auction_section.has(key.c_str()))
      auction.params[p->key] = read_param(auction_section.reporter(), auction_section.at(key.c_str()), *p);
  }
  for (const MethodSection& m : method_sections()) {
    const std::string name(m.method);
    const Section ms = section(auction_section, name.c_str());
    for (const ParamSpec* p : m.params) {
      const std::string key = p->key.substr(m.path.size() + 1);
      if (ms.has(key.c_str())) auction.params[p->key] = read_param(ms.reporter(), ms.at(key.c_str()), *p);
    }
  }
}

void read_auction(const Section& top, ScenarioDef& def) {
  const Section a = section(top, "auction");
  AuctionDef& auction = def.auction;
  auction.period = a.integer("period", 1, 100000, auction.period);
  auction.method = a.choice("method", names_of(allocation::methods()), allocation::methods().default_name());
  auction.reward = a.real("reward", RealRange{0.0, kMaxReward, true, false}, auction.reward);
  auction.alpha = a.real("alpha", RealRange{0.0, 1.0, true, true}, auction.alpha);
  read_tree_shape(a, auction);
  auction.tree = a.choice("tree", {"euclidean", "coupled"}, auction.tree);
  auction.bundles = a.integer("bundles", 1, 1000000, auction.bundles);
  auction.beta = a.real("beta", RealRange{0.0, kInf}, auction.beta);
  auction.gamma = a.real("gamma", RealRange{0.0, kInf}, auction.gamma);
  auction.solver = a.choice("solver", names_of(allocation::solvers()), allocation::solvers().default_name());
  if (a.has("solve_budget"))
    auction.solve_budget = read_int(a.reporter(), a.at("solve_budget"), a.path("solve_budget"), 0, kMaxSolveBudget);
  auction.solve_time_ms = a.real("solve_time_ms", RealRange{0.0, kMaxSolveTimeMs}, auction.solve_time_ms);
  auction.solve_gap = a.real("solve_gap", RealRange{0.0, 1.0}, auction.solve_gap);
  auction.planner = a.choice("planner", names_of(planning::planners()), planning::planners().default_name());
  auction.idle = a.choice("idle", {"work", "wait"}, auction.idle);
  auction.keep_target = a.boolean("keep_target", auction.keep_target);
  read_method_params(a, auction);
}

void read_render(const Section& top, ScenarioDef& def) {
  const Section r = section(top, "render");
  RenderDef& render = def.render;
  if (r.has("snapshots")) {
    const YAML::Node snaps = r.at("snapshots");
    require_list(r.reporter(), snaps, "render.snapshots", 0, 100000);
    for (std::size_t i = 0; i < snaps.size(); ++i)
      render.snapshots.push_back(
          read_int(r.reporter(), snaps[i], "render.snapshots[" + std::to_string(i) + "]", 0, kMaxSteps));
  }
  render.video = r.boolean("video", render.video);
  render.scale = r.integer("scale", 1, 16, render.scale);
  render.every = r.integer("every", 1, kMaxSteps, render.every);
  render.fps = r.integer("fps", 1, 240, render.fps);
  render.step_counter = r.boolean("step_counter", render.step_counter);
  render.legend = r.boolean("legend", render.legend);
  render.highlight = r.integer("highlight", 0, kMaxSteps, render.highlight);
}

}  // namespace

ScenarioDef read_scenario_def(const Reporter& rep, const YAML::Node& root, const std::string& source,
                              ScenarioNodes& nodes) {
  nodes.root.reset(root);
  const Section top(rep, root, "");
  ScenarioDef def;
  read_top(top, source, def);
  read_map(top, source, def, nodes);
  read_agents(top, def, nodes);
  read_tasks(top, def, nodes);
  read_mission(top, def);
  read_auction(top, def);
  read_render(top, def);
  return def;
}

}  // namespace mrta::io
