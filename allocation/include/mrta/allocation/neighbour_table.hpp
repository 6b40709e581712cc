#pragma once
// Each announced task's nearest other tasks by Euclidean distance, the lists the candidate
// tree expands from (paper, "Candidate Tree Generation").
#include "mrta/allocation/task_grid.hpp"
#include "mrta/core/geometry.hpp"
#include "mrta/core/task.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace mrta::allocation {

/// (task index, Euclidean distance) of one listed neighbour.
using Neighbour = std::pair<std::int32_t, double>;

/// Sorts the `keep` nearest entries of `list` to its front, by distance then task id, and
/// drops the rest.
void sort_nearest_prefix(std::vector<Neighbour>& list, std::size_t keep, const std::vector<TaskInfo>& tasks);

/// Each task's other tasks by increasing Euclidean distance (ties by task id), kept to a
/// prefix long enough for the tree. A task's list is made the first time it is asked for in
/// a round, so a round costs time for the tasks the tree expands, not for all of them.
class NeighbourTable {
 public:
  /// Starts a table over `tasks` keeping the `keep` nearest neighbours of each task; a list
  /// compares its task with every other, or above kGridSearchAbove tasks searches a grid
  /// made once per build.
  void build(const std::vector<TaskInfo>& tasks, std::size_t keep) {
    build(tasks, keep, tasks.size() > kGridSearchAbove);
  }
  /// The same, with the search chosen: both give the same lists (the grid looks at fewer tasks).
  void build(const std::vector<TaskInfo>& tasks, std::size_t keep, bool grid);

  /// The kept neighbours of task index `i` as (task index, distance), nearest first: kept()
  /// entries. `tasks` is the vector given to build(), or one equal to it.
  const Neighbour* row(std::size_t i, const std::vector<TaskInfo>& tasks);
  /// Neighbours kept per task.
  std::size_t kept() const { return keep_; }

 private:
  void search_pairwise(std::size_t i, const std::vector<TaskInfo>& tasks);
  void search_grid(std::size_t i, const std::vector<TaskInfo>& tasks);

  std::size_t keep_ = 0;
  bool grid_ = false;
  std::vector<Neighbour> entries_;  ///< row i: neighbours of task i, once ready_[i]
  std::vector<std::uint8_t> ready_;
  std::vector<Neighbour> scratch_;
  std::vector<double> kth_;
  TaskGrid grid_tasks_;
};

}  // namespace mrta::allocation
