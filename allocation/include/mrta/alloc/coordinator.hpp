#pragma once
// The central coordinator (paper, "Problem Formulation" stages i and iii): announces open tasks
// and decides winners from bids alone; it never sees an agent's position or cost model.
#include "mrta/alloc/winner_solver.hpp"
#include "mrta/core/bidder.hpp"
#include "mrta/core/scenario_def.hpp"

#include <memory>

namespace mrta::alloc {

/// R_tot = R_t (1 - alpha^size) / (1 - alpha), the diminishing bundle reward (paper, eq. 2).
double bundle_reward(double reward, double alpha, std::size_t size);

/// Coordinator implementing the Auctioneer plug point.
class Coordinator : public Auctioneer {
 public:
  /// `solver` decides winners; when it fails, the exact solver is used and the round says so.
  Coordinator(const AuctionDef& def, std::unique_ptr<WinnerSolver> solver);
  Announcement announce(std::int64_t time, const std::vector<TaskInfo>& open) override;
  RoundOutcome allocate(const std::vector<AgentBids>& bids) override;
  double bundle_reward(std::size_t size) const override;

 private:
  AuctionDef def_;
  std::unique_ptr<WinnerSolver> solver_;
  std::unique_ptr<WinnerSolver> fallback_;
  Announcement last_;
};

}  // namespace mrta::alloc
