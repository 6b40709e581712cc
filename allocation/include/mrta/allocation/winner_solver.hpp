#pragma once
// Winner determination: the set-packing integer program of the paper (eq. 1 with R_tot):
//   max sum_j value_j x_j  s.t. each task in at most one chosen column,
//                                each agent in at most one chosen column, x binary.
#include "mrta/core/bid.hpp"
#include "mrta/core/registry.hpp"
#include "mrta/core/scenario_def.hpp"
#include "mrta/core/stop_token.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mrta::allocation {

/// One column of the program: a bid of an agent on a set of tasks, with its utility.
struct WdpColumn {
  int agent = 0;           ///< dense agent index, 0 .. agents-1
  std::vector<int> tasks;  ///< dense task indices, 0 .. tasks-1, distinct
  double value = 0.0;      ///< R_tot - cost; columns with value <= 0 may be ignored
};

/// A set-packing instance.
struct WdpProblem {
  int agents = 0;
  int tasks = 0;
  std::vector<WdpColumn> columns;
};

/// A solver's answer: chosen column indices in increasing order, their value and a proven
/// upper bound on the optimum. `status` is Optimal only when the bound meets the objective.
struct SolveResult {
  SolveStatus status = SolveStatus::Failed;
  double objective = 0.0;
  double bound = 0.0;  ///< best proven upper bound on the optimum, >= objective
  std::vector<int> chosen;
  std::int64_t nodes = 0;  ///< work units spent (the solver's search nodes)
};

/// Relative gap (bound - objective) / bound of a result, in [0, 1]: 0 when proved optimal,
/// 1 when nothing is known; 0 for an empty program (bound 0).
double relative_gap(const SolveResult& result);

/// True when a gap tolerance `gap` > 0 is met: `bound` is finite and `bound - objective` is
/// at most `gap x bound` (the relative gap above, before its clamping). Never with gap 0.
bool within_gap(double bound, double objective, double gap);

/// Limits. The budget is a count, so that reruns agree bit for bit; the wall-clock cap is
/// off by default because an answer that depends on the machine's speed is not reproducible;
/// the gap tolerance ends a solve early where it has proved enough.
struct SolverDef {
  /// Work units (search nodes) per solve; past it the solver returns its incumbent and bound.
  std::int64_t budget = mrta::kDefaultSolveBudget;
  double time_limit_ms = 0.0;  ///< > 0: also stop after this much wall time (not reproducible)
  /// > 0: the solver may stop once its relative gap (bound - objective) / bound is at most
  /// this, reporting that bound (status `optimal` only when proved); 0: prove the optimum.
  /// Reproducible: the solvers test it at points their work counts fix.
  double gap = 0.0;
  StopToken stop;  ///< polled during the search; a stop throws mrta::Interrupted
};

/// Solves set-packing instances (the registered ones: `mrtasim methods`). Deterministic: same
/// problem, same answer.
class WinnerSolver {
 public:
  virtual ~WinnerSolver() = default;
  /// Solves the instance.
  virtual SolveResult solve(const WdpProblem& problem) = 0;
  /// Its registered name.
  virtual std::string name() const = 0;
};

/// Builds a winner solver with its limits.
using SolverFactory = std::function<std::unique_ptr<WinnerSolver>(const SolverDef&)>;
/// One registered winner solver.
using SolverEntry = PlugEntry<SolverFactory>;
/// The registry of winner solvers, in registration order (immutable).
const Registry<SolverFactory>& solvers();
/// The registered solver the coordinator falls back to when the configured one fails (and
/// `mrtasim solve` uses by default): one that needs nothing outside this project.
const std::string& fallback_solver();

/// A registered solver by name (empty: the default); throws std::invalid_argument listing the
/// registered ones.
std::unique_ptr<WinnerSolver> make_solver(const std::string& name, const SolverDef& def = {});

}  // namespace mrta::allocation
