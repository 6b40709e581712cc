// The registered planners: one line each in the list below, and the default (what a scenario
// without `auction.planner` uses, and the engine executes paths with). A planner's entry lives
// in its own file.
#include "mrta/planning/planners.hpp"

#include <stdexcept>

#define MRTA_PLANNERS(X) \
  X(astar)               \
  X(field)

namespace mrta::planning {

#define MRTA_DECLARE_ENTRY(name) PlannerEntry name##_planner_entry();
MRTA_PLANNERS(MRTA_DECLARE_ENTRY)
#undef MRTA_DECLARE_ENTRY

const Registry<PlannerFactory>& planners() {
#define MRTA_ENTRY_MAKER(name) &name##_planner_entry,
  static const auto registry = registry_of<PlannerFactory>("planner", {MRTA_PLANNERS(MRTA_ENTRY_MAKER)},
                                                           /* the default: */ &field_planner_entry);
#undef MRTA_ENTRY_MAKER
  return registry;
}

std::unique_ptr<TravelCost> make_travel_cost(const std::string& name, std::shared_ptr<const GridMap> map,
                                             const PlannerParams& params, const PlannerShared& shared) {
  if (!map) throw std::invalid_argument("make_travel_cost: null map");
  return planners().at(name).make(std::move(map), params, shared);
}

}  // namespace mrta::planning
