#pragma once
// Scenario YAML (docs/scenarios.md) into ScenarioDef, validated against its map.
#include "mrta/core/grid_map.hpp"
#include "mrta/core/map_change.hpp"
#include "mrta/core/scenario_def.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mrta::io {

/// A validated scenario, its map and the map inflated at the agents' radius.
struct Scenario {
  ScenarioDef def;
  GridMap map;
  /// The map inflated by def.map.agent_radius (mrta::inflate), made once while loading.
  std::shared_ptr<const GridMap> inflated;
  std::vector<MapChange> map_changes;  ///< map.events resolved against the map, time order
};

/// Loads, overrides and validates a scenario file. `overrides` are "key.path=value" strings
/// (the command line's --set), the value parsed as YAML ("6", "[1, 2]", "name").
/// Plug-ins a scenario does not name are their registries' defaults, written into `def`.
/// Throws mrta::InputError "FILE:LINE:COL: what is wrong" for: YAML syntax, unknown keys
/// (with a did-you-mean), wrong types, out-of-range values, a missing or bad map, a start or an
/// explicit task off the map, in an obstacle or unreachable from every agent.
/// A request on `stop` ends the load (its longest step, inflating a large map) with
/// mrta::Interrupted.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {}, StopToken stop = {});

/// The same from text; `source` names it in messages and anchors relative map paths.
Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides = {}, StopToken stop = {});

/// True for a common key of `auction:` (a key path such as "auction.reward" that AuctionDef
/// holds in a typed field); every other registered parameter is a plug-in's own, kept in
/// AuctionDef::params (docs/extending.md).
bool is_common_auction_key(const std::string& key);

}  // namespace mrta::io
