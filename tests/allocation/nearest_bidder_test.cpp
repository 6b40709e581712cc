// The reactive baseline, the switching penalty, the bidder factory, and what a Bid may hold.
#include "mrta/allocation/nearest_bidder.hpp"
#include "mrta/allocation/bidding_rules.hpp"

#include "grid_test_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace mrta::allocation {
namespace {

// A bid is an aggregate of exactly an ordered task-id list and one cost: no position, no
// state, no cost model can ride along (the structured binding fails to compile otherwise).
static_assert(std::is_aggregate_v<Bid>);
static_assert(std::is_same_v<decltype(Bid::tasks), std::vector<TaskId>>);
static_assert(std::is_same_v<decltype(Bid::cost), double>);
static_assert(sizeof(Bid) == sizeof(std::vector<TaskId>) + sizeof(double));

TEST(BidType, HoldsOnlyTaskIdsAndCost) {
  const auto [tasks, cost] = Bid{{4, 2}, 12.5};
  EXPECT_EQ(tasks, (std::vector<TaskId>{4, 2}));
  EXPECT_EQ(cost, 12.5);
}

// beta 0.5, R_t 300, gamma 0.005, d = 100: p = 150 exp(-0.5) = 90.98; none without a target,
// none when the first task is the target, none with beta 0.
TEST(SwitchingPenalty, FormulaValues) {
  AuctionDef def;
  AgentState self;
  EXPECT_EQ(switching_penalty(def, self, 3), 0.0);
  self.current_target = 7;
  self.distance_to_target = 100.0;
  EXPECT_NEAR(switching_penalty(def, self, 3), 90.98, 0.005);
  EXPECT_DOUBLE_EQ(switching_penalty(def, self, 3), 150.0 * std::exp(-0.5));
  EXPECT_EQ(switching_penalty(def, self, 7), 0.0);
  self.distance_to_target = 0.0;
  EXPECT_DOUBLE_EQ(switching_penalty(def, self, 3), 150.0);
  def.beta = 0.0;
  EXPECT_EQ(switching_penalty(def, self, 3), 0.0);
}

/// 12x12 map, a wall at x = 5 for y = 0..9, a walled pocket around (10, 2). The agent rests
/// at cell (4, 0). Tasks (id: cell, Euclidean, true cost): 0: (6,0), 2, 22 (around the wall:
/// 10 down, 2 across, 10 up); 1: (1,0), 3, 3; 2: (4,4), 4, 4; 3: (0,6), 7.21, 2 + 4 sqrt2;
/// 4: (10,11), far; 5: (10,2) inside the pocket, 6.32, unreachable.
struct WallWorld {
  GridMap map{12, 12};
  Announcement announcement;
  AgentState agent;
  WallWorld() {
    for (int y = 0; y <= 9; ++y) map.set_blocked(Cell{5, y}, true);
    for (int x = 9; x <= 11; ++x)
      for (int y = 1; y <= 3; ++y) map.set_blocked(Cell{x, y}, !(x == 10 && y == 2));
    const std::vector<Cell> cells = {{6, 0}, {1, 0}, {4, 4}, {0, 6}, {10, 11}, {10, 2}};
    for (std::size_t i = 0; i < cells.size(); ++i) {
      announcement.tasks.push_back(TaskInfo{TaskId(i), cells[i], centre_of(cells[i])});
    }
    agent.start = Cell{4, 0};
    agent.position = centre_of(agent.start);
  }
  std::unique_ptr<Bidder> bidder(int nearest, StageClock* clock = nullptr, bool keep_target = true) const {
    AuctionDef def;
    def.params["auction.nearest"] = std::to_string(nearest);
    def.keep_target = keep_target;
    return std::make_unique<NearestBidder>(def, std::make_unique<test::GridTestCost>(map), clock);
  }
};

// nearest = 4 picks ids 0, 1, 2, 5 by Euclidean distance; 5 is unreachable and gets no bid;
// the others are priced with their true path costs 22, 3, 4, nearest first.
TEST(NearestBidder, PicksEuclideanNearestPricedWithTrueCosts) {
  WallWorld w;
  const BidSet out = w.bidder(4)->bid(w.announcement, w.agent);
  ASSERT_EQ(out.bids.size(), 3u);
  ASSERT_EQ(out.details.size(), 3u);
  EXPECT_EQ(out.bids[0].tasks, std::vector<TaskId>{0});
  EXPECT_DOUBLE_EQ(out.bids[0].cost, 22.0);
  EXPECT_EQ(out.bids[1].tasks, std::vector<TaskId>{1});
  EXPECT_DOUBLE_EQ(out.bids[1].cost, 3.0);
  EXPECT_EQ(out.bids[2].tasks, std::vector<TaskId>{2});
  EXPECT_DOUBLE_EQ(out.bids[2].cost, 4.0);
  EXPECT_EQ(out.stats.tree_nodes, 4);
  EXPECT_EQ(out.stats.planner_calls, 4);
  for (const BidDetail& d : out.details) EXPECT_EQ(d.penalty, 0.0);
}

// nearest = 5 adds id 3 at 2 + 4 sqrt2; the pocket task never appears, even with 6.
TEST(NearestBidder, UnreachableTaskNeverBid) {
  WallWorld w;
  const BidSet out = w.bidder(6)->bid(w.announcement, w.agent);
  ASSERT_EQ(out.bids.size(), 5u);
  for (const Bid& b : out.bids) EXPECT_NE(b.tasks.front(), 5);
  EXPECT_EQ(out.bids[3].tasks, std::vector<TaskId>{3});
  EXPECT_NEAR(out.bids[3].cost, 2.0 + 4.0 * kDiagonalCost, 1e-12);
}

// Heading to task 1 with 100 px to go: the bids on 0 and 2 carry 150 exp(-0.5), the bid on
// 1 none; the agent between cells adds its start_offset 0.25 to every travel cost.
TEST(NearestBidder, PenaltyAndStartOffset) {
  WallWorld w;
  w.agent.position = centre_of(w.agent.start) + Vec2(-0.25, 0.0);
  w.agent.start_offset = 0.25;
  w.agent.current_target = 1;
  w.agent.distance_to_target = 100.0;
  const BidSet out = w.bidder(3)->bid(w.announcement, w.agent);
  ASSERT_EQ(out.bids.size(), 3u);
  const double p = 150.0 * std::exp(-0.5);
  EXPECT_DOUBLE_EQ(out.details[0].travel_cost, 22.25);
  EXPECT_DOUBLE_EQ(out.details[0].penalty, p);
  EXPECT_DOUBLE_EQ(out.bids[0].cost, 22.25 + p);
  EXPECT_EQ(out.details[1].penalty, 0.0);
  EXPECT_DOUBLE_EQ(out.bids[1].cost, 3.25);
  EXPECT_DOUBLE_EQ(out.bids[2].cost, 4.25 + p);
}

// Heading to the far task 4 at (10,11) with nearest = 2: the bids are the two nearest (0, 1,
// with the switching penalty) plus the current target 4 itself (no penalty), so a target that
// drifts out of the Euclidean-nearest set stays biddable.
TEST(NearestBidder, CurrentTargetStaysBiddable) {
  WallWorld w;
  w.agent.current_target = 4;
  w.agent.distance_to_target = 40.0;
  const BidSet out = w.bidder(2)->bid(w.announcement, w.agent);
  ASSERT_EQ(out.bids.size(), 3u);
  EXPECT_EQ(out.bids[2].tasks, std::vector<TaskId>{4});
  EXPECT_EQ(out.details[2].penalty, 0.0);
  EXPECT_GT(out.details[0].penalty, 0.0);
}

// auction.keep_target: false, the literal reading: the far target 4 is not bid on, only the
// two nearest, both with the switching penalty.
TEST(NearestBidder, TargetNotKeptWhenSwitchedOff) {
  WallWorld w;
  w.agent.current_target = 4;
  w.agent.distance_to_target = 40.0;
  const BidSet out = w.bidder(2, nullptr, false)->bid(w.announcement, w.agent);
  ASSERT_EQ(out.bids.size(), 2u);
  EXPECT_EQ(out.bids[0].tasks, std::vector<TaskId>{0});
  EXPECT_EQ(out.bids[1].tasks, std::vector<TaskId>{1});
  EXPECT_GT(out.details[0].penalty, 0.0);
  EXPECT_GT(out.details[1].penalty, 0.0);
}

// Tasks 8 at (3,5) and 2 at (7,5) are both 2 from an agent at (5,5): the smaller id wins.
TEST(NearestBidder, TiesBrokenById) {
  Announcement a;
  a.tasks = {{2, {7, 5}, centre_of({7, 5})}, {8, {3, 5}, centre_of({3, 5})}};
  std::swap(a.tasks[0], a.tasks[1]);  // order in the announcement must not matter
  AgentState self;
  self.start = Cell{5, 5};
  self.position = centre_of(self.start);
  AuctionDef def;
  def.params["auction.nearest"] = "1";
  auto bidder = std::make_unique<NearestBidder>(def, std::make_unique<test::GridTestCost>(GridMap(11, 11)), nullptr);
  const BidSet out = bidder->bid(a, self);
  ASSERT_EQ(out.bids.size(), 1u);
  EXPECT_EQ(out.bids[0].tasks, std::vector<TaskId>{2});
}

// Same input twice, fresh or reused bidder: identical bids.
TEST(NearestBidder, Deterministic) {
  WallWorld w;
  auto a = w.bidder(6);
  const BidSet first = a->bid(w.announcement, w.agent);
  const BidSet again = a->bid(w.announcement, w.agent);
  const BidSet fresh = w.bidder(6)->bid(w.announcement, w.agent);
  for (const BidSet* other : {&again, &fresh}) {
    ASSERT_EQ(other->bids.size(), first.bids.size());
    for (std::size_t i = 0; i < first.bids.size(); ++i) {
      EXPECT_EQ(other->bids[i].tasks, first.bids[i].tasks);
      EXPECT_EQ(other->bids[i].cost, first.bids[i].cost);
    }
  }
}

}  // namespace
}  // namespace mrta::allocation
