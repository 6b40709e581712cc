// Distance fields after a map change: the repair must give the labels a new build gives,
// cell for cell, on hand-made changes with known answers and on random changes over the
// three committed maps; both TravelCost backends must then answer like new instances.
#include "mrta/core/rng.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "sweep.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace mrta::planning {
namespace {

// The cells of the rectangle [x0, x1] x [y0, y1] that differ from `rock`, then set to it.
std::vector<Cell> paint(GridMap& raw, int x0, int y0, int x1, int y1, bool rock) {
  std::vector<Cell> flipped;
  for (int y = std::max(0, y0); y <= std::min(raw.height() - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(raw.width() - 1, x1); ++x)
      if (raw.blocked({x, y}) != rock) {
        raw.set_blocked({x, y}, rock);
        flipped.push_back({x, y});
      }
  return flipped;
}

// 5x5 open grid, goal (0, 0). From (2, 0): 2 moves. A wall x = 1, y in 0..3 makes it go round
// the wall's foot: down x = 2 to y = 4, across to (0, 4) (no diagonal past the wall's end),
// up to the goal: 10 orthogonal moves. Clearing (1, 2) opens (2, 2) -> (1, 2) -> (0, 2): 6.
TEST(FieldRepair, WallAndGapHaveKnownCosts) {
  auto map = std::make_shared<GridMap>(5, 5);
  GridGraph before(map);
  FieldScratch scratch;
  DistanceField field(before, {0, 0});
  const std::uint32_t from = before.index({2, 0});
  EXPECT_EQ(field.moves(from), (MoveCount{2, 0}));

  auto walled = std::make_shared<GridMap>(*map);
  const std::vector<Cell> wall = paint(*walled, 1, 0, 1, 3, true);
  GridGraph after(walled);
  field.repair(before, after, wall, scratch);
  EXPECT_EQ(field.moves(from), (MoveCount{10, 0}));
  EXPECT_FALSE(field.moves(after.index({1, 1})).has_value());

  auto gap = std::make_shared<GridMap>(*walled);
  const std::vector<Cell> opened = paint(*gap, 1, 2, 1, 2, false);
  GridGraph reopened(gap);
  field.repair(after, reopened, opened, scratch);
  EXPECT_EQ(field.moves(from), (MoveCount{6, 0}));
}

// A buried goal leaves every cell unreached; freeing it again rebuilds the field.
TEST(FieldRepair, BuriedGoalAndItsReturn) {
  auto map = std::make_shared<GridMap>(6, 6);
  GridGraph open(map);
  FieldScratch scratch;
  DistanceField field(open, {3, 3});
  auto buried = std::make_shared<GridMap>(*map);
  const std::vector<Cell> rock = paint(*buried, 3, 3, 3, 3, true);
  GridGraph closed(buried);
  field.repair(open, closed, rock, scratch);
  for (std::uint32_t i = 0; i < closed.size(); ++i) EXPECT_FALSE(field.moves(i).has_value());
  field.repair(closed, open, rock, scratch);
  EXPECT_EQ(field.moves(open.index({0, 0})), (MoveCount{0, 3}));
}

class RepairOnAssetMap : public ::testing::TestWithParam<std::string> {};

// 10 random rectangles (1..15 cells a side), each blocked or cleared on the obstacle map,
// re-inflated by 0.4: after each, 4 repaired fields equal new builds on every cell, and both
// backends (moved with update_map) answer 20 random queries like new instances, paths included.
TEST_P(RepairOnAssetMap, RandomChangesMatchRebuild) {
  const std::string path = std::string(MRTA_SOURCE_DIR) + "/assets/maps/" + GetParam();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  GridMap raw = io::load_map_png(path);
  auto inflated = std::make_shared<const GridMap>(inflate(raw, 0.4));
  Rng rng(77);
  const std::vector<Cell> free0 = testing::free_cells(*inflated);
  std::vector<Cell> goals;
  for (int k = 0; k < 4; ++k) goals.push_back(free0[rng.below(free0.size())]);
  auto graph = std::make_unique<GridGraph>(inflated);
  FieldScratch scratch;
  std::vector<DistanceField> fields;
  for (const Cell& g : goals) fields.emplace_back(*graph, g);
  FieldTravelCost field_cost(inflated);
  AStarTravelCost astar_cost(inflated);
  for (const Cell& g : goals) field_cost.cost(free0[rng.below(free0.size())], g);  // cache the goals' fields
  std::uint64_t relabelled = 0;
  for (int change = 0; change < mrta::testing::sweep(10, 4); ++change) {
    const int x = static_cast<int>(rng.below(static_cast<std::uint64_t>(raw.width())));
    const int y = static_cast<int>(rng.below(static_cast<std::uint64_t>(raw.height())));
    const int w = 1 + static_cast<int>(rng.below(15));
    const int h = 1 + static_cast<int>(rng.below(15));
    // Every third change buries a goal, to reach that path too.
    const Cell at = change % 3 == 2 ? goals[rng.below(goals.size())] : Cell{x, y};
    const std::vector<Cell> flipped = paint(raw, at.x, at.y, at.x + w - 1, at.y + h - 1, change % 2 == 0);
    GridMap next = *inflated;
    const std::vector<Cell> changed = reinflate(raw, 0.4, flipped, next);
    ASSERT_EQ(next.cells(), inflate(raw, 0.4).cells());
    auto next_map = std::make_shared<const GridMap>(std::move(next));
    auto next_graph = std::make_unique<GridGraph>(next_map);
    for (DistanceField& f : fields) {
      relabelled += f.repair(*graph, *next_graph, changed, scratch);
      const DistanceField fresh(*next_graph, f.goal());
      for (std::uint32_t i = 0; i < next_graph->size(); ++i)
        ASSERT_EQ(f.moves(i), fresh.moves(i)) << GetParam() << " change " << change << " cell " << i;
    }
    field_cost.update_map(MapUpdate{next_map, changed});
    astar_cost.update_map(MapUpdate{next_map, changed});
    FieldTravelCost fresh_field(next_map);
    AStarTravelCost fresh_astar(next_map);
    const std::vector<Cell> free1 = testing::free_cells(*next_map);
    for (int q = 0; q < 20; ++q) {
      const Cell a = free1[rng.below(free1.size())];
      const Cell b = q % 2 == 0 ? goals[q / 2 % goals.size()] : free1[rng.below(free1.size())];
      const PlanResult want = fresh_field.plan(a, b);
      const PlanResult got = field_cost.plan(a, b);
      ASSERT_EQ(got.status, want.status);
      ASSERT_EQ(got.cost, want.cost);
      ASSERT_EQ(got.path, want.path);
      const PlanResult want_astar = fresh_astar.plan(a, b);
      const PlanResult got_astar = astar_cost.plan(a, b);
      ASSERT_EQ(got_astar.status, want_astar.status);
      ASSERT_EQ(got_astar.cost, want_astar.cost);
    }
    inflated = next_map;
    graph = std::move(next_graph);
  }
  EXPECT_GT(relabelled, 0u);
  EXPECT_GT(field_cost.stats().repairs, 0u);
}

INSTANTIATE_TEST_SUITE_P(Maps, RepairOnAssetMap, ::testing::Values("map_a.png", "map_b.png", "map_c.png"),
                         [](const auto& info) { return info.param.substr(0, 5); });

}  // namespace
// A lazy field still growing when the map changes starts again on the new map: every read
// afterwards equals a fresh build there, and the repair itself expands nothing.
TEST(FieldRepair, GrowingLazyFieldStartsAgain) {
  auto map = std::make_shared<GridMap>(40, 30);
  GridGraph before(map);
  FieldScratch scratch;
  DistanceField field(before, {5, 5}, DistanceField::Lazy{});
  EXPECT_EQ(field.read(before, before.index({7, 5})).moves, (MoveCount{2, 0}));
  ASSERT_FALSE(field.is_complete());
  auto walled = std::make_shared<GridMap>(*map);
  const std::vector<Cell> wall = paint(*walled, 6, 0, 6, 20, true);
  GridGraph after(walled);
  EXPECT_EQ(field.repair(before, after, wall, scratch), 0u);
  const DistanceField fresh(after, {5, 5});
  EXPECT_EQ(field.read(after, after.index({7, 5})).moves, fresh.moves(after.index({7, 5})));
  // Round the wall's foot at y = 21 with no diagonal past its end: 16 + 2 + 16 straight moves.
  EXPECT_EQ(field.read(after, after.index({7, 5})).moves, (MoveCount{34, 0}));
  for (std::uint32_t i = 0; i < after.size(); ++i) ASSERT_EQ(field.read(after, i).moves, fresh.moves(i)) << i;
}

}  // namespace mrta::planning
