#include "mrta/planning/travel_cost_factory.hpp"

#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"

#include <stdexcept>

namespace mrta::planning {

std::unique_ptr<TravelCost> make_travel_cost(const std::string& name, std::shared_ptr<const GridMap> map) {
  if (!map) throw std::invalid_argument("make_travel_cost: null map");
  if (name == "astar") return std::make_unique<AStarTravelCost>(std::move(map));
  if (name == "field") return std::make_unique<FieldTravelCost>(std::move(map));
  std::string known;
  for (const std::string& n : travel_cost_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
}

std::vector<std::string> travel_cost_names() { return {"astar", "field"}; }

}  // namespace mrta::planning
