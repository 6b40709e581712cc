#pragma once
// The app's Simulation on a hand-made map, as the scenario tests build it.
#include "mrta/app/wiring.hpp"
#include "mrta/core/map_change.hpp"
#include "mrta/io/scenario_loader.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace mrta::testing {

/// The app's Simulation for `def` on `map`, its map events resolved on that map; the engine
/// executes bundles with `engine_planner`.
inline std::unique_ptr<sim::Simulation> make_sim(const ScenarioDef& def, const GridMap& map, std::uint64_t seed = 1,
                                                 const std::string& engine_planner = "field") {
  app::SharedMaps maps = app::share_maps(map, def.map.agent_radius);
  maps.changes = resolve_map_events(map, def.map.events, {});
  return app::make_simulation(def, maps, seed, nullptr, engine_planner);
}

}  // namespace mrta::testing
