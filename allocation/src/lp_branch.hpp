#pragma once
// LP-based branch and bound over a column pool (set packing: each row, task or cut, and each
// agent at most once), for the exact solver's rounds of many agents with few columns each: a
// combinatorial auction's bidders, each with a handful of bids. There the search over agents
// (one level an agent, each taking a column or none) is hundreds of levels deep and its
// Lagrangian bound is loose, while the LP, re-solved at each node with a column fixed, is
// close to integral. Nodes: column fixings from the root, best bound first, branching on the
// fractional column of largest min(x, 1 - x) x value; each node's x = 1
// child searched at once (a plunge) and its x = 0 child queued. A node's bound is the
// Lagrangian bound of what its fixings leave, at the LP's row duals (valid for any prices
// >= 0, so Clp's tolerances cannot make it wrong); a node's dual simplex stops once it cannot
// beat the incumbent, the Lagrangian bound confirming the prune; a node whose LP solution is
// integral closes with that packing.
#include "clp_stop.hpp"
#include "lagrangian.hpp"
#include "mrta/core/stop_token.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace mrta::allocation {

/// Settings of the search.
struct LpBranchDef {
  int iterations = 100000;        ///< simplex pivots at most, each node
  std::int64_t pivot_units = 20;  ///< work units a simplex pivot counts for (a node counts for one more)
  double gap = 0.0;               ///< > 0: stop once every open node is within this relative gap of the packing
  WallDeadline deadline;          ///< a node's simplex running past it ends, the node left open (none: no cap)
};

/// What the search found.
struct LpBranchResult {
  std::vector<int> packing;  ///< the best packing (pool columns) met, or the incumbent given
  double value = 0.0;        ///< its value
  double bound = 0.0;   ///< a proven bound on every packing (value when proved; infinity when stopped before the root)
  bool proved = false;  ///< every node closed: `packing` is optimal
  bool solved = true;   ///< false when Clp failed at the root (then nothing was searched)
  std::int64_t work = 0;   ///< work units spent (nodes and pivots, as in LpBranchDef)
  std::int64_t nodes = 0;  ///< LP nodes solved
};

/// Branch and bound over every column of `pool` from the packing `incumbent`, spending at
/// most `budget` work units and checking `out_of_time()` before each node (an exception from
/// it propagates); a request on `stop` also ends a simplex solve within an iteration and
/// throws Interrupted. Deterministic.
LpBranchResult lp_branch_and_bound(const ColumnPool& pool, const std::vector<int>& incumbent, const LpBranchDef& def,
                                   std::int64_t budget, const std::function<bool()>& out_of_time, StopToken stop = {});

}  // namespace mrta::allocation
