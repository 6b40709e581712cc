#pragma once
// Clique inequalities of the set-packing program (paper, eq. 1) for the exact solver's LP
// root. Two columns conflict when they share a task or an agent; a set of pairwise conflicting
// columns holds at most one chosen column in every packing, so "sum of x over the set <= 1"
// is valid. Rows of the program are such sets already; the LP relaxation can break larger
// ones (three agents each half-taking a bundle that shares a task with the other two).
#include "lagrangian.hpp"

#include <vector>

namespace mrta::allocation {

/// Settings of one separation pass.
struct CliqueDef {
  double min_violation = 0.02;  ///< a clique is kept when its x sums to more than 1 + this
  int max_cuts = 100;           ///< at most this many cliques a pass, most violated first
  int max_lift = 300;           ///< columns tried for lifting a clique, lowest reduced cost first
};

/// Cliques whose x (one value per pool column) sums to more than 1 + `min_violation`, each a
/// list of pool columns, increasing. Greedy: each column with x > 0 seeds a clique grown by the
/// other columns with x > 0 in decreasing x (ties: lower index), each joining when it conflicts
/// with every member; a violated clique is then lifted by the `max_lift` columns conflicting
/// with its seed of lowest LP reduced cost `reduced` (ties: lower index), each joining when it
/// conflicts with every member: lifting only strengthens a cut, and the columns the LP would
/// turn to next are those of low reduced cost. Duplicates are dropped. Deterministic.
std::vector<std::vector<int>> violated_cliques(const ColumnPool& pool, const std::vector<double>& x,
                                               const std::vector<double>& reduced, const CliqueDef& def);

/// The pool with each of `rows` (sets of pool columns) appended as a row after the last: row
/// k becomes task `pool.tasks + k` of its members. A packing of the result is a packing of
/// `pool` and, when every row is a clique, the other way round.
ColumnPool with_rows(const ColumnPool& pool, const std::vector<std::vector<int>>& rows);

}  // namespace mrta::allocation
