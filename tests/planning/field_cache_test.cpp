// The field planner's memory budget (auction.field.memory_mb): a least-recently-used cache
// of distance fields that never holds more than its budget and answers every query exactly
// as the planner without a budget does, on a committed map.
#include "mrta/core/rng.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/planners.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace mrta::planning {
namespace {

using testing::map_a;

using testing::queries;
using testing::Query;

std::size_t one_field_bytes(const std::shared_ptr<const GridMap>& map, const std::vector<Query>& qs) {
  FieldTravelCost probe(map);
  probe.cost(qs.front().from, qs.front().to);
  return probe.memory_bytes();
}

// A budget of three fields over eight goals: the cache never holds more than the budget,
// drops fields, builds them again, and every cost and path equals the unlimited planner's.
TEST(FieldCache, BudgetIsKeptAndCostsAreUnchanged) {
  const auto map = map_a();
  const std::vector<Query> qs = queries(*map, 8, 120, 11);
  const std::size_t field = one_field_bytes(map, qs);
  ASSERT_GT(field, 0u);
  const std::size_t budget = 3 * field + field / 2;
  FieldTravelCost unlimited(map);
  FieldTravelCost bounded(map, budget);
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const Query& q = qs[k];
    if (k % 10 == 0) {
      const PlanResult want = unlimited.plan(q.from, q.to);
      const PlanResult got = bounded.plan(q.from, q.to);
      ASSERT_EQ(got.status, want.status);
      ASSERT_EQ(got.cost, want.cost);
      ASSERT_EQ(got.path, want.path);
    } else {
      const CostResult want = unlimited.cost(q.from, q.to);
      const CostResult got = bounded.cost(q.from, q.to);
      ASSERT_EQ(got.status, want.status) << "query " << k;
      ASSERT_EQ(got.cost, want.cost) << "query " << k;
    }
    ASSERT_LE(bounded.memory_bytes(), budget) << "query " << k;
    ASSERT_LE(bounded.field_count(), 3u);
  }
  EXPECT_LE(bounded.peak_memory_bytes(), budget);
  EXPECT_EQ(unlimited.field_count(), 8u);
  EXPECT_EQ(unlimited.evictions(), 0u);
  EXPECT_GT(bounded.evictions(), 0u);
  EXPECT_GT(bounded.stats().searches, unlimited.stats().searches);  // dropped fields were built again
  EXPECT_EQ(bounded.stats().queries, unlimited.stats().queries);
}

// The least recently used field goes first: after using goals a, b, c in a two-field budget
// and touching a again, b is the one dropped.
TEST(FieldCache, DropsTheLeastRecentlyUsed) {
  const auto map = map_a();
  const std::vector<Query> qs = queries(*map, 3, 40, 5);
  std::vector<Cell> goals;
  for (const Query& q : qs)
    if (std::find(goals.begin(), goals.end(), q.to) == goals.end()) goals.push_back(q.to);
  ASSERT_EQ(goals.size(), 3u);
  const Cell from = qs.front().from;
  const std::size_t field = one_field_bytes(map, qs);
  FieldTravelCost c(map, 2 * field);
  c.cost(from, goals[0]);
  c.cost(from, goals[1]);
  c.cost(from, goals[0]);  // a is now the most recent
  c.cost(from, goals[2]);  // drops b
  EXPECT_TRUE(c.cached(from, goals[0]));
  EXPECT_FALSE(c.cached(from, goals[1]));
  EXPECT_TRUE(c.cached(from, goals[2]));
  EXPECT_EQ(c.evictions(), 1u);
  c.release(goals[0]);
  EXPECT_EQ(c.memory_bytes(), field);
}

// A budget below one field: no field is kept, A* answers, and costs (and path costs) are
// still those of the unlimited planner.
TEST(FieldCache, BudgetBelowOneFieldFallsBackToAStar) {
  const auto map = map_a();
  const std::vector<Query> qs = queries(*map, 6, 60, 23);
  FieldTravelCost unlimited(map);
  FieldTravelCost tiny(map, 1024);
  for (const Query& q : qs) {
    const CostResult want = unlimited.cost(q.from, q.to);
    const CostResult got = tiny.cost(q.from, q.to);
    ASSERT_EQ(got.status, want.status);
    ASSERT_EQ(got.cost, want.cost);
    const PlanResult plan = tiny.plan(q.from, q.to);
    ASSERT_EQ(plan.cost, want.cost);
    if (plan.ok()) {
      const std::optional<MoveCount> moves = count_moves(*map, plan.path);
      ASSERT_TRUE(moves.has_value());
      EXPECT_EQ(moves->cost(), want.cost);
    }
  }
  EXPECT_EQ(tiny.field_count(), 0u);
  EXPECT_EQ(tiny.memory_bytes(), 0u);
  EXPECT_GT(tiny.stats().searches, 6u);  // one field, then an A* search per query
}

// A map change with a budget: the kept fields are repaired, and answers equal a planner
// built on the new map.
TEST(FieldCache, MapChangeWithABudget) {
  const auto map = map_a();
  const std::vector<Query> qs = queries(*map, 5, 50, 3);
  const std::size_t field = one_field_bytes(map, qs);
  FieldTravelCost bounded(map, 2 * field);
  for (const Query& q : qs) bounded.cost(q.from, q.to);
  const MapUpdate update = testing::block_box(*map, {150, 100}, {160, 140});
  ASSERT_FALSE(update.changed.empty());
  bounded.update_map(update);
  FieldTravelCost fresh(update.map);
  for (const Query& q : qs) {
    const CostResult want = fresh.cost(q.from, q.to);
    const CostResult got = bounded.cost(q.from, q.to);
    ASSERT_EQ(got.status, want.status);
    ASSERT_EQ(got.cost, want.cost);
    ASSERT_LE(bounded.memory_bytes(), 2 * field);
  }
}

// The registry reads the budget from the planner's parameter, in MiB.
TEST(FieldCache, RegistryParameterSetsTheBudget) {
  const auto map = map_a();
  const auto none = make_travel_cost("field", map);
  EXPECT_EQ(dynamic_cast<FieldTravelCost&>(*none).memory_budget(), 0u);
  const auto set = make_travel_cost("field", map, {{"auction.field.memory_mb", "3"}});
  EXPECT_EQ(dynamic_cast<FieldTravelCost&>(*set).memory_budget(), 3u << 20);
  EXPECT_TRUE(planners().at("field").has_param("auction.field.memory_mb"));
}

}  // namespace
}  // namespace mrta::planning
