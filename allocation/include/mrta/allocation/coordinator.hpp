#pragma once
// The central coordinator (paper, "Problem Formulation" stages i and iii): announces open tasks
// and decides winners from bids alone; it never sees an agent's position or cost model.
#include "mrta/allocation/bundle_reward.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/bidder.hpp"
#include "mrta/core/scenario_def.hpp"
#include "mrta/core/stop_token.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mrta::allocation {

/// The limits of a round's winner determination from the auction section
/// (`auction.solve_budget`, `auction.solve_time_ms`, `auction.solve_gap`).
SolverDef solver_def(const AuctionDef& def, StopToken stop);

/// The coordinator half of the sealed-bid auction.
///
/// Bids naming an unannounced task, naming a task twice, with no task or with a non-finite
/// cost are dropped. Winners are the optimum of the set packing over the bids of positive
/// utility. Liveness rule (docs/method.md): with `idle: work`, and with `idle: wait` when the
/// packing assigns nothing or when the open tasks have not changed (no task done, expired or
/// arrived) for kStallSteps steps, every agent left without a winner gets its best valid leftover
/// bid on tasks nobody holds yet, even at utility <= 0: agents in order of their best such
/// bid's utility (ties: lowest agent id, then lowest bid index), one bid each, so that a
/// mission always makes progress. RoundOutcome::liveness_rule says when it assigned a bid.
class Coordinator {
 public:
  /// With `idle: wait`, steps without any change of the open tasks after which the liveness
  /// rule assigns every idle agent as with `idle: work` (docs/method.md, "Liveness rule").
  static constexpr std::int64_t kStallSteps = 2000;

  /// `solver` decides winners (null: make_solver(def.solver)); when it fails, the registry's
  /// fallback solver (fallback_solver()) is used and the round says so. `stop` ends a long fallback solve.
  Coordinator(const AuctionDef& def, std::unique_ptr<WinnerSolver> solver, StopToken stop = {});
  /// Records and returns the open tasks, sorted by id, duplicates removed.
  Announcement announce(std::int64_t time, const std::vector<TaskInfo>& open);
  /// Winner determination over the bids for the last announcement; one Assignment per
  /// AgentBids entry, in input order.
  RoundOutcome allocate(const std::vector<AgentBids>& bids);
  /// R_tot of a bundle of `size` tasks with this coordinator's R_t and alpha.
  double bundle_reward(std::size_t size) const;
  /// Position of task `id` in the last announcement's tasks, or -1 when it was not announced.
  int dense_index(TaskId id) const;

 private:
  SolveResult solve(const WdpProblem& problem, RoundOutcome& outcome);

  AuctionDef def_;
  std::unique_ptr<WinnerSolver> solver_;
  std::unique_ptr<WinnerSolver> fallback_;
  Announcement last_;
  /// Step from which the announced task ids have been what they are now.
  std::int64_t unchanged_since_ = 0;
  /// Dense index of each announced task by id - lowest id (-1: not announced), or empty when the
  /// ids are too spread out for a table (then a binary search over last_.tasks).
  std::vector<std::int32_t> dense_of_;
  /// bundle_reward() of the sizes 0 .. kRewardTable - 1, computed once (read-only after).
  static constexpr std::size_t kRewardTable = 65;
  std::vector<double> rewards_;
};

}  // namespace mrta::allocation
