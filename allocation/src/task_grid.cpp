// After ring r every task not yet visited lies in a bucket outside the square of buckets
// searched, so at least the point's distance to the nearest side of that square beyond which
// buckets exist (reach()); bucketing a task by (x - x0) / side may round it into a
// neighbouring bucket, which the callers' margin covers.
#include "mrta/allocation/task_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrta::allocation {

void TaskGrid::build(const std::vector<TaskInfo>& tasks) {
  const std::size_t n = tasks.size();
  bucket_tasks_.resize(n);
  if (n == 0) {
    gx_ = gy_ = 1;
    bucket_start_.assign(2, 0);
    return;
  }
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
  std::vector<std::int32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t j = 0; j < n; ++j)
    bucket_tasks_[static_cast<std::size_t>(fill[index(tasks[j].position)]++)] = static_cast<std::int32_t>(j);
}

std::pair<int, int> TaskGrid::bucket_of(const Vec2& p) const {
  return {std::clamp(static_cast<int>((p.x() - x0_) / side_), 0, gx_ - 1),
          std::clamp(static_cast<int>((p.y() - y0_) / side_), 0, gy_ - 1)};
}

TaskGrid::Rings TaskGrid::rings_from(const Vec2& p) const {
  Rings r;
  r.grid_ = this;
  r.p_ = p;
  std::tie(r.cx_, r.cy_) = bucket_of(p);
  return r;
}

double TaskGrid::Rings::reach() const {
  if (done_) return std::numeric_limits<double>::infinity();
  if (r_ < 0) return 0.0;
  const TaskGrid& g = *grid_;
  const double inf = std::numeric_limits<double>::infinity();
  return std::min({cx_ - r_ > 0 ? p_.x() - (g.x0_ + (cx_ - r_) * g.side_) : inf,
                   cx_ + r_ < g.gx_ - 1 ? g.x0_ + (cx_ + r_ + 1) * g.side_ - p_.x() : inf,
                   cy_ - r_ > 0 ? p_.y() - (g.y0_ + (cy_ - r_) * g.side_) : inf,
                   cy_ + r_ < g.gy_ - 1 ? g.y0_ + (cy_ + r_ + 1) * g.side_ - p_.y() : inf});
}

}  // namespace mrta::allocation
