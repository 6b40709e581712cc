#pragma once
// The specialised exact winner solver ("exact"): branch and bound over agents for the
// set-packing program of the paper (eq. 1 with R_tot, "Centralized Optimization").
#include "mrta/allocation/winner_solver.hpp"

namespace mrta::allocation {

/// Depth-first branch and bound: each agent in turn takes one of its columns that fits the
/// tasks used so far, or none. The bound prices tasks with Lagrange multipliers of the task
/// rows, so that remaining agents competing for the same tasks are not all counted in full.
class ExactSolver : public WinnerSolver {
 public:
  /// A solver with the given node limit. Without `root_cuts` its root LP runs no clique
  /// passes: a cheaper root for sub-rounds that want a packing more than a bound.
  explicit ExactSolver(const SolverDef& def, bool root_cuts = true) : def_(def), root_cuts_(root_cuts) {}
  SolveResult solve(const WdpProblem& problem) override;
  std::string name() const override { return "exact"; }

 private:
  SolverDef def_;
  bool root_cuts_ = true;
};

}  // namespace mrta::allocation
