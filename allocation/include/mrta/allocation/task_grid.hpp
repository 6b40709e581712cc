#pragma once
// A bucket grid over one round's announced tasks, searched in rings outwards from a point:
// the tasks nearest a point by Euclidean distance without comparing it with every task.
#include "mrta/core/geometry.hpp"
#include "mrta/core/task.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace mrta::allocation {

/// Announced tasks above which the nearest-task searches (the Euclidean lists and the coupled
/// tree's queues) use a TaskGrid instead of looking at every task; below it the plain scan is
/// as fast.
inline constexpr std::size_t kGridSearchAbove = 256;

/// The tasks' bounding box cut into square buckets of about two tasks each (O(tasks) buckets
/// even when the tasks lie on a line).
class TaskGrid {
 public:
  /// Buckets `tasks` (their indices); `tasks` may be empty.
  void build(const std::vector<TaskInfo>& tasks);

  /// A search from one point: ring 0 is the point's bucket, ring r the buckets at Chebyshev
  /// distance r from it. After each ring, every task not yet visited lies at least reach()
  /// from the point.
  class Rings {
   public:
    /// Visits (calls `visit(task index)` for) every task of the next ring that lies on the
    /// grid; false when every bucket had been visited already.
    template <class Visit>
    bool next(Visit&& visit);
    /// A lower bound on the distance from the point to every task not yet visited (the
    /// point's distance to the nearest side of the searched square with buckets beyond it);
    /// infinity once every bucket is visited.
    double reach() const;
    /// True once every bucket is visited.
    bool done() const { return done_; }

   private:
    friend class TaskGrid;

    const TaskGrid* grid_ = nullptr;
    Vec2 p_ = Vec2::Zero();
    int cx_ = 0, cy_ = 0;
    int r_ = -1;  ///< last ring visited
    bool done_ = false;
  };

  /// A ring search from `p` (the grid must outlive it).
  Rings rings_from(const Vec2& p) const;

 private:
  std::pair<int, int> bucket_of(const Vec2& p) const;
  /// Visits the tasks of buckets bx0..bx1 of row `by` that lie on the grid.
  template <class Visit>
  void visit_row(int bx0, int bx1, int by, Visit& visit) const;

  double x0_ = 0, y0_ = 0, side_ = 1;
  int gx_ = 1, gy_ = 1;
  std::vector<std::int32_t> bucket_start_, bucket_tasks_;
};

template <class Visit>
void TaskGrid::visit_row(int bx0, int bx1, int by, Visit& visit) const {
  if (by < 0 || by >= gy_) return;
  for (int bx = std::max(bx0, 0); bx <= std::min(bx1, gx_ - 1); ++bx) {
    const std::size_t b = static_cast<std::size_t>(by) * static_cast<std::size_t>(gx_) + static_cast<std::size_t>(bx);
    for (std::int32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k)
      visit(bucket_tasks_[static_cast<std::size_t>(k)]);
  }
}

template <class Visit>
bool TaskGrid::Rings::next(Visit&& visit) {
  if (done_) return false;
  const TaskGrid& g = *grid_;
  const int r = ++r_;
  if (r == 0) {
    g.visit_row(cx_, cx_, cy_, visit);
  } else {  // the ring's top and bottom rows, then its two sides between them
    g.visit_row(cx_ - r, cx_ + r, cy_ - r, visit);
    g.visit_row(cx_ - r, cx_ + r, cy_ + r, visit);
    for (int by = std::max(cy_ - r + 1, 0); by <= std::min(cy_ + r - 1, g.gy_ - 1); ++by) {
      g.visit_row(cx_ - r, cx_ - r, by, visit);
      g.visit_row(cx_ + r, cx_ + r, by, visit);
    }
  }
  done_ = cx_ - r <= 0 && cy_ - r <= 0 && cx_ + r >= g.gx_ - 1 && cy_ + r >= g.gy_ - 1;
  return true;
}

}  // namespace mrta::allocation
