// The reactive baseline of the paper's evaluation ("Scenario 1"): single-task bids on the
// nearest open tasks, priced with the true path cost and the switching penalty.
#include "mrta/allocation/nearest_bidder.hpp"

#include "mrta/allocation/bid_limits.hpp"
#include "mrta/allocation/bidding_rules.hpp"
#include "mrta/allocation/methods.hpp"
#include "mrta/allocation/sealed_bid_auction.hpp"

#include <algorithm>
#include <numeric>

namespace mrta::allocation {
namespace {

constexpr const char* kName = "nearest";
constexpr const char* kNearestKey = "auction.nearest";  // K, the method's own key

}  // namespace

NearestBidder::NearestBidder(const AuctionDef& def, std::unique_ptr<TravelCost> cost_model, StageClock* clock)
    : def_(def),
      nearest_(static_cast<std::size_t>(param_number(def, methods().at(kName), kNearestKey))),
      cost_model_(std::move(cost_model)),
      cache_(*cost_model_),
      clock_(clock) {}

BidSet NearestBidder::bid(const Announcement& announcement, const AgentState& self) {
  BidStatsProbe probe(cache_, *cost_model_, clock_);
  cache_.begin_round(self);
  std::vector<std::size_t> picks = nearest_tasks(announcement.tasks, self.position);
  // The current target stays biddable even when it left the Euclidean-nearest set: on winding
  // paths the agent would otherwise turn back and forth (docs/method.md; auction.keep_target).
  const std::int32_t target = kept_target(def_, announcement.tasks, self);
  if (target >= 0 && std::find(picks.begin(), picks.end(), static_cast<std::size_t>(target)) == picks.end())
    picks.push_back(static_cast<std::size_t>(target));
  probe.mark();

  const BidLimits limits(announcement, self);
  BidSet out;
  for (std::size_t i : picks) {
    const TaskInfo& task = announcement.tasks[i];
    const CostResult travel = cache_.from_agent(task);
    if (!travel.ok()) continue;  // unreachable: no bid
    if (!limits.in_time(task, travel.cost) || !limits.affordable(travel.cost)) continue;
    const double penalty = switching_penalty(def_, self, task.id);
    out.bids.push_back(Bid{{task.id}, travel.cost + penalty});
    out.details.push_back(BidDetail{travel.cost, penalty});
  }
  probe.finish(out.stats, static_cast<std::int64_t>(picks.size()));
  return out;
}

void NearestBidder::forget(const TaskInfo& task) { cache_.forget(task); }

void NearestBidder::update_map(const MapUpdate& update) { cache_.update_map(update); }

std::vector<std::size_t> NearestBidder::nearest_tasks(const std::vector<TaskInfo>& tasks, const Vec2& position) const {
  std::vector<double> dist(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) dist[i] = distance(position, tasks[i].position);
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t keep = std::min(order.size(), nearest_);
  std::partial_sort(
      order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
      [&](std::size_t a, std::size_t b) { return dist[a] != dist[b] ? dist[a] < dist[b] : tasks[a].id < tasks[b].id; });
  order.resize(keep);
  return order;
}

MethodEntry nearest_method_entry() {
  MethodEntry e;
  e.name = kName;
  e.description = "the paper's reactive baseline: sealed single-task bids on each agent's nearest open tasks";
  e.label = "baseline";
  e.params = {{kNearestKey, ParamType::Integer, "6", 1, 1000, {}, "tasks each agent bids on, nearest first"}};
  for (ParamSpec& p : sealed_bid_params()) e.params.push_back(std::move(p));
  e.columns = SealedBidAuction::columns();
  e.make = [](const MethodContext& context) {
    return make_sealed_bid_auction(context,
                                   [](const AuctionDef& def, std::unique_ptr<TravelCost> cost, StageClock* clock) {
                                     return std::make_unique<NearestBidder>(def, std::move(cost), clock);
                                   });
  };
  return e;
}

}  // namespace mrta::allocation
