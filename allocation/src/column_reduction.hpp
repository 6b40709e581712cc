#pragma once
// Columns that can never be needed for an optimum of the set-packing program (paper, eq. 1),
// dropped before the search. A bidder prices each task set in several orders, so a round's
// bids repeat most task sets, and a bundle often earns less than the same bundle without its
// last task (docs/performance.md has the shares measured on real rounds).
#include "mrta/allocation/winner_solver.hpp"

#include <vector>

namespace mrta::allocation {

/// Of the given columns (indices increasing), those left after two dominance rules within
/// one agent's bids: (1) of the columns on the same task set only the highest value stays
/// (ties: the lowest index); (2) a column goes when the same agent bids more than
/// `tolerance` higher on its task set less one task (swapping it for that bid keeps a
/// packing a packing and raises its value). Both keep every strictly better packing, so
/// the optimum and, when it is unique within `tolerance`, the chosen packing stay the same.
/// `problem` must have passed check_problem (agents and tasks in range).
std::vector<int> undominated_columns(const WdpProblem& problem, const std::vector<int>& columns, double tolerance);

}  // namespace mrta::allocation
