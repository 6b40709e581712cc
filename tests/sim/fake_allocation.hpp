#pragma once
// Scriptable stand-ins for allocation, so that the engine is tested on its own: a bidder
// and an auctioneer that answer as a test scripts them and record everything that reached
// them, joined into a FakeMethod that implements the core's AllocationMethod interface (one
// announcement, one bid per agent, one decision per round) and nothing more.
#include "mrta/core/allocation_method.hpp"

#include <memory>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mrta::sim::testing {

/// One line per call the fakes and test sinks received, in call order, e.g. "bid 0 @5".
using CallLog = std::vector<std::string>;

/// How a FakeBidder answers a round: its bids for the announcement, given its agent's state.
using BidScript = std::function<BidSet(const Announcement&, const AgentState&)>;

/// How a FakeAuctioneer decides the round announced at `time` from the bids it received.
using AllocateScript = std::function<RoundOutcome(std::int64_t time, const std::vector<AgentBids>&)>;

/// What a FakeBidder was given in one round.
struct BidCall {
  Announcement announcement;
  AgentState state;
};

/// A bidder that answers with its script (no bids without one) and records every call.
class FakeBidder : public AgentSide {
 public:
  explicit FakeBidder(BidScript script = {}, CallLog* log = nullptr) : script_(std::move(script)), log_(log) {}

  void observe(const AgentState& self) override { self_ = self; }
  BidSet bid(const Announcement& announcement) {
    calls.push_back({announcement, self_});
    if (log_) log_->push_back("bid " + std::to_string(self_.id) + " @" + std::to_string(announcement.time));
    return script_ ? script_(announcement, self_) : BidSet{};
  }
  void forget(const TaskInfo& task) override {
    forgotten.push_back(task.id);
    if (log_) log_->push_back("forget " + std::to_string(task.id));
  }

  void update_map(const MapUpdate& update) override {
    map_updates.push_back(update);
    if (log_) log_->push_back("map " + std::to_string(self_.id) + " " + std::to_string(update.changed.size()));
  }

  std::vector<BidCall> calls;          ///< every bid() call, in order
  std::vector<TaskId> forgotten;       ///< every forget() call's task, in order
  std::vector<MapUpdate> map_updates;  ///< every update_map() call, in order

 private:
  BidScript script_;
  CallLog* log_;
  AgentState self_;
};

/// An auctioneer that announces every open task, decides with its script (no assignment
/// without one) and records what it announced and every bid it received.
class FakeAuctioneer {
 public:
  explicit FakeAuctioneer(AllocateScript script = {}, CallLog* log = nullptr) : script_(std::move(script)), log_(log) {}

  Announcement announce(std::int64_t time, const std::vector<TaskInfo>& open) {
    announced.push_back(Announcement{time, open});
    if (log_) log_->push_back("announce @" + std::to_string(time));
    return announced.back();
  }
  RoundOutcome allocate(const std::vector<AgentBids>& bids) {
    received.push_back(bids);
    const std::int64_t time = announced.empty() ? -1 : announced.back().time;
    if (log_) log_->push_back("allocate @" + std::to_string(time));
    return script_ ? script_(time, bids) : RoundOutcome{};
  }
  std::vector<Announcement> announced;           ///< every announcement, in order
  std::vector<std::vector<AgentBids>> received;  ///< the bids of every allocate() call

 private:
  AllocateScript script_;
  CallLog* log_;
};

/// The fakes as an allocation method: announce, every bidder bids once (timed with `clock`),
/// the auctioneer decides (timed), as the sealed-bid auction does.
class FakeMethod : public AllocationMethod {
 public:
  FakeMethod(std::vector<std::unique_ptr<FakeBidder>> bidders, std::unique_ptr<FakeAuctioneer> auctioneer,
             StageClock* clock)
      : bidders_(std::move(bidders)), auctioneer_(std::move(auctioneer)), clock_(clock) {}

  AgentSide& agent(AgentId agent) override { return *bidders_.at(static_cast<std::size_t>(agent)); }
  RoundOutcome run_round(const Announcement& announcement, RoundLog& log) override {
    const Announcement sent = auctioneer_->announce(announcement.time, announcement.tasks);
    std::vector<AgentBids> bids;
    for (std::size_t i = 0; i < bidders_.size(); ++i) {
      const double t0 = now();
      BidSet set = bidders_[i]->bid(sent);
      log.agents.at(i).agent_ms = now() - t0;
      bids.push_back(AgentBids{static_cast<AgentId>(i), set.bids});
      log.agents[i].bids = set.bids;
      log.agents[i].details = set.details;
      log.agents[i].planner_calls = set.stats.planner_calls;
      log.agents[i].cache_hits = set.stats.cache_hits;
    }
    const double t0 = now();
    RoundOutcome out = auctioneer_->allocate(bids);
    log.coordinator_ms = now() - t0;
    return out;
  }

 private:
  double now() const { return clock_ ? clock_->now_ms() : 0.0; }

  std::vector<std::unique_ptr<FakeBidder>> bidders_;
  std::unique_ptr<FakeAuctioneer> auctioneer_;
  StageClock* clock_;
};

/// An assignment of `tasks` to `agent`, as a script hands it out.
inline Assignment give(AgentId agent, std::vector<TaskId> tasks) { return Assignment{agent, std::move(tasks), 0}; }

/// An AllocateScript that hands out `plan[time]` in the round at `time` and no assignment in
/// other rounds (so every agent keeps the bundle it has).
inline AllocateScript scripted(std::map<std::int64_t, std::vector<Assignment>> plan) {
  return [plan = std::move(plan)](std::int64_t time, const std::vector<AgentBids>&) {
    RoundOutcome out;
    out.status = SolveStatus::Optimal;
    const auto it = plan.find(time);
    if (it != plan.end()) out.assignments = it->second;
    return out;
  };
}

/// A BidScript that needs no planner: the agent's current target alone at cost 0 while it is
/// announced, otherwise every announced task alone at its straight-line distance.
inline BidSet bid_target_or_each_task(const Announcement& announcement, const AgentState& self) {
  BidSet out;
  for (const TaskInfo& t : announcement.tasks)
    if (self.current_target && t.id == *self.current_target) out.bids.push_back(Bid{{t.id}, 0.0});
  if (out.bids.empty())
    for (const TaskInfo& t : announcement.tasks) out.bids.push_back(Bid{{t.id}, distance(self.position, t.position)});
  out.details.resize(out.bids.size());
  return out;
}

/// An AllocateScript: bids granted cheapest first (ties: lower agent, then earlier bid), at
/// most one per agent and none sharing a task with a granted one; every agent that bid and
/// won nothing gets an empty assignment (it stops).
inline RoundOutcome cheapest_first(std::int64_t, const std::vector<AgentBids>& bids) {
  struct Entry {
    double cost;
    std::size_t agent;
    std::size_t bid;
  };
  std::vector<Entry> order;
  for (std::size_t a = 0; a < bids.size(); ++a)
    for (std::size_t b = 0; b < bids[a].bids.size(); ++b) order.push_back({bids[a].bids[b].cost, a, b});
  std::stable_sort(order.begin(), order.end(), [](const Entry& x, const Entry& y) { return x.cost < y.cost; });
  RoundOutcome out;
  out.status = SolveStatus::Optimal;
  for (const AgentBids& a : bids) out.assignments.push_back(Assignment{a.agent, {}, -1});
  std::vector<TaskId> taken;
  for (const Entry& e : order) {
    Assignment& slot = out.assignments[e.agent];
    const Bid& bid = bids[e.agent].bids[e.bid];
    const bool clash = std::any_of(bid.tasks.begin(), bid.tasks.end(),
                                   [&](TaskId t) { return std::find(taken.begin(), taken.end(), t) != taken.end(); });
    if (slot.bid >= 0 || clash) continue;
    slot.tasks = bid.tasks;
    slot.bid = static_cast<int>(e.bid);
    taken.insert(taken.end(), bid.tasks.begin(), bid.tasks.end());
  }
  return out;
}

}  // namespace mrta::sim::testing
