#pragma once
// The paper's reactive baseline: each agent bids on its nearest open tasks one at a time.
#include "mrta/allocation/segment_cache.hpp"
#include "mrta/core/bidder.hpp"
#include "mrta/core/scenario_def.hpp"

#include <memory>

namespace mrta::allocation {

/// Bids on the K open tasks closest to the agent by Euclidean distance (ties by id; K is the
/// method's own parameter `auction.nearest` in def.params), each as a single-task bundle
/// priced with its true travel cost plus the switching penalty; unreachable tasks get no bid.
/// Bids come nearest first.
class NearestBidder : public Bidder {
 public:
  /// `clock` may be null (stage times then read 0).
  NearestBidder(const AuctionDef& def, std::unique_ptr<TravelCost> cost_model, StageClock* clock);
  /// Single-task bids of this agent on its nearest tasks, with breakdown and counters.
  BidSet bid(const Announcement& announcement, const AgentState& self) override;
  /// Drops the task's cached segments and releases its cell in the cost model.
  void forget(const TaskInfo& task) override;
  /// Moves the segment cache and its cost model to the new map.
  void update_map(const MapUpdate& update) override;

 private:
  std::vector<std::size_t> nearest_tasks(const std::vector<TaskInfo>& tasks, const Vec2& position) const;

  AuctionDef def_;
  std::size_t nearest_;  ///< K, tasks bid on per round
  std::unique_ptr<TravelCost> cost_model_;
  SegmentCache cache_;
  StageClock* clock_;
};

}  // namespace mrta::allocation
