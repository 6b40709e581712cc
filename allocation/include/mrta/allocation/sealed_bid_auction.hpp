#pragma once
// The paper's round (Problem Formulation, stages i-iii): the coordinator announces the open
// tasks, every agent's bidder answers once with sealed bids (task ids and one cost each), and
// the coordinator solves the set packing with the diminishing reward. Both of the paper's
// methods (the baseline and the selective bundle auction) are this round with another bidder.
#include "mrta/allocation/agent_pool.hpp"
#include "mrta/allocation/coordinator.hpp"
#include "mrta/core/allocation_method.hpp"
#include "mrta/core/bidder.hpp"

#include <memory>
#include <vector>

namespace mrta::allocation {

/// One announcement, one sealed bid set per agent, one winner determination.
class SealedBidAuction : public AllocationMethod {
 public:
  /// One bidder per agent, in agent order; `solver` decides winners (null: the configured
  /// one); `clock` may be null (stage times then read 0); `stop` is polled before each
  /// agent bids; the agents bid on `threads` threads at once (AgentPool).
  SealedBidAuction(const AuctionDef& def, std::vector<std::unique_ptr<Bidder>> bidders,
                   std::unique_ptr<WinnerSolver> solver, StageClock* clock, StopToken stop = {}, int threads = 1);
  /// The onboard half of an agent: its bidder with the state the engine gave it.
  AgentSide& agent(AgentId agent) override;
  /// Announce, collect every agent's bids, determine the winners.
  RoundOutcome run_round(const Announcement& announcement, RoundLog& log) override;

  /// The telemetry columns every sealed-bid method reports.
  static std::vector<ColumnSpec> columns();

 private:
  /// A bidder with the agent's private state: what the coordinator may call returns bids only.
  class Onboard : public AgentSide {
   public:
    explicit Onboard(std::unique_ptr<Bidder> bidder) : bidder_(std::move(bidder)) {}
    void observe(const AgentState& self) override { self_ = self; }
    void forget(const TaskInfo& task) override { bidder_->forget(task); }
    void update_map(const MapUpdate& update) override { bidder_->update_map(update); }
    BidSet bid(const Announcement& announcement) { return bidder_->bid(announcement, self_); }

   private:
    std::unique_ptr<Bidder> bidder_;
    AgentState self_;
  };

  double now() const { return clock_ ? clock_->now_ms() : 0.0; }

  std::vector<Onboard> agents_;
  Coordinator coordinator_;
  StageClock* clock_;
  StopToken stop_;
  AgentPool pool_;
};

/// Builds the sealed-bid auction for a context with one bidder per agent from `make_bidder`
/// (given the auction section, the agent's cost model and the clock).
std::unique_ptr<AllocationMethod> make_sealed_bid_auction(
    const MethodContext& context,
    const std::function<std::unique_ptr<Bidder>(const AuctionDef&, std::unique_ptr<TravelCost>, StageClock*)>&
        make_bidder);

/// The parameters every sealed-bid method shares (reward, alpha, penalty, solver, idle rule).
std::vector<ParamSpec> sealed_bid_params();

}  // namespace mrta::allocation
