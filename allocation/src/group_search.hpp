#pragma once
// The best packing of a few agents' columns at given values, by depth-first search: the
// pricing step of the group bound (group_bound.hpp), where a group is at most a handful of
// agents whose columns conflict. Each agent in turn takes one of its columns (value
// decreasing) that fits the tasks taken so far, or none. A node is bounded by the agents
// still to decide, each at its best fitting column, less, for each pair of them whose best
// columns overlap, what the cheaper of the two loses by moving to its next fitting column
// (one of the two must). When those best columns are all disjoint they are the node's best
// completion, and the node ends there. A finished subtree's bound is remembered by (level,
// taken tasks that the later agents can still use): agents that took other columns often
// leave the later ones the same tasks.
#include "lagrangian.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace mrta::allocation {

/// What a group search found.
struct GroupSearchResult {
  double best = 0.0;                     ///< value of the best packing found
  std::vector<int> packing;              ///< its pool columns
  double upper = 0.0;                    ///< a proven bound on the group's best packing
  std::int64_t nodes = 0;                ///< search nodes spent, at most the cap
  bool complete = false;                 ///< searched to the end: `best` is the optimum, `upper` = `best`
  std::vector<std::vector<int>> better;  ///< the packings that improved on the best so far, in order
};

/// The best packing of the columns of `agents` (pool agents) at values `value` (one per pool
/// column; columns worth 0 or less take no part), starting from the packing `start` (its
/// columns worth more than 0 count) as the one to beat. Spends at most `cap` nodes and checks
/// `out_of_time()` every 1024 (an exception from it propagates). Cut short, it bounds the
/// group by the sum of its agents' best values. Agents with fewer columns are decided first
/// (ties: the order given): they branch less near the root. Deterministic.
GroupSearchResult search_group(const ColumnPool& pool, const std::vector<int>& agents, const std::vector<double>& value,
                               const std::vector<int>& start, std::int64_t cap,
                               const std::function<bool()>& out_of_time);

}  // namespace mrta::allocation
