#pragma once
// The coupled candidate tree's neighbour order (docs/method.md, "Coupled tree"): each task's
// other open tasks by increasing true path cost, produced lazily and best-first. A task not
// yet priced is ranked by its Euclidean distance, a lower bound on its path cost; it is priced
// (from the segment cache, or by one planner call) only when it reaches the front.
#include "mrta/allocation/segment_cache.hpp"
#include "mrta/allocation/task_grid.hpp"
#include "mrta/core/geometry.hpp"
#include "mrta/core/task.hpp"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace mrta::allocation {

/// Per-round, per-agent lazy nearest-by-cost lists over the announced tasks.
class CostNeighbours {
 public:
  /// (task index, true path cost) of one listed neighbour.
  using Neighbour = std::pair<std::int32_t, double>;

  /// Starts a round over `tasks` from the agent at `root`; `cache` must have begun the round
  /// for that agent. `tasks` and `cache` must outlive every at() call of the round.
  void reset(const std::vector<TaskInfo>& tasks, const Vec2& root, SegmentCache& cache);
  /// The k-th nearest task (0-based) of task index `row` by true path cost from its cell, or
  /// of the agent when `row` is the task count (cost as SegmentCache::from_agent prices it);
  /// null when fewer than k + 1 other tasks are reachable. Order: cost, then task id.
  const Neighbour* at(std::size_t row, std::size_t k);

 private:
  /// A task waiting in a row's queue: `key` is its exact cost when `exact`, else a lower bound.
  struct Pending {
    double key = 0.0;
    std::int32_t task = 0;
    bool exact = false;
  };
  struct Row {
    bool started = false;
    std::vector<Neighbour> listed;  ///< emitted, in exact order
    std::vector<Pending> queue;     ///< min-heap on (key, task id)
    /// Above kGridSearchAbove tasks: the grid search that feeds the queue ring by ring, so that a
    /// row holds the tasks near it rather than every task.
    std::optional<TaskGrid::Rings> rings;
  };

  void start(std::size_t row);
  /// Queues the next rings of a grid-fed row until its front is nearer than every task not
  /// yet queued, so that the front is the same as if every task were queued.
  void feed(std::size_t row);
  bool later(const Pending& a, const Pending& b) const;

  const std::vector<TaskInfo>* tasks_ = nullptr;
  SegmentCache* cache_ = nullptr;
  Vec2 root_ = Vec2::Zero();
  std::vector<Row> rows_;
  bool grid_ = false;
  TaskGrid grid_tasks_;
};

}  // namespace mrta::allocation
