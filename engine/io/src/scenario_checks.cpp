// The scenario against its map: starts and explicit tasks must be usable by an agent body
// (docs/scenarios.md, docs/robustness.md).
#include "scenario_read.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/text_format.hpp"

#include <algorithm>

namespace mrta::io {

namespace {

std::string point_text(const Vec2& p) {
  std::string s = "(";  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that form
  s += format_number(p.x()) + ", " + format_number(p.y()) + ")";
  return s;
}

GridMap load_scenario_map(const Reporter& rep, const ScenarioDef& def, const ScenarioNodes& nodes) {
  GridMap map;
  try {
    map = load_map(def.map.image);
  } catch (const InputError& e) {
    rep.fail(nodes.image, std::string("cannot load map: ") + e.what());
  }
  if (map.free_count() == 0)
    rep.fail(nodes.image, "map " + def.map.image + " has no free cell (every cell is an obstacle)");
  return map;
}

// A position must lie on the map, outside obstacles and outside their inflation by the body.
void check_position(const Reporter& rep, const YAML::Node& node, const std::string& what, const Vec2& p,
                    const GridMap& map, const GridMap& inflated, double radius) {
  // Compared as doubles first: casting 1e300 to a cell would overflow.
  if (!(p.x() >= 0 && p.y() >= 0 && p.x() < map.width() && p.y() < map.height()))
    rep.fail(node, what + " " + point_text(p) + " is off the map (" + std::to_string(map.width()) + "x" +
                       std::to_string(map.height()) + " px)");
  const Cell c = cell_of(p);
  if (map.blocked(c)) rep.fail(node, what + " " + point_text(p) + " is in an obstacle");
  if (inflated.blocked(c))
    rep.fail(node,
             what + " " + point_text(p) + " is too close to an obstacle for map.agent_radius " + format_number(radius));
}

// Why a point the agents cannot reach at their radius is cut off, when the radius is the
// cause: at radius 0 the point shares a component with a start, so a passage narrower than
// the agent body closes the way. Empty when the map itself separates them.
std::string radius_cause(const GridMap& map, const ScenarioDef& def, const Vec2& p) {
  if (def.map.agent_radius <= 0) return {};
  std::vector<int> labels;
  label_components(map, labels);
  const int target = labels[map.index(cell_of(p))];
  for (std::size_t i = 0; i < def.agents.size(); ++i)
    if (labels[map.index(cell_of(def.agents[i].start))] == target)
      return " at map.agent_radius " + format_number(def.map.agent_radius) + ", though at radius 0 agents[" +
             std::to_string(i) + "] reaches it: a passage narrower than the agent body closes the way (lower " +
             "map.agent_radius or widen the passage)";
  return {};
}

}  // namespace

CheckedMap check_against_map(const Reporter& rep, const ScenarioDef& def, const ScenarioNodes& nodes, StopToken stop) {
  GridMap map = load_scenario_map(rep, def, nodes);
  GridMap inflated = inflate(map, def.map.agent_radius, stop);
  const double r = def.map.agent_radius;
  for (std::size_t i = 0; i < def.agents.size(); ++i)
    check_position(rep, nodes.agents[i], "agents[" + std::to_string(i) + "] start", def.agents[i].start, map, inflated,
                   r);
  for (std::size_t i = 0; i < def.tasks.points.size(); ++i)
    check_position(rep, nodes.points[i], "tasks.points[" + std::to_string(i) + "]", def.tasks.points[i], map, inflated,
                   r);

  std::vector<int> labels;
  const int count = label_components(inflated, labels);
  std::vector<char> reached(static_cast<std::size_t>(count), 0);
  for (const AgentDef& a : def.agents) reached[labels[inflated.index(cell_of(a.start))]] = 1;
  for (std::size_t i = 0; i < def.tasks.points.size() && !def.tasks.allow_unreachable; ++i)
    if (!reached[labels[inflated.index(cell_of(def.tasks.points[i]))]])
      rep.fail(nodes.points[i], "tasks.points[" + std::to_string(i) + "] " + point_text(def.tasks.points[i]) +
                                    " is unreachable from every agent" + radius_cause(map, def, def.tasks.points[i]) +
                                    " (tasks.allow_unreachable: true keeps it)");
  const bool any_reachable = std::any_of(labels.begin(), labels.end(), [&](int l) { return l >= 0 && reached[l]; });
  if (def.tasks.initial > 0 && !any_reachable)
    rep.fail(nodes.initial,
             "tasks.initial is " + std::to_string(def.tasks.initial) + " but no free cell is reachable from an agent");
  return {std::move(map), std::move(inflated)};
}

}  // namespace mrta::io
