// Winner determination through CBC 2.10 (paper, eq. 1 with R_tot): one binary column per
// positive bid, one <= 1 row per task and one per agent, maximising the bids' utility.
#include "cbc_solver.hpp"

#include "clp_stop.hpp"
#include "column_reduction.hpp"

#include "set_packing.hpp"

#include <CbcEventHandler.hpp>
#include <CbcModel.hpp>
#include <CoinError.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <climits>

namespace mrta::allocation {

namespace {

// Ends CBC's search at the next node once a stop is requested (the solve then throws), and
// keeps CBC's best possible objective as of its last event: when CBC stops on the gap
// tolerance it reports the incumbent as its bound, and this is a bound valid at the stop.
class StopHandler : public CbcEventHandler {
 public:
  StopHandler(CbcModel* model, StopToken stop) : CbcEventHandler(model), stop_(stop) {}
  CbcAction event(CbcEvent) override {
    best_possible_ = model_->getBestPossibleObjValue();
    return stop_.requested() ? stop : noAction;
  }
  CbcEventHandler* clone() const override { return new StopHandler(*this); }
  double best_possible() const { return best_possible_; }

 private:
  StopToken stop_;
  double best_possible_ = -COIN_DBL_MAX;
};

/// Rows 0..tasks-1 are the tasks, rows tasks..tasks+agents-1 the agents. CBC minimises, so
/// the objective is the negated value. The matrix is handed over in one piece: appending
/// columns one by one to a CoinPackedMatrix costs more than the solve.
void load_program(const WdpProblem& problem, const std::vector<int>& columns, OsiClpSolverInterface& lp) {
  const int rows = problem.tasks + problem.agents;
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> objective;
  for (int j : columns) {
    const WdpColumn& column = problem.columns[static_cast<std::size_t>(j)];
    index.insert(index.end(), column.tasks.begin(), column.tasks.end());
    index.push_back(problem.tasks + column.agent);
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    objective.push_back(-column.value);
  }
  const std::vector<double> ones(index.size(), 1.0);
  const std::vector<double> col_lower(columns.size(), 0.0);
  const std::vector<double> col_upper(columns.size(), 1.0);
  const std::vector<double> row_lower(static_cast<std::size_t>(rows), -COIN_DBL_MAX);
  const std::vector<double> row_upper(static_cast<std::size_t>(rows), 1.0);
  lp.loadProblem(static_cast<int>(columns.size()), rows, start.data(), index.data(), ones.data(), col_lower.data(),
                 col_upper.data(), objective.data(), row_lower.data(), row_upper.data());
  for (int c = 0; c < static_cast<int>(columns.size()); ++c) lp.setInteger(c);
}

/// Silences the LP solver and skips presolve: these programs are tiny in rows, and Clp's
/// presolve costs more than it saves on them.
void configure(OsiSolverInterface& lp) {
  lp.messageHandler()->setLogLevel(0);
  lp.setHintParam(OsiDoReducePrint, true, OsiHintTry);
  lp.setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
}

/// The greedy packing as a 0/1 vector over `columns`, a first incumbent for the node limit.
std::vector<double> greedy_start(const WdpProblem& problem, const std::vector<int>& columns) {
  std::vector<double> x(columns.size(), 0.0);
  for (int j : greedy_packing(problem, columns)) {
    x[static_cast<std::size_t>(std::lower_bound(columns.begin(), columns.end(), j) - columns.begin())] = 1.0;
  }
  return x;
}

constexpr int kStoppedOnGap = 2;              // CbcModel::secondaryStatus()
constexpr double kDominanceTolerance = 1e-9;  // the exact solver's: a swap must gain more than this

SolveStatus status_of(const CbcModel& model) {
  if (model.bestSolution() == nullptr) return SolveStatus::Failed;
  if (model.isProvenOptimal() && model.secondaryStatus() != kStoppedOnGap) return SolveStatus::Optimal;
  return SolveStatus::Feasible;
}

}  // namespace

SolveResult CbcSolver::solve(const WdpProblem& problem) {
  check_problem(problem);
  if (const double scale = unit_scale(problem); scale != 1.0)
    return unscaled(problem, solve(scaled_values(problem, scale)), scale);
  // Columns no optimum needs go first, as for the exact solver: a bidder prices each task set
  // in several orders, and CBC's root strong branching on the repeats could take seconds
  // where the reduced program takes milliseconds.
  const std::vector<int> columns = undominated_columns(problem, positive_columns(problem), kDominanceTolerance);
  SolveResult result;
  result.status = SolveStatus::Optimal;
  if (columns.empty()) return result;
  try {
    OsiClpSolverInterface lp;
    configure(lp);
    load_program(problem, columns, lp);
    CbcModel model(lp);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    configure(*model.solver());
    model.setMaximumNodes(static_cast<int>(std::clamp<std::int64_t>(def_.budget, 0, INT_MAX)));
    if (def_.time_limit_ms > 0.0) model.setMaximumSeconds(def_.time_limit_ms / 1000.0);
    if (def_.gap > 0.0) model.setAllowableFractionGap(def_.gap);
    const std::vector<double> start = greedy_start(problem, columns);
    model.setBestSolution(start.data(), static_cast<int>(start.size()), COIN_DBL_MAX, true);
    const StopHandler stop_handler(&model, def_.stop);
    model.passInEventHandler(&stop_handler);
    const auto* events = dynamic_cast<const StopHandler*>(model.getEventHandler());
    // CBC's own handler sees nodes only; its LPs (the root's of a large round takes seconds)
    // stop within an iteration by Clp's.
    if (auto* clp = dynamic_cast<OsiClpSolverInterface*>(model.solver()))
      stop_on_request(*clp->getModelPtr(), def_.stop);
    model.initialSolve();
    def_.stop.throw_if_requested();
    model.branchAndBound();
    def_.stop.throw_if_requested();
    result.status = status_of(model);
    result.nodes = model.getNodeCount();
    // CBC minimises the negated value: its best possible objective is minus our bound.
    // Stopped on the gap tolerance, CBC's own figure is its incumbent: the bound is then the
    // best possible objective of its last event, or the root LP's when that is tighter.
    result.bound =
        -(model.secondaryStatus() == kStoppedOnGap
              ? std::max(events != nullptr ? events->best_possible() : -COIN_DBL_MAX, model.getContinuousObjective())
              : model.getBestPossibleObjValue());
    if (result.status == SolveStatus::Failed) return result;
    const double* x = model.bestSolution();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (x[c] > 0.5) result.chosen.push_back(columns[c]);
    }
  } catch (const CoinError&) {
    return SolveResult{};
  }
  // Never hand out a packing that breaks a row, whatever CBC's tolerances allowed.
  if (!is_packing(problem, result.chosen)) return SolveResult{};
  result.objective = packing_value(problem, result.chosen);
  result.bound = result.status == SolveStatus::Optimal ? result.objective : std::max(result.bound, result.objective);
  return result;
}

SolverEntry cbc_solver_entry() {
  SolverEntry e;
  e.name = "cbc";
  e.description = "CBC branch and bound on the Clp LP relaxation (CbcModel, no preprocessing)";
  e.make = [](const SolverDef& def) { return std::make_unique<CbcSolver>(def); };
  return e;
}

}  // namespace mrta::allocation
