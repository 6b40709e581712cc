// Contract suite: every TravelCost backend passes the same tests.
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/field_store.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

namespace mrta::planning {
namespace {

using testing::grid;

template <class Planner>
class TravelCostContract : public ::testing::Test {
 protected:
  static Planner make(std::shared_ptr<const GridMap> map) { return Planner(std::move(map)); }
};

// The field planner taking its fields from a store of its map (the other holders of the
// store's fields play no part in the contract).
class SharedFieldTravelCost : public FieldTravelCost {
 public:
  explicit SharedFieldTravelCost(std::shared_ptr<const GridMap> map)
      : FieldTravelCost(map, 0, std::make_shared<FieldStore>(map)) {}
};

using Backends = ::testing::Types<AStarTravelCost, FieldTravelCost, SharedFieldTravelCost>;
TYPED_TEST_SUITE(TravelCostContract, Backends);

// Checks a plan end to end: status, cost bit-equal to `expected`, a legal path from `from` to
// `to` whose own move counts give the reported cost, and cost() agreeing with plan().
void expect_plan(TravelCost& planner, const GridMap& map, Cell from, Cell to, double expected) {
  const PlanResult plan = planner.plan(from, to);
  ASSERT_EQ(plan.status, PlanStatus::Exact);
  EXPECT_EQ(plan.cost, expected);
  ASSERT_FALSE(plan.path.empty());
  EXPECT_EQ(plan.path.front(), from);
  EXPECT_EQ(plan.path.back(), to);
  const auto moves = count_moves(map, plan.path);
  ASSERT_TRUE(moves.has_value()) << "path has an illegal step";
  EXPECT_EQ(moves->cost(), plan.cost);
  const CostResult cost = planner.cost(from, to);
  EXPECT_EQ(cost.status, PlanStatus::Exact);
  EXPECT_EQ(cost.cost, expected);
}

// A 5x1 corridor: (0,0) -> (4,0) is 4 orthogonal moves, cost 4, a path of 5 cells.
TYPED_TEST(TravelCostContract, StraightCorridor) {
  const auto map = grid({"....."});
  auto planner = this->make(map);
  expect_plan(planner, *map, {0, 0}, {4, 0}, 4.0);
  EXPECT_EQ(planner.plan({0, 0}, {4, 0}).path.size(), 5u);
}

// An open 4x4 map: (0,0) -> (3,3) is 3 diagonal moves, cost 3*sqrt(2); (3,3) -> (0,1) is
// 2 diagonal + 1 orthogonal, cost 1 + 2*sqrt(2).
TYPED_TEST(TravelCostContract, Diagonal) {
  const auto map = grid({"....", "....", "....", "...."});
  auto planner = this->make(map);
  expect_plan(planner, *map, {0, 0}, {3, 3}, 3 * kDiagonalCost);
  expect_plan(planner, *map, {3, 3}, {0, 1}, 1.0 + 2 * kDiagonalCost);
}

// A wall down column 2 with one gap at the bottom, (2,4). The gap cannot be entered
// diagonally ((2,3) is rock), so (0,0) -> (4,0) is (0,0)-(1,1)-(1,4) [3 + sqrt2],
// (1,4)-(3,4) [2], (3,4)-(4,3)-(4,0) [3 + sqrt2]: 8 orthogonal + 2 diagonal moves.
TYPED_TEST(TravelCostContract, DetourAroundWall) {
  const auto map = grid({"..#..", "..#..", "..#..", "..#..", "....."});
  auto planner = this->make(map);
  expect_plan(planner, *map, {0, 0}, {4, 0}, octile_cost(8, 2));
  EXPECT_EQ(planner.cost({0, 0}, {4, 0}).cost, 8.0 + 2 * kDiagonalCost);
}

// Two free cells meeting only at a corner are not connected; with one side cell free the
// diagonal is still forbidden and the path goes around it: cost 2, not sqrt(2).
TYPED_TEST(TravelCostContract, NoCornerCutting) {
  const auto gap = grid({".#", "#."});
  auto sealed = this->make(gap);
  const CostResult none = sealed.cost({0, 0}, {1, 1});
  EXPECT_EQ(none.status, PlanStatus::Unreachable);
  EXPECT_EQ(none.cost, 0.0);
  const auto half = grid({".#", ".."});
  auto open = this->make(half);
  expect_plan(open, *half, {0, 0}, {1, 1}, 2.0);
  EXPECT_EQ(open.plan({0, 0}, {1, 1}).path.size(), 3u);
}

// A full wall splits the map: queries across it are Unreachable with cost 0 and no path.
TYPED_TEST(TravelCostContract, UnreachableAcrossFullWall) {
  const auto map = grid({"..#..", "..#..", "..#.."});
  auto planner = this->make(map);
  const CostResult cost = planner.cost({0, 1}, {4, 1});
  EXPECT_EQ(cost.status, PlanStatus::Unreachable);
  EXPECT_EQ(cost.cost, 0.0);
  const PlanResult plan = planner.plan({4, 2}, {0, 0});
  EXPECT_EQ(plan.status, PlanStatus::Unreachable);
  EXPECT_EQ(plan.cost, 0.0);
  EXPECT_TRUE(plan.path.empty());
  expect_plan(planner, *map, {0, 0}, {1, 2}, 1.0 + kDiagonalCost);
}

// Blocked or off-map cells: InvalidStart wins over InvalidGoal; cost 0, empty path.
TYPED_TEST(TravelCostContract, InvalidStartAndGoal) {
  const auto map = grid({"..#", "...", "..."});
  auto planner = this->make(map);
  EXPECT_EQ(planner.cost({2, 0}, {0, 0}).status, PlanStatus::InvalidStart);
  EXPECT_EQ(planner.cost({-1, 0}, {0, 0}).status, PlanStatus::InvalidStart);
  EXPECT_EQ(planner.cost({0, 0}, {2, 0}).status, PlanStatus::InvalidGoal);
  EXPECT_EQ(planner.cost({0, 0}, {0, 3}).status, PlanStatus::InvalidGoal);
  EXPECT_EQ(planner.cost({2, 0}, {9, 9}).status, PlanStatus::InvalidStart);
  const PlanResult plan = planner.plan({0, 0}, {3, 0});
  EXPECT_EQ(plan.status, PlanStatus::InvalidGoal);
  EXPECT_EQ(plan.cost, 0.0);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_EQ(planner.cost({2, 0}, {0, 0}).cost, 0.0);
}

// start == goal: Exact, cost 0, the path is the one cell.
TYPED_TEST(TravelCostContract, StartIsGoal) {
  const auto map = grid({"...", "..."});
  auto planner = this->make(map);
  const PlanResult plan = planner.plan({1, 1}, {1, 1});
  EXPECT_EQ(plan.status, PlanStatus::Exact);
  EXPECT_EQ(plan.cost, 0.0);
  EXPECT_EQ(plan.path, (std::vector<Cell>{Cell{1, 1}}));
  EXPECT_EQ(planner.cost({1, 1}, {1, 1}).cost, 0.0);
}

// On an obstacle-free 40x30 map every cost is the octile distance: (dx, dy) = (37, 11) costs
// 26 + 11*sqrt(2).
TYPED_TEST(TravelCostContract, OpenMapCostIsOctileDistance) {
  const auto map = std::make_shared<GridMap>(40, 30);
  auto planner = this->make(map);
  expect_plan(planner, *map, {1, 2}, {38, 13}, octile_cost(26, 11));
  Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    const Cell a{int(rng.below(40)), int(rng.below(30))};
    const Cell b{int(rng.below(40)), int(rng.below(30))};
    EXPECT_EQ(planner.cost(a, b).cost, octile_moves(a, b).cost());
  }
}

// Costs are symmetric and every plan on a cave map is a legal path of the reported cost.
TYPED_TEST(TravelCostContract, PathsAreLegalOnCaveMap) {
  const auto map = testing::cave(64, 48, 11);
  const std::vector<Cell> cells = testing::free_cells(*map);
  auto planner = this->make(map);
  Rng rng(17);
  int exact = 0;
  for (int k = 0; k < 60; ++k) {
    const Cell a = cells[rng.below(cells.size())];
    const Cell b = cells[rng.below(cells.size())];
    const PlanResult plan = planner.plan(a, b);
    EXPECT_EQ(planner.cost(b, a).status, plan.status);
    if (!plan.ok()) continue;
    ++exact;
    expect_plan(planner, *map, a, b, plan.cost);
    EXPECT_EQ(planner.cost(b, a).cost, plan.cost);
  }
  EXPECT_GT(exact, 20);  // the test exercised real paths
}

// Costs equal the independent reference search, exactly, from a few sources on a forest.
TYPED_TEST(TravelCostContract, MatchesReferenceSearch) {
  const auto map = testing::forest(40, 40, 25, 3);
  const std::vector<Cell> cells = testing::free_cells(*map);
  auto planner = this->make(map);
  Rng rng(23);
  for (int s = 0; s < 3; ++s) {
    const Cell goal = cells[rng.below(cells.size())];
    const auto reference = testing::reference_moves(*map, goal);
    for (int k = 0; k < 80; ++k) {
      const Cell from = cells[rng.below(cells.size())];
      const CostResult cost = planner.cost(from, goal);
      const auto& want = reference[map->index(from)];
      ASSERT_EQ(cost.ok(), want.has_value());
      if (want) {
        EXPECT_EQ(cost.cost, want->cost());
      }
    }
  }
}

// Every answered call counts as a query; a real query runs at least one search.
TYPED_TEST(TravelCostContract, StatsCountQueries) {
  const auto map = grid({"....", "....", "...."});
  auto planner = this->make(map);
  EXPECT_EQ(planner.stats().queries, 0u);
  planner.cost({0, 0}, {3, 2});
  planner.plan({0, 0}, {3, 2});
  planner.cost({-1, 0}, {3, 2});
  EXPECT_EQ(planner.stats().queries, 3u);
  EXPECT_GE(planner.stats().searches, 1u);
  EXPECT_GE(planner.stats().expanded_cells, 3u);
}

// Queries answered by the map alone never search and report cached().
TYPED_TEST(TravelCostContract, TrivialQueriesAreCached) {
  const auto map = grid({"..#..", "..#.."});
  auto planner = this->make(map);
  EXPECT_TRUE(planner.cached({2, 0}, {0, 0}));  // invalid start
  EXPECT_TRUE(planner.cached({0, 0}, {9, 0}));  // invalid goal
  EXPECT_TRUE(planner.cached({0, 0}, {4, 0}));  // other component
  EXPECT_TRUE(planner.cached({1, 1}, {1, 1}));  // start == goal
  EXPECT_FALSE(planner.cached({0, 0}, {1, 1}));
  planner.cost({0, 0}, {4, 0});
  planner.cost({1, 1}, {1, 1});
  EXPECT_EQ(planner.stats().searches, 0u);
}

// A map change: the wall of DetourAroundWall gets its gap closed (no path from (0,0) to
// (4,0) any more), then opened at the top, (2,0): 4 moves straight through. After each
// update_map the planner answers as a new instance on the new map, whatever it cached.
TYPED_TEST(TravelCostContract, MapUpdateAnswersLikeANewInstance) {
  const auto open = grid({"..#..", "..#..", "..#..", "..#..", "....."});
  const auto closed = grid({"..#..", "..#..", "..#..", "..#..", "..#.."});
  const auto top = grid({".....", "..#..", "..#..", "..#..", "..#.."});
  auto planner = this->make(open);
  expect_plan(planner, *open, {0, 0}, {4, 0}, 8.0 + 2 * kDiagonalCost);
  planner.update_map(MapUpdate{closed, {{2, 4}}});
  EXPECT_EQ(planner.cost({0, 0}, {4, 0}).status, PlanStatus::Unreachable);
  EXPECT_EQ(planner.cost({2, 4}, {4, 0}).status, PlanStatus::InvalidStart);
  planner.update_map(MapUpdate{top, {{2, 0}}});
  expect_plan(planner, *top, {0, 0}, {4, 0}, 4.0);
  auto fresh = this->make(top);
  for (const Cell& from : testing::free_cells(*top))
    EXPECT_EQ(planner.cost(from, {4, 4}).cost, fresh.cost(from, {4, 4}).cost);
}

}  // namespace
}  // namespace mrta::planning
