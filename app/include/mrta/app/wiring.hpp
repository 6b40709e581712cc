#pragma once
// The one place that wires modules together: a Scenario in, a ready Simulation out.
#include "mrta/app/steady_clock.hpp"  // the clock callers hand to make_simulation
#include "mrta/core/bidder.hpp"
#include "mrta/core/stop_token.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "mrta/sim/simulation.hpp"

#include <memory>
#include <string>

namespace mrta::app {

/// A scenario's maps, loaded once and shared read-only by every run.
struct SharedMaps {
  std::shared_ptr<const GridMap> map;
  std::shared_ptr<const GridMap> inflated;
  std::vector<MapChange> changes;  ///< the scenario's map events, resolved (none: a static map)
  /// Each run's planners share one store of distance fields (planning::FieldStore); false:
  /// each builds its own. Outputs are the same bytes either way (docs/performance.md).
  bool share_fields = true;
};

/// An obstacle map and its inflation by `agent_radius`, map units.
SharedMaps share_maps(const GridMap& map, double agent_radius, StopToken stop = {});
/// The maps of a loaded scenario (the obstacle map and its inflation by the agent radius).
SharedMaps share_maps(const io::Scenario& scenario, StopToken stop = {});

/// A Simulation of one run: the configured allocation method (its onboard half per agent with
/// its own private cost model, and its coordinator side) and the engine's path planner, the
/// TravelCost named `engine_planner` (planning::make_travel_cost; empty: the registry's default,
/// which the app always uses).
/// The agents' halves run on `threads` threads (MethodContext::threads; never changes results).
std::unique_ptr<sim::Simulation> make_simulation(const ScenarioDef& def, const SharedMaps& maps, std::uint64_t seed,
                                                 StageClock* clock, const std::string& engine_planner = {},
                                                 StopToken stop = {}, int threads = 1);

}  // namespace mrta::app
