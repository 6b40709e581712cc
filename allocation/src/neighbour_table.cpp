// The nearest-task lists of the candidate tree. Both searches give the same list: the `keep`
// smallest of (distance, task id) over every other task, each distance computed as
// distance(task, other), so the grid search only decides which tasks to look at: it takes
// rings of buckets outwards (task_grid.hpp) until `keep` tasks are seen and the keep-th
// smallest distance is below the rings' reach by a margin that covers rounding, or until the
// rings cover the grid.
#include "mrta/allocation/neighbour_table.hpp"

#include <algorithm>
#include <cmath>

namespace mrta::allocation {

void sort_nearest_prefix(std::vector<Neighbour>& list, std::size_t keep, const std::vector<TaskInfo>& tasks) {
  auto nearer = [&tasks](const Neighbour& a, const Neighbour& b) {
    if (a.second != b.second) return a.second < b.second;
    return tasks[static_cast<std::size_t>(a.first)].id < tasks[static_cast<std::size_t>(b.first)].id;
  };
  keep = std::min(keep, list.size());
  std::partial_sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(keep), list.end(), nearer);
  list.resize(keep);
}

void NeighbourTable::build(const std::vector<TaskInfo>& tasks, std::size_t keep, bool grid) {
  const std::size_t n = tasks.size();
  keep_ = n == 0 ? 0 : std::min(keep, n - 1);
  entries_.resize(n * keep_);
  ready_.assign(n, 0);
  grid_ = grid;
  if (grid_ && keep_ > 0) grid_tasks_.build(tasks);
}

const Neighbour* NeighbourTable::row(std::size_t i, const std::vector<TaskInfo>& tasks) {
  if (!ready_[i] && keep_ > 0) {
    scratch_.clear();
    grid_ ? search_grid(i, tasks) : search_pairwise(i, tasks);
    sort_nearest_prefix(scratch_, keep_, tasks);
    std::copy(scratch_.begin(), scratch_.end(), entries_.begin() + static_cast<std::ptrdiff_t>(i * keep_));
    ready_[i] = 1;
  }
  return entries_.data() + i * keep_;
}

void NeighbourTable::search_pairwise(std::size_t i, const std::vector<TaskInfo>& tasks) {
  for (std::size_t j = 0; j < tasks.size(); ++j)
    if (j != i) scratch_.emplace_back(static_cast<std::int32_t>(j), distance(tasks[i].position, tasks[j].position));
}

void NeighbourTable::search_grid(std::size_t i, const std::vector<TaskInfo>& tasks) {
  const Vec2& p = tasks[i].position;
  TaskGrid::Rings rings = grid_tasks_.rings_from(p);
  const auto visit = [&](std::int32_t j) {
    if (static_cast<std::size_t>(j) != i)
      scratch_.emplace_back(j, distance(p, tasks[static_cast<std::size_t>(j)].position));
  };
  while (rings.next(visit)) {
    if (scratch_.size() < keep_) continue;
    kth_.resize(scratch_.size());
    std::transform(scratch_.begin(), scratch_.end(), kth_.begin(), [](const Neighbour& e) { return e.second; });
    std::nth_element(kth_.begin(), kth_.begin() + static_cast<std::ptrdiff_t>(keep_ - 1), kth_.end());
    if (kth_[keep_ - 1] < rings.reach() * (1.0 - 1e-9) - 1e-9) return;
  }
}

}  // namespace mrta::allocation
