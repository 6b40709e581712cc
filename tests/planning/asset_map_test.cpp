// The two backends on the three committed maps (assets/maps, found through MRTA_SOURCE_DIR),
// loaded as the simulator loads them and inflated for the paper's agent radius 0.4.
#include "mrta/io/map_loader.hpp"
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace mrta::planning {
namespace {

class AssetMap : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string path = std::string(MRTA_SOURCE_DIR) + "/assets/maps/" + GetParam();
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing asset " << path;
    map_ = std::make_shared<GridMap>(inflate(io::load_map_png(path), 0.4));
    cells_ = testing::free_cells(*map_);
    ASSERT_GT(cells_.size(), map_->size() / 10);
  }
  std::shared_ptr<const GridMap> map_;
  std::vector<Cell> cells_;
};

// 12 goals x 8 starts: both backends give the same status and bit-identical costs, and the
// field answers the 7 later starts of a goal from its cache.
TEST_P(AssetMap, BackendsAgreeOnRandomPairs) {
  const testing::CrossCheckCounts counts = testing::cross_check(map_, 12, 8, 101);
  EXPECT_GT(counts.exact, 48);
  EXPECT_LE(counts.field_searches, 12u);
}

// Plans of both backends are legal paths whose move counts give the reported cost, and the
// field of one goal matches the independent reference search on every cell of the map.
TEST_P(AssetMap, PathsAreLegalAndFieldMatchesReference) {
  AStarTravelCost astar(map_);
  FieldTravelCost field(map_);
  Rng rng(202);
  for (int k = 0; k < 6; ++k) {
    const Cell a = cells_[rng.below(cells_.size())];
    const Cell b = cells_[rng.below(cells_.size())];
    for (TravelCost* planner : {static_cast<TravelCost*>(&astar), static_cast<TravelCost*>(&field)}) {
      const PlanResult plan = planner->plan(a, b);
      if (!plan.ok()) continue;
      const auto moves = count_moves(*map_, plan.path);
      ASSERT_TRUE(moves.has_value());
      EXPECT_EQ(moves->cost(), plan.cost);
      EXPECT_EQ(plan.path.front(), a);
      EXPECT_EQ(plan.path.back(), b);
    }
  }
  const Cell goal = cells_[rng.below(cells_.size())];
  const GridGraph graph(map_);
  const DistanceField built(graph, goal);
  const auto reference = testing::reference_moves(*map_, goal);
  for (std::uint32_t i = 0; i < graph.size(); ++i) ASSERT_EQ(built.moves(i), reference[i]) << "cell " << i;
}

INSTANTIATE_TEST_SUITE_P(Maps, AssetMap, ::testing::Values("map_a.png", "map_b.png", "map_c.png"),
                         [](const auto& info) { return info.param.substr(0, 5); });

}  // namespace
}  // namespace mrta::planning
