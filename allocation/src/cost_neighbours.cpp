// Lazy best-first neighbour lists by true path cost. A row's queue ranks every other task by
// its Euclidean distance (scaled by kLowerBoundScale: a strict lower bound on the octile path
// cost) until it is priced, then by its exact cost. When the front of the queue is exact,
// every task behind it has a key, and so a true cost, at least as large (ties: larger task
// id): it is the next nearest, and the list grows by it. Only the tasks that reach the front
// are ever priced, and a segment priced once is a cache look-up in every later round.
#include "mrta/allocation/cost_neighbours.hpp"

#include "quaternary_heap.hpp"

namespace mrta::allocation {

void CostNeighbours::reset(const std::vector<TaskInfo>& tasks, const Vec2& root, SegmentCache& cache) {
  tasks_ = &tasks;
  cache_ = &cache;
  root_ = root;
  rows_.resize(tasks.size() + 1);
  for (Row& r : rows_) r.started = false;
  grid_ = tasks.size() > kGridSearchAbove;
  if (grid_) grid_tasks_.build(tasks);
}

bool CostNeighbours::later(const Pending& a, const Pending& b) const {
  if (a.key != b.key) return a.key > b.key;
  return (*tasks_)[static_cast<std::size_t>(a.task)].id > (*tasks_)[static_cast<std::size_t>(b.task)].id;
}

void CostNeighbours::start(std::size_t row) {
  const std::vector<TaskInfo>& tasks = *tasks_;
  Row& r = rows_[row];
  r.started = true;
  r.listed.clear();
  r.queue.clear();
  const Vec2 from = row == tasks.size() ? root_ : tasks[row].position;
  r.rings.reset();
  if (grid_) {
    r.rings = grid_tasks_.rings_from(from);
    return;
  }
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    if (j == row) continue;
    r.queue.push_back(
        Pending{distance(from, tasks[j].position) * kLowerBoundScale, static_cast<std::int32_t>(j), false});
  }
  heap4::make(r.queue, [this](const Pending& a, const Pending& b) { return later(a, b); });
}

// A task not yet queued lies at least reach() from the row's point, so its key (a lower bound
// scaled by kLowerBoundScale, or its exact cost, which is larger) is at least reach() times
// that scale: a front below that, by a margin for rounding, comes before every such task.
void CostNeighbours::feed(std::size_t row) {
  Row& r = rows_[row];
  if (!r.rings) return;
  const std::vector<TaskInfo>& tasks = *tasks_;
  const Vec2 from = row == tasks.size() ? root_ : tasks[row].position;
  const auto order = [this](const Pending& a, const Pending& b) { return later(a, b); };
  const auto queue = [&](std::int32_t j) {
    if (static_cast<std::size_t>(j) != row)
      heap4::push(r.queue,
                  Pending{distance(from, tasks[static_cast<std::size_t>(j)].position) * kLowerBoundScale, j, false},
                  order);
  };
  while (!r.rings->done() &&
         (r.queue.empty() || r.queue.front().key >= r.rings->reach() * kLowerBoundScale * (1.0 - 1e-9) - 1e-9))
    r.rings->next(queue);
}

const CostNeighbours::Neighbour* CostNeighbours::at(std::size_t row, std::size_t k) {
  if (!rows_[row].started) start(row);
  Row& r = rows_[row];
  const auto order = [this](const Pending& a, const Pending& b) { return later(a, b); };
  const std::vector<TaskInfo>& tasks = *tasks_;
  while (r.listed.size() <= k) {
    feed(row);
    if (r.queue.empty()) break;
    const Pending top = heap4::pop(r.queue, order);
    if (top.exact) {
      r.listed.emplace_back(top.task, top.key);
      continue;
    }
    const TaskInfo& to = tasks[static_cast<std::size_t>(top.task)];
    const CostResult c = row == tasks.size() ? cache_->from_agent(to) : cache_->between(tasks[row], to);
    if (!c.ok()) continue;  // unreachable: never a neighbour
    heap4::push(r.queue, Pending{c.cost, top.task, true}, order);
  }
  return k < r.listed.size() ? &r.listed[k] : nullptr;
}

}  // namespace mrta::allocation
