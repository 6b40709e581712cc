#pragma once
// The LP relaxation of the set-packing program (paper, eq. 1; x in [0, 1] instead of {0, 1})
// by Clp, for the exact solver's root: tightened by clique cuts (clique_cuts.hpp), its row
// duals are the Lagrange prices that make the Lagrangian bound of lagrangian.hpp equal the LP
// bound, which subgradient descent only approaches; its solution guides a dive for packings.
#include "clique_cuts.hpp"
#include "clp_stop.hpp"
#include "lagrangian.hpp"
#include "mrta/core/stop_token.hpp"

#include <vector>

namespace mrta::allocation {

/// Settings of the root LP.
struct LpDef {
  int iterations = 100000;  ///< simplex pivots at most, each solve (a count, so reruns agree)
  int cut_passes = 0;       ///< rounds of clique separation and re-solving (0: no cuts)
  long cut_pivots = 0;      ///< no pass starts once the passes so far took this many pivots
  CliqueDef cliques;        ///< each pass's separation
  bool dive = false;        ///< dive for a packing (below)
  WallDeadline deadline;    ///< a simplex running past it ends unsolved (a wall-clock cap; none: no cap)
};

/// A solved root LP.
struct LpSolution {
  bool solved = false;         ///< false when Clp gave no optimal basis (then use the descent)
  ColumnPool pool;             ///< the input pool with the cuts appended as rows (with_rows)
  int cuts = 0;                ///< cut rows in `pool`, after its tasks
  std::vector<double> prices;  ///< per row of `pool` (tasks, then cuts): its dual, clipped at 0
  std::vector<double> x;       ///< per pool column
  double bound = 0.0;          ///< the Lagrangian bound of `pool` at `prices` (a proven bound)
  std::vector<int> dive;       ///< a packing (pool columns) found by diving; empty without one
};

/// Solves the relaxation over every pool column with Clp's simplex, silently, by column
/// generation (the dual simplex after rows join, the primal after columns join). Each cut pass adds the violated
/// cliques and re-solves (warm); the passes end early when none is found, when the bound moves by less than 0.1%, or
/// once they took `cut_pivots` simplex pivots (a count: where pivots are dear, on large rounds, fewer passes run, and
/// reruns agree). The dive repeatedly fixes at 1 every column at 1 and the fractional column of largest x (ties: the
/// lowest index) and re-solves, until the LP's solution is integral: at most one fix an agent, as a column with x > 0
/// never conflicts with one at 1.
/// A stop request ends the simplex within an iteration and throws Interrupted.
LpSolution solve_lp_relaxation(const ColumnPool& pool, const LpDef& def, StopToken stop = {});

/// An LP solution rounded to a packing: every column by decreasing x (per pool column), then by
/// reduced value at `prices` (per pool row), each taken when it fits.
std::vector<int> round_lp(const ColumnPool& pool, const std::vector<double>& x, const std::vector<double>& prices);

}  // namespace mrta::allocation
