#pragma once
// The registry of path planners: TravelCost backends by name.
#include "mrta/core/grid_map.hpp"
#include "mrta/core/registry.hpp"
#include "mrta/core/travel_cost.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace mrta::planning {

/// A planner's parameters as a scenario wrote them, by key (AuctionDef::params, already
/// checked against the planner's registered schema); absent keys take the schema's default.
using PlannerParams = std::map<std::string, std::string>;
class FieldStore;
/// What the planners of one run may share (each part optional): a planner uses a part only
/// when it fits, e.g. a field planner uses `fields` only when it plans on the store's own map.
struct PlannerShared {
  std::shared_ptr<FieldStore> fields;  ///< the run's distance fields of one map
};
/// Builds a TravelCost on an already inflated map.
using PlannerFactory = std::function<std::unique_ptr<TravelCost>(std::shared_ptr<const GridMap>, const PlannerParams&,
                                                                 const PlannerShared&)>;
/// One registered planner.
using PlannerEntry = PlugEntry<PlannerFactory>;
/// Every registered planner, in registration order (immutable).
const Registry<PlannerFactory>& planners();

/// A registered planner (empty name: the default) on an inflated map with its parameters
/// (defaults where absent) and what it may share with the run's other planners; throws
/// std::invalid_argument for a null map or an unknown name (listing the registered ones).
std::unique_ptr<TravelCost> make_travel_cost(const std::string& name, std::shared_ptr<const GridMap> map,
                                             const PlannerParams& params = {}, const PlannerShared& shared = {});

}  // namespace mrta::planning
