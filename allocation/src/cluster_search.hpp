#pragma once
// Large-neighbourhood search over a packing of the set-packing program (paper, eq. 1), for
// the exact solver's incumbents on rounds too large to finish within the budget: a move
// frees a cluster of related agents (Shaw's related removal: agents that could take the
// same tasks), keeps everyone else's bundle, and re-solves the freed agents' sub-round
// exactly, with a small budget of its own. The local moves of local_search.hpp change one
// agent and refill the evicted ones greedily; a crowded round (as many tasks as its agents'
// bundles can hold) often needs several agents to shift at once so that an idle one fits.
#include "lagrangian.hpp"
#include "mrta/allocation/winner_solver.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace mrta::allocation {

/// Settings of the search.
struct ClusterDef {
  int agents = 8;                   ///< agents freed by a move (the seed and its most related)
  std::int64_t move_budget = 1000;  ///< work units of each move's sub-round solve
  /// The moves stop once the packing is worth at least this much (the exact solver's gap
  /// tolerance met); infinity: never.
  double target = std::numeric_limits<double>::infinity();
};

/// What the search returns.
struct ClusterResult {
  std::vector<int> packing;  ///< pool columns, increasing
  std::int64_t work = 0;     ///< work units the sub-round solves took, summed
  int moves = 0;             ///< sub-rounds solved
  int improving = 0;         ///< of them, those that raised the packing's value
};

/// Solves a sub-round with the given work budget (the exact solver).
using SubSolve = std::function<SolveResult(const WdpProblem&, std::int64_t budget)>;

/// Agents related to each agent, most related first: the others sharing at least one task
/// with it among their columns, by the number of tasks shared (ties: lower agent first).
std::vector<std::vector<int>> related_agents(const ColumnPool& pool);

/// Improves `packing` (pool columns, one per agent at most) by moves until `budget` work
/// units are spent, a whole cycle of seeds brings no gain, or `out_of_time()` says so
/// (checked between moves). Seeds are taken in a fixed cycle: agents without a column first,
/// then the others, each by increasing index; a move is kept when it gains more than 1e-9.
/// Deterministic for a deterministic `solve`.
ClusterResult improve_by_clusters(const ColumnPool& pool, const std::vector<int>& packing, const ClusterDef& def,
                                  std::int64_t budget, const SubSolve& solve, const std::function<bool()>& out_of_time);

}  // namespace mrta::allocation
