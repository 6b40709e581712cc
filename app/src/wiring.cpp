#include "mrta/app/wiring.hpp"

#include "mrta/allocation/methods.hpp"
#include "mrta/planning/field_store.hpp"
#include "mrta/planning/planners.hpp"
#include "mrta/planning/stoppable_travel_cost.hpp"

namespace mrta::app {

SharedMaps share_maps(const GridMap& map, double agent_radius, StopToken stop) {
  SharedMaps m;
  m.map = std::make_shared<const GridMap>(map);
  m.inflated = std::make_shared<const GridMap>(inflate(map, agent_radius, stop));
  return m;
}

SharedMaps share_maps(const io::Scenario& scenario, StopToken stop) {
  SharedMaps m;
  if (scenario.inflated) {  // inflated once, as the scenario loaded
    m.map = std::make_shared<const GridMap>(scenario.map);
    m.inflated = scenario.inflated;
  } else {
    m = share_maps(scenario.map, scenario.def.map.agent_radius, stop);
  }
  m.changes = scenario.map_changes;
  return m;
}

std::unique_ptr<sim::Simulation> make_simulation(const ScenarioDef& def, const SharedMaps& maps, std::uint64_t seed,
                                                 StageClock* clock, const std::string& engine_planner, StopToken stop,
                                                 int threads) {
  sim::SimulationParts parts;
  parts.map = maps.map;
  parts.inflated = maps.inflated;
  parts.map_changes = maps.changes;
  MethodContext context;
  context.auction = &def.auction;
  context.agents = static_cast<int>(def.agents.size());
  // Every planner polls the stop request before a query: a bid on a large map can spend
  // seconds building distance fields, and an interrupt must not wait for it.
  // One store of distance fields for the run, shared by every planner on the inflated map
  // (the agents' and the engine's, until a map change moves one to another map): a field
  // is a pure function of (map, goal), built once and charged to each planner as its own.
  planning::PlannerShared shared;
  if (maps.share_fields) shared.fields = std::make_shared<planning::FieldStore>(maps.inflated);
  context.cost_model = [planner = def.auction.planner, map = maps.inflated, params = def.auction.params, shared, stop] {
    return std::make_unique<planning::StoppableTravelCost>(planning::make_travel_cost(planner, map, params, shared),
                                                           stop);
  };
  context.clock = clock;
  context.stop = stop;
  context.threads = threads;
  parts.method = allocation::methods().at(def.auction.method).make(context);
  parts.planner_factory = [engine_planner, shared,
                           stop](std::shared_ptr<const GridMap> map) -> std::unique_ptr<TravelCost> {
    return std::make_unique<planning::StoppableTravelCost>(
        planning::make_travel_cost(engine_planner, std::move(map), {}, shared), stop);
  };
  return std::make_unique<sim::Simulation>(def, seed, std::move(parts));
}

}  // namespace mrta::app
