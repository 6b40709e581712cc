#pragma once
// The "field" TravelCost: one Dijkstra search from a goal to every cell, reused for every
// query to that goal. The paper (Sec. "Bundle Cost Estimation") caches task-to-task path
// segments because their cost is the same in every bundle; a field per task goal serves all
// segments ending at that task with one search, since the static map never changes.
#include "mrta/planning/grid_graph.hpp"
#include "mrta/planning/zeroed_array.hpp"

#include <atomic>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

namespace mrta::planning {

/// The marks of a repair, reused between repairs to keep their capacity.
struct FieldScratch {
  std::vector<std::uint8_t> marks;      ///< per cell: 1 touched by the change, 2 relabelled
  std::vector<std::uint32_t> touched;   ///< changed cells and their neighbours
  std::vector<std::uint32_t> affected;  ///< cells whose old label lost its support
};

/// Exact move counts from every cell to one goal. The search runs in the field's own storage:
/// 4 bytes per cell (two 16-bit counts), or 8 when a count does not fit in 16 bits (a path of
/// 65535 or more moves of one kind, only possible on very large maps). The storage starts on
/// zeroed pages: only the pages of cells the search reached become resident.
///
/// A field is either built whole or grown lazily (docs/method.md, "Lazy fields"): a lazy
/// field keeps its Dijkstra frontier and settles cells bucket by bucket only as far as the
/// cells read so far need, so a goal whose queries all come from nearby settles a small disc of
/// a large map. Reads are thread-safe: the search grows under the field's lock, and a complete
/// field is read without it. Every label read equals that of a whole build.
class DistanceField {
 public:
  /// Tag of the lazy constructor.
  struct Lazy {};
  /// What one read found: the label of the cell and the work it needed.
  struct Reading {
    std::optional<MoveCount> moves;  ///< nullopt when the cell cannot reach the goal
    /// Cells a search from the goal expands before this label is final: those of every bucket
    /// (integer part of the cost) below the cell's, or the whole component when unreachable. It
    /// depends only on the map, the goal and the cell, never on the reads before.
    std::uint64_t expanded = 0;
  };

  /// Builds the whole field of `goal` (none reached when it is blocked) by Dijkstra with a
  /// bucket queue.
  DistanceField(const GridGraph& graph, Cell goal);
  /// Starts the field of `goal` lazily: only the goal is settled until cells are read.
  DistanceField(const GridGraph& graph, Cell goal, Lazy);
  DistanceField(const DistanceField& other);
  DistanceField& operator=(const DistanceField&) = delete;

  /// The goal cell.
  Cell goal() const { return goal_; }
  /// Brings the field from graph `before` to graph `after` (the same map size) after the cells
  /// `changed` flipped: a dynamic Dijkstra repair (docs/method.md, "Field repair") that
  /// relabels only cells whose optimal path the change can alter, falling back to a new build
  /// when the goal was blocked or a count outgrows the storage. Afterwards every label equals
  /// that of a field built on `after`. A field still growing lazily starts again on `after`
  /// instead. Returns the cells expanded.
  std::uint64_t repair(const GridGraph& before, const GridGraph& after, const std::vector<Cell>& changed,
                       FieldScratch& scratch);
  /// The label of cell index i on `graph` (the graph the field was made on or last repaired
  /// to), growing a lazy field as far as that label needs.
  Reading read(const GridGraph& graph, std::uint32_t i) const;
  /// Move counts of the optimal path from cell index i to the goal; nullopt when unreachable.
  /// The field must be complete (built whole, or grown to the end by complete()).
  std::optional<MoveCount> moves(std::uint32_t i) const;
  /// Grows a lazy field to its end; afterwards moves() answers every cell.
  void complete(const GridGraph& graph) const;
  /// True when every label is final.
  bool is_complete() const { return complete_.load(std::memory_order_acquire); }
  /// Optimal cell path from a cell to the goal, found by descending the field; empty when
  /// `from` cannot reach the goal.
  std::vector<Cell> descend(const GridGraph& graph, Cell from) const;
  /// Cells expanded so far: by the build (the goal's component) when complete.
  std::uint64_t expanded() const;
  /// Bytes held by the field's per-cell storage.
  std::size_t memory_bytes() const { return bytes_.load(std::memory_order_acquire); }

 private:
  void build(const GridGraph& graph);                            // the whole field: start() grown to its end
  void start(const GridGraph& graph);                            // a lazy search settled up to the goal only
  void grow(const GridGraph& graph, std::uint32_t until) const;  // mutex_ held (or not yet shared)
  void finish() const;                                           // marks it complete, frees the frontier
  std::size_t memory_size() const;                               // bytes of the label storage
  std::optional<MoveCount> stored(std::uint32_t i) const;        // the label as stored, final or not
  Reading label(std::uint32_t i) const;                          // a final label, with its charge
  std::vector<Cell> walk_down(const GridGraph& graph, Cell from) const;

  Cell goal_;
  mutable std::mutex mutex_;  // guards the growing search below
  mutable std::atomic<bool> complete_{false};
  mutable std::atomic<std::size_t> bytes_{0};
  bool charges_ = true;  // reads report their work (false after a repair, which reports its own)
  mutable std::uint64_t expanded_ = 0;
  mutable std::uint64_t next_ = 0;                  // the next bucket to expand
  mutable std::vector<std::uint64_t> done_;         // done_[k]: cells expanded in buckets below k
  mutable std::vector<std::uint32_t> frontier_[3];  // the ring of buckets of a growing search
  // Labels, stored plus one (0: unreached; see distance_field.cpp), on zeroed pages.
  mutable ZeroedArray<std::uint32_t> narrow_;  ///< orthogonal | diagonal << 16, all ones when unreached
  mutable ZeroedArray<std::uint64_t> wide_;    ///< orthogonal | diagonal << 32; used when narrow_ overflowed
};

class AStarTravelCost;
class FieldStore;

/// TravelCost "field": a distance field per goal cell, started on first use and kept until
/// release(goal). cost(from, to) reads the field of `to` at `from`, growing it lazily as far
/// as that read needs; the planner's expanded_cells count the cells its own reads needed
/// (DistanceField::Reading), whoever grew the field.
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
    std::size_t bytes = 0;                       // its memory_bytes() as charged to bytes_
    std::uint64_t charged = 0;                   // the most work a read of it reported
  };
  // The field of `goal`, cached or made (and cached within the budget); null when no field
  // fits the budget, so that the query goes to A*.
  Cached* field(Cell goal);
  // Reads cell `from` of a field and charges the work the read needed.
  DistanceField::Reading read(Cached& c, Cell from);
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
  Cached transient_;  // a field too big to keep, for the query that made it
  PlannerStats stats_;
};

}  // namespace mrta::planning
