// The nearest-task lists of the candidate tree. Both searches give the same list: the `keep`
// smallest of (distance, task id) over every other task, each distance computed as
// distance(task, other), so the grid search only decides which tasks to look at.
//
// The grid: the tasks' bounding box cut into square buckets holding about two tasks each.
// From a task's bucket, rings of buckets at Chebyshev distance 0, 1, 2, ... are searched;
// after ring r, every unseen task lies outside the square of buckets searched, at least
// `reach` away (the task's distance to the nearest side of that square with buckets beyond
// it). The search stops when `keep` tasks are seen and the keep-th smallest distance is
// below `reach` by a margin that covers rounding, or when the rings cover the grid.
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
  if (grid_ && keep_ > 0) make_grid(tasks);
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

std::pair<int, int> NeighbourTable::bucket_of(const Vec2& p) const {
  return {std::clamp(static_cast<int>((p.x() - x0_) / side_), 0, gx_ - 1),
          std::clamp(static_cast<int>((p.y() - y0_) / side_), 0, gy_ - 1)};
}

void NeighbourTable::make_grid(const std::vector<TaskInfo>& tasks) {
  const std::size_t n = tasks.size();
  double x1 = tasks[0].position.x(), y1 = tasks[0].position.y();
  x0_ = x1, y0_ = y1;
  for (const TaskInfo& t : tasks) {
    x0_ = std::min(x0_, t.position.x()), x1 = std::max(x1, t.position.x());
    y0_ = std::min(y0_, t.position.y()), y1 = std::max(y1, t.position.y());
  }
  // Square buckets, about two tasks each. A side of at least the box's longer side / n keeps
  // the grid to O(n) buckets when the box is thin (tasks on a line), and a point still gets
  // a positive side.
  const double nd = static_cast<double>(n);
  side_ = std::max({std::sqrt(2.0 * (x1 - x0_) * (y1 - y0_) / nd), (x1 - x0_) / nd, (y1 - y0_) / nd, 1e-9});
  gx_ = static_cast<int>(std::floor((x1 - x0_) / side_)) + 1;
  gy_ = static_cast<int>(std::floor((y1 - y0_) / side_)) + 1;
  // Counting sort of the task indices by bucket.
  const std::size_t buckets = static_cast<std::size_t>(gx_) * static_cast<std::size_t>(gy_);
  const auto index = [this](const Vec2& p) {
    const auto [bx, by] = bucket_of(p);
    return static_cast<std::size_t>(by) * static_cast<std::size_t>(gx_) + static_cast<std::size_t>(bx);
  };
  bucket_start_.assign(buckets + 1, 0);
  for (const TaskInfo& t : tasks) ++bucket_start_[index(t.position) + 1];
  for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  bucket_tasks_.resize(n);
  std::vector<std::int32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t j = 0; j < n; ++j)
    bucket_tasks_[static_cast<std::size_t>(fill[index(tasks[j].position)]++)] = static_cast<std::int32_t>(j);
}

void NeighbourTable::search_grid(std::size_t i, const std::vector<TaskInfo>& tasks) {
  const Vec2& p = tasks[i].position;
  const auto [cx, cy] = bucket_of(p);
  // Visits the buckets bx0..bx1 of row by that lie on the grid.
  const auto visit = [&](int bx0, int bx1, int by) {
    if (by < 0 || by >= gy_) return;
    for (int bx = std::max(bx0, 0); bx <= std::min(bx1, gx_ - 1); ++bx) {
      const std::size_t b = static_cast<std::size_t>(by) * static_cast<std::size_t>(gx_) + static_cast<std::size_t>(bx);
      for (std::int32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
        const auto j = static_cast<std::size_t>(bucket_tasks_[static_cast<std::size_t>(k)]);
        if (j != i) scratch_.emplace_back(static_cast<std::int32_t>(j), distance(p, tasks[j].position));
      }
    }
  };
  for (int r = 0;; ++r) {
    if (r == 0) {
      visit(cx, cx, cy);
    } else {  // the ring's top and bottom rows, then its two sides between them
      visit(cx - r, cx + r, cy - r);
      visit(cx - r, cx + r, cy + r);
      const int by0 = std::max(cy - r + 1, 0), by1 = std::min(cy + r - 1, gy_ - 1);
      for (int by = by0; by <= by1; ++by) visit(cx - r, cx - r, by), visit(cx + r, cx + r, by);
    }
    if (cx - r <= 0 && cy - r <= 0 && cx + r >= gx_ - 1 && cy + r >= gy_ - 1) return;  // every bucket seen
    if (scratch_.size() < keep_) continue;
    const double reach = std::min({cx - r > 0 ? p.x() - (x0_ + (cx - r) * side_) : HUGE_VAL,
                                   cx + r < gx_ - 1 ? x0_ + (cx + r + 1) * side_ - p.x() : HUGE_VAL,
                                   cy - r > 0 ? p.y() - (y0_ + (cy - r) * side_) : HUGE_VAL,
                                   cy + r < gy_ - 1 ? y0_ + (cy + r + 1) * side_ - p.y() : HUGE_VAL});
    kth_.resize(scratch_.size());
    std::transform(scratch_.begin(), scratch_.end(), kth_.begin(), [](const Neighbour& e) { return e.second; });
    std::nth_element(kth_.begin(), kth_.begin() + static_cast<std::ptrdiff_t>(keep_ - 1), kth_.end());
    if (kth_[keep_ - 1] < reach * (1.0 - 1e-9) - 1e-9) return;
  }
}

}  // namespace mrta::allocation
