#pragma once
// The plug point for path costs: allocation and the engine see travel only through this.
#include "mrta/core/geometry.hpp"
#include "mrta/core/map_change.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace mrta {

/// Outcome of a path query, like OMPL's PlannerStatus.
enum class PlanStatus {
  Exact,         ///< a path was found; cost is its exact octile cost
  Unreachable,   ///< both cells are free but no path joins them
  InvalidStart,  ///< the start cell is off the map or blocked
  InvalidGoal,   ///< the goal cell is off the map or blocked
};

/// Cost of a query; `cost` is meaningful only when `ok()` (it is 0 otherwise, never infinity).
struct CostResult {
  PlanStatus status = PlanStatus::Unreachable;
  double cost = 0.0;
  bool ok() const { return status == PlanStatus::Exact; }
};

/// A planned path: its status, octile cost and the cells from start to goal inclusive.
struct PlanResult {
  PlanStatus status = PlanStatus::Unreachable;
  double cost = 0.0;
  std::vector<Cell> path;
  bool ok() const { return status == PlanStatus::Exact; }
};

/// Work counters of a TravelCost, cumulative since construction.
struct PlannerStats {
  std::uint64_t searches = 0;        ///< graph searches run (A* queries or distance fields built)
  std::uint64_t expanded_cells = 0;  ///< cells popped from the open list over all searches
  std::uint64_t queries = 0;         ///< cost() and plan() calls answered
  std::uint64_t repairs = 0;         ///< cached searches brought up to date after a map change
};

/// Exact grid travel cost on one (inflated) map: 8-connected, 1 per orthogonal and sqrt(2)
/// per diagonal move, no corner cutting. Implementations: the registered planners
/// (engine/planning, `make_travel_cost`; `mrtasim methods` lists them). Not thread-safe: one
/// instance per agent or thread.
class TravelCost {
 public:
  virtual ~TravelCost() = default;
  /// Cost from one cell to another.
  virtual CostResult cost(Cell from, Cell to) = 0;
  /// Cost and cell path from one cell to another.
  virtual PlanResult plan(Cell from, Cell to) = 0;
  /// True when cost(from, to) would be answered without a new search.
  virtual bool cached(Cell from, Cell to) const = 0;
  /// Drops any cached search towards `goal` (a task that has left the pool).
  virtual void release(Cell goal) = 0;
  /// Moves to a changed map. Afterwards every answer, cached or not, equals that of a new
  /// instance built on `update.map`.
  virtual void update_map(const MapUpdate& update) = 0;
  /// Work counters.
  virtual const PlannerStats& stats() const = 0;
};

}  // namespace mrta
