#pragma once
// The two halves of loading a scenario: YAML into ScenarioDef, then checks against the map.
#include "yaml_reader.hpp"

#include "mrta/core/grid_map.hpp"
#include "mrta/core/map_change.hpp"
#include "mrta/core/scenario_def.hpp"

#include <string>
#include <vector>

namespace mrta::io {

/// The nodes that the map checks report errors at.
struct ScenarioNodes {
  YAML::Node root;
  YAML::Node image;                 ///< map.image
  YAML::Node initial;               ///< tasks.initial, undefined when absent
  std::vector<YAML::Node> agents;   ///< one per agent start
  std::vector<YAML::Node> points;   ///< one per explicit task
  std::vector<YAML::Node> events;   ///< one per map event
  std::vector<YAML::Node> changes;  ///< per map event: its image, block or clear value
};

/// Reads map.events and map.sensing (docs/scenarios.md, "Map events") of the section `map`;
/// the checks against the map and the mission come with check_map_events.
void read_map_events(const Section& map, const std::string& source, ScenarioDef& def, ScenarioNodes& nodes);

/// Checks the events against the map and the mission (images of the map's size, rectangles
/// on the map, steps before max_steps, no start buried) and resolves them in time order;
/// `inflated` is `map` inflated by map.agent_radius.
std::vector<MapChange> check_map_events(const Reporter& rep, const ScenarioDef& def, const ScenarioNodes& nodes,
                                        const GridMap& map, const GridMap& inflated);

/// Reads every key of the document (keys already checked) into a ScenarioDef with
/// map.image resolved against the folder of `source`, and notes the nodes in `nodes`.
ScenarioDef read_scenario_def(const Reporter& rep, const YAML::Node& root, const std::string& source,
                              ScenarioNodes& nodes);

/// A scenario's map as loaded and inflated by map.agent_radius.
struct CheckedMap {
  GridMap map;
  GridMap inflated;
};

/// Loads the map and checks the scenario against it: free cells exist, starts and explicit
/// tasks lie on free cells of the map inflated by map.agent_radius, and explicit tasks are
/// reachable from an agent (unless tasks.allow_unreachable). Returns the map and its inflation.
CheckedMap check_against_map(const Reporter& rep, const ScenarioDef& def, const ScenarioNodes& nodes,
                             StopToken stop = {});

}  // namespace mrta::io
