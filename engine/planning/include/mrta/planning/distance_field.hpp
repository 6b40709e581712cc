#pragma once
// The "field" TravelCost: one Dijkstra search from a goal to every cell, reused for every
// query to that goal. The paper (Sec. "Bundle Cost Estimation") caches task-to-task path
// segments because their cost is the same in every bundle; a field per task goal serves all
// segments ending at that task with one search, since the static map never changes.
#include "mrta/planning/grid_graph.hpp"

#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace mrta::planning {

/// The three ring buckets of a field build and the marks of a repair, reused between
/// builds and repairs to keep their capacity.
struct FieldScratch {
  std::vector<std::uint32_t> buckets[3];
  std::vector<std::uint8_t> marks;      ///< per cell: 1 touched by the change, 2 relabelled
  std::vector<std::uint32_t> touched;   ///< changed cells and their neighbours
  std::vector<std::uint32_t> affected;  ///< cells whose old label lost its support
};

/// Exact move counts from every cell to one goal. The search runs in the field's own storage:
/// 4 bytes per cell (two 16-bit counts), or 8 when a count does not fit in 16 bits (a path of
/// 65535 or more moves of one kind, only possible on very large maps).
class DistanceField {
 public:
  /// Builds the field of `goal` (none reached when it is blocked) by Dijkstra with a bucket queue.
  DistanceField(const GridGraph& graph, Cell goal, FieldScratch& scratch);

  /// The goal cell.
  Cell goal() const { return goal_; }
  /// Brings the field from graph `before` to graph `after` (the same map size) after the cells
  /// `changed` flipped: a dynamic Dijkstra repair (docs/method.md, "Field repair") that
  /// relabels only cells whose optimal path the change can alter, falling back to a new build
  /// when the goal was blocked or a count outgrows the storage. Afterwards every label equals
  /// that of a field built on `after`. Returns the cells expanded.
  std::uint64_t repair(const GridGraph& before, const GridGraph& after, const std::vector<Cell>& changed,
                       FieldScratch& scratch);
  /// Move counts of the optimal path from cell index i to the goal; nullopt when unreachable.
  std::optional<MoveCount> moves(std::uint32_t i) const;
  /// Optimal cell path from a cell to the goal, found by descending the field; empty when
  /// `from` cannot reach the goal.
  std::vector<Cell> descend(const GridGraph& graph, Cell from) const;
  /// Cells expanded by the build (the goal's component).
  std::uint64_t expanded() const { return expanded_; }
  /// Bytes held by the field's per-cell storage.
  std::size_t memory_bytes() const;

 private:
  void build(const GridGraph& graph, FieldScratch& scratch);

  Cell goal_;
  std::uint64_t expanded_ = 0;
  std::vector<std::uint32_t> narrow_;  ///< orthogonal | diagonal << 16, all ones when unreached
  std::vector<std::uint64_t> wide_;    ///< orthogonal | diagonal << 32; used when narrow_ overflowed
};

class AStarTravelCost;
class FieldStore;

/// TravelCost "field": a distance field per goal cell, built on first use and kept until
/// release(goal). cost(from, to) reads the field of `to` at `from`.
///
/// With a memory budget the fields are a least-recently-used cache: once the fields kept
/// would hold more than `memory_budget` bytes (DistanceField::memory_bytes), the fields used
/// longest ago are dropped, and built again when a query needs them. When not even one field
/// fits, queries are answered by A* instead. Costs are the same either way; only the work
/// counters (stats) show the difference.
///
/// With a FieldStore the planner takes its fields from the store instead of building them,
/// and keeps shared pointers to them in its cache. Its stats and its budget are charged as
/// if it had built each field itself, so every answer, counter and eviction is the same with
/// or without a store. A map change (update_map) leaves the store: the planner repairs
/// private copies of the fields it holds and builds its own from then on.
class FieldTravelCost : public TravelCost {
 public:
  /// A field planner on an already inflated map; `memory_budget` bytes of fields at most,
  /// 0: no limit; `store` (optional) must be a store of this very map instance.
  explicit FieldTravelCost(std::shared_ptr<const GridMap> map, std::size_t memory_budget = 0,
                           std::shared_ptr<FieldStore> store = nullptr);
  ~FieldTravelCost() override;

  /// Reads the field of `to` at `from`, building that field first if it is not cached.
  CostResult cost(Cell from, Cell to) override;
  /// As cost(), with the path found by descending the field from `from`.
  PlanResult plan(Cell from, Cell to) override;
  /// True when the field of `to` is cached or the map alone answers.
  bool cached(Cell from, Cell to) const override;
  /// Drops the field of `goal`, if any.
  void release(Cell goal) override;
  /// Repairs every cached field for the new map (DistanceField::repair).
  void update_map(const MapUpdate& update) override;
  /// Fields built, cells they expanded, and queries since construction.
  const PlannerStats& stats() const override { return stats_; }

  /// Number of fields currently cached.
  std::size_t field_count() const { return fields_.size(); }
  /// Bytes held by all cached fields (never above a non-zero budget).
  std::size_t memory_bytes() const { return bytes_; }
  /// The most bytes the cached fields ever held.
  std::size_t peak_memory_bytes() const { return peak_bytes_; }
  /// Fields dropped to stay within the budget.
  std::uint64_t evictions() const { return evictions_; }
  /// The budget in bytes; 0: none.
  std::size_t memory_budget() const { return budget_; }
  /// True while fields come from a store (until the first map change).
  bool shares_fields() const { return store_ != nullptr; }

 private:
  struct Cached {
    std::shared_ptr<const DistanceField> field;  // what queries read
    std::shared_ptr<DistanceField> own;          // the same field when private (repairable); null when shared
    std::list<std::uint32_t>::iterator use;      // its place in uses_
  };
  // The field of `goal`, cached or built (and cached within the budget); null when no field
  // fits the budget, so that the query goes to A*.
  const DistanceField* field(Cell goal);
  std::shared_ptr<const DistanceField> build(Cell goal, std::shared_ptr<DistanceField>& own);
  void evict_to(std::size_t bytes);  // drops least recently used fields until <= bytes are held
  AStarTravelCost& astar();

  std::shared_ptr<const GridMap> map_;      // the map graph_ is built on, for the fallback A*
  std::shared_ptr<const GridGraph> graph_;  // the store's while sharing, else the planner's own
  std::shared_ptr<FieldStore> store_;       // null: private fields
  FieldScratch scratch_;
  std::unordered_map<std::uint32_t, Cached> fields_;
  std::list<std::uint32_t> uses_;  // cached goals, most recently used first
  std::size_t budget_ = 0;
  std::size_t bytes_ = 0;
  std::size_t peak_bytes_ = 0;
  std::uint64_t evictions_ = 0;
  bool fields_fit_ = true;  // false once one field outgrew the budget: A* answers from then on
  std::unique_ptr<AStarTravelCost> astar_;
  std::shared_ptr<const DistanceField> transient_;  // a field too big to keep, for the query that built it
  PlannerStats stats_;
};

}  // namespace mrta::planning
