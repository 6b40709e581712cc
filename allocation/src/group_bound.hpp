#pragma once
// A bound on the set-packing program (paper, eq. 1) that is exact within groups of agents,
// for the exact solver's rounds whose LP bound is loose. The agents are split into groups
// (those whose columns conflict the most in the LP's solution together); the rows of the
// tasks (and cuts) are priced between groups, each group keeps them within itself. For any
// prices p >= 0,
//   U(p) = sum of p over the rows + sum over groups of the group's best packing at the
//          reduced values v_j - p(B_j),
// bounds every packing: a packing's restriction to a group is a packing of the group, and
// the priced rows are <= 1 rows of the program. With groups of one agent U is the
// Lagrangian bound of lagrangian.hpp; larger groups see conflicts that the LP can split
// fractionally (in a crowded corner the LP shares tasks between agents in ways no packing
// can). The prices come from column generation: a master LP over whole-group packings (Clp),
// priced by a depth-first search of each group (group_search.hpp). It starts at given prices
// (the root LP's duals: U there is at most the LP bound, often equal to it as the duals make
// many packings tie, and the groups' best packings there seed the master); while short
// searches still find packings the master wants, the searches stay short (their U is loose,
// the columns are what counts); past that every search runs in full, at prices smoothed
// towards those of the lowest U so far (Wentges), and at the master's own prices once the
// smoothed ones bring nothing in.
#include "lagrangian.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace mrta::allocation {

/// Settings of the bound.
struct GroupBoundDef {
  int max_group = 8;               ///< agents per group at most
  int iterations = 200;            ///< rounds of column generation at most
  std::int64_t heuristic_cap = 0;  ///< nodes of each group search while searches are short (0: never short)
  double smoothing = 0.0;          ///< weight of the lowest U's prices in the prices searched, in [0, 1)
  double gap = 0.0;                ///< > 0: stop once the bound is within this relative gap of the best packing
};

/// What the bound found.
struct GroupBound {
  double bound = 0.0;        ///< the lowest U(p) seen: a proven bound on every packing (infinity: none seen)
  std::vector<int> packing;  ///< the best packing (pool columns) the group searches met
  std::int64_t work = 0;     ///< nodes of the group searches, summed
  int iterations = 0;        ///< rounds of column generation run
  bool converged = false;    ///< every group searched to the end and none could raise the master
};

/// Groups of at most `max_group` agents: every pair of agents is weighted by its conflicts
/// in `x` (per pool column; the sum of min(x_i, x_j) over their columns with x > 0 that share
/// a row), and pairs are merged heaviest first (ties: lower agents first) while the merged
/// group stays within the size. Each group lists its agents increasing; groups are ordered by
/// their first agent.
std::vector<std::vector<int>> conflict_groups(const ColumnPool& pool, const std::vector<double>& x, int max_group);

/// The bound over `pool` (its tasks and cut rows alike), starting from the LP solution `x`,
/// its prices `start` (one per pool row, those below 0 taken as 0; any other size: none) and the packing `incumbent`;
/// the group searches spend at most `budget` nodes in all and check `out_of_time()` every 1024 nodes (a search stopped
/// by it counts as out of nodes; an exception from it, a stop request, propagates). A search that runs out of nodes
/// bounds its group by the sum of its agents' best reduced values instead. Deterministic.
GroupBound group_bound(const ColumnPool& pool, const std::vector<double>& x, const std::vector<double>& start,
                       const std::vector<int>& incumbent, const GroupBoundDef& def, std::int64_t budget,
                       const std::function<bool()>& out_of_time);

}  // namespace mrta::allocation
