// The run's shared distance fields (FieldStore): concurrent get-or-build builds a goal's field
// once, the shared field equals a private build cell for cell, a field lives only while a
// holder has it; and a field planner on a store answers, counts its work and keeps its memory
// budget exactly as a planner building its own fields does.
#include "mrta/planning/field_store.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/planners.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <latch>
#include <string>
#include <thread>
#include <vector>

namespace mrta::planning {
namespace {

using testing::queries;
using testing::Query;

using testing::map_a;

std::vector<Cell> goals_of(const std::vector<Query>& qs) {
  std::vector<Cell> goals;
  for (const Query& q : qs)
    if (std::find(goals.begin(), goals.end(), q.to) == goals.end()) goals.push_back(q.to);
  return goals;
}

// Every label, the expanded count and the storage of two fields of one map (`got` grown to
// its end first).
void expect_same_field(const DistanceField& got, const DistanceField& want, const GridMap& map) {
  ASSERT_EQ(got.goal(), want.goal());
  got.complete(GridGraph(std::make_shared<const GridMap>(map)));
  EXPECT_EQ(got.expanded(), want.expanded());
  EXPECT_EQ(got.memory_bytes(), want.memory_bytes());
  for (std::uint32_t i = 0; i < map.size(); ++i) ASSERT_EQ(got.moves(i), want.moves(i)) << "cell " << i;
}

// Six threads ask for the same eight goals at once, pairs of threads in the same order (so two
// threads want the same goal at the same moment) and the pairs rotated against each other, and
// read cells of each, so that they grow the shared lazy fields at the same time: each goal is
// made once, all six get the same field, every read equals a whole build's label, and the
// grown field equals a whole build.
TEST(FieldStore, ConcurrentGetOrBuildBuildsEachGoalOnce) {
  const auto map = map_a();
  const std::vector<Cell> goals = goals_of(queries(*map, 8, 200, 17));
  ASSERT_EQ(goals.size(), 8u);
  FieldStore store(map);
  constexpr int kThreads = 6;
  std::vector<std::vector<std::shared_ptr<const DistanceField>>> got(kThreads);
  std::vector<std::vector<std::vector<std::optional<MoveCount>>>> read(kThreads);
  const GridGraph& shared = *store.graph();
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      got[t].resize(goals.size());
      read[t].resize(goals.size());
      start.arrive_and_wait();
      for (std::size_t k = 0; k < goals.size(); ++k) {
        const std::size_t g = (k + static_cast<std::size_t>(t / 2) * 3) % goals.size();
        got[t][g] = store.get(goals[g]);
        for (std::uint32_t i = static_cast<std::uint32_t>(t); i < shared.size(); i += 61)
          read[t][g].push_back(got[t][g]->read(shared, i).moves);
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(store.builds(), goals.size());
  EXPECT_EQ(store.hits(), goals.size() * (kThreads - 1));
  EXPECT_EQ(store.live(), goals.size());
  const GridGraph graph(map);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    for (int t = 1; t < kThreads; ++t) ASSERT_EQ(got[t][g], got[0][g]) << "goal " << g;
    const DistanceField whole(graph, goals[g]);
    for (int t = 0; t < kThreads; ++t)
      for (std::size_t k = 0; k < read[t][g].size(); ++k)
        ASSERT_EQ(read[t][g][k], whole.moves(static_cast<std::uint32_t>(t + 61 * k))) << "goal " << g;
    expect_same_field(*got[0][g], whole, *map);
  }
}

// The store keeps no field by itself: the field goes with its last holder, and asking again
// builds it again; many released goals leave no trail of dead entries.
TEST(FieldStore, FieldIsFreedWithItsLastHolder) {
  const auto map = testing::forest(60, 50, 40, 3);
  const std::vector<Cell> cells = testing::free_cells(*map);
  FieldStore store(map);
  auto first = store.get(cells[10]);
  auto second = store.get(cells[10]);
  EXPECT_EQ(first, second);
  EXPECT_EQ(store.builds(), 1u);
  EXPECT_EQ(store.hits(), 1u);
  const std::weak_ptr<const DistanceField> watch = first;
  first.reset();
  EXPECT_EQ(store.live(), 1u);  // `second` still holds it
  second.reset();
  EXPECT_TRUE(watch.expired());
  EXPECT_EQ(store.live(), 0u);
  const auto again = store.get(cells[10]);
  EXPECT_EQ(store.builds(), 2u);
  for (std::size_t k = 0; k < 300; ++k) store.get(cells[(k * 7) % cells.size()]);
  EXPECT_EQ(store.live(), 1u);  // only `again`
  EXPECT_LE(store.slots(), 64u);
  EXPECT_EQ(store.get(cells[10]), again);
}

TEST(FieldStore, RejectsBadInput) {
  const auto map = testing::grid({"...", "...", "..."});
  EXPECT_THROW(FieldStore(nullptr), std::invalid_argument);
  FieldStore store(map);
  EXPECT_THROW(store.get({3, 0}), std::out_of_range);
  // A store of an equal map that is another instance is refused: a store serves one map.
  const auto copy = std::make_shared<const GridMap>(*map);
  EXPECT_THROW(FieldTravelCost(copy, 0, std::make_shared<FieldStore>(map)), std::invalid_argument);
}

// The registry hands the store to a field planner on the store's map only.
TEST(FieldStore, RegistryUsesTheStoreOnItsOwnMap) {
  const auto map = testing::grid({"....", "....", "...."});
  PlannerShared shared;
  shared.fields = std::make_shared<FieldStore>(map);
  const auto on_map = make_travel_cost("field", map, {}, shared);
  EXPECT_TRUE(dynamic_cast<FieldTravelCost&>(*on_map).shares_fields());
  const auto other = make_travel_cost("field", std::make_shared<const GridMap>(*map), {}, shared);
  EXPECT_FALSE(dynamic_cast<FieldTravelCost&>(*other).shares_fields());
  // Other planners ignore it: (0,0) -> (3,2) is 2 diagonal + 1 orthogonal moves.
  EXPECT_EQ(make_travel_cost("astar", map, {}, shared)->cost({0, 0}, {3, 2}).cost, 1.0 + 2.0 * std::sqrt(2.0));
}

// Two planners answer the same queries and hold the same counters, cache and budget state.
void expect_same_planner(const FieldTravelCost& got, const FieldTravelCost& want, std::size_t k) {
  EXPECT_EQ(got.stats().searches, want.stats().searches) << "query " << k;
  EXPECT_EQ(got.stats().expanded_cells, want.stats().expanded_cells) << "query " << k;
  EXPECT_EQ(got.stats().queries, want.stats().queries) << "query " << k;
  EXPECT_EQ(got.stats().repairs, want.stats().repairs) << "query " << k;
  EXPECT_EQ(got.field_count(), want.field_count()) << "query " << k;
  EXPECT_EQ(got.memory_bytes(), want.memory_bytes()) << "query " << k;
  EXPECT_EQ(got.peak_memory_bytes(), want.peak_memory_bytes()) << "query " << k;
  EXPECT_EQ(got.evictions(), want.evictions()) << "query " << k;
}

// Runs `qs` on both planners (a plan every fifth query, a cost otherwise) and compares every
// answer and, after each, the planners' state.
void expect_same_run(FieldTravelCost& got, FieldTravelCost& want, const std::vector<Query>& qs) {
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const Query& q = qs[k];
    ASSERT_EQ(got.cached(q.from, q.to), want.cached(q.from, q.to)) << "query " << k;
    if (k % 5 == 0) {
      const PlanResult a = got.plan(q.from, q.to);
      const PlanResult b = want.plan(q.from, q.to);
      ASSERT_EQ(a.status, b.status) << "query " << k;
      ASSERT_EQ(a.cost, b.cost) << "query " << k;
      ASSERT_EQ(a.path, b.path) << "query " << k;
    } else {
      const CostResult a = got.cost(q.from, q.to);
      const CostResult b = want.cost(q.from, q.to);
      ASSERT_EQ(a.status, b.status) << "query " << k;
      ASSERT_EQ(a.cost, b.cost) << "query " << k;
    }
    expect_same_planner(got, want, k);
    if (k % 17 == 3) {
      got.release(q.to);
      want.release(q.to);
    }
  }
}

std::size_t one_field_bytes(const std::shared_ptr<const GridMap>& map) {
  const GridGraph graph(map);
  return DistanceField(graph, testing::free_cells(*map).front()).memory_bytes();
}

// Without a budget, with one of two and a half fields (evictions) and with one below a field
// (A* answers): a planner on a store, next to another planner on the same store that asks
// in another order (so fields come built by the other), equals a private planner throughout,
// while the store builds fewer fields than the two planners are charged.
TEST(FieldStore, PlannerOnAStoreEqualsAPrivateOne) {
  const auto map = map_a();
  const std::size_t field = one_field_bytes(map);
  for (const std::size_t budget : {std::size_t{0}, 2 * field + field / 2, field / 2}) {
    SCOPED_TRACE("budget " + std::to_string(budget));
    const auto store = std::make_shared<FieldStore>(map);
    FieldTravelCost shared(map, budget, store);
    FieldTravelCost neighbour(map, budget, store);
    FieldTravelCost own(map, budget);
    FieldTravelCost neighbour_own(map, budget);
    std::vector<Query> qs = queries(*map, 7, 90, 29);
    std::vector<Query> other(qs.rbegin(), qs.rend());
    expect_same_run(neighbour, neighbour_own, other);
    expect_same_run(shared, own, qs);
    EXPECT_TRUE(shared.shares_fields());
    EXPECT_LT(store->builds(), shared.stats().searches + neighbour.stats().searches);
    if (budget == field / 2) {
      EXPECT_EQ(shared.field_count(), 0u);
    }
  }
}

// Four planners on one store, each on its own thread with its own queries: every answer and
// counter equals that of a private planner run alone, and the store built each goal once.
TEST(FieldStore, ConcurrentPlannersEqualPrivateOnes) {
  const auto map = map_a();
  const auto store = std::make_shared<FieldStore>(map);
  constexpr int kPlanners = 4;
  std::vector<std::vector<Query>> work;
  for (int p = 0; p < kPlanners; ++p) work.push_back(queries(*map, 6, 60, 41));  // the same goals, rotated
  for (int p = 0; p < kPlanners; ++p) std::rotate(work[p].begin(), work[p].begin() + 15 * p, work[p].end());
  std::vector<std::vector<CostResult>> got(kPlanners);
  std::vector<PlannerStats> stats(kPlanners);
  std::vector<std::unique_ptr<FieldTravelCost>> planners;  // all alive until every thread is done
  for (int p = 0; p < kPlanners; ++p) planners.push_back(std::make_unique<FieldTravelCost>(map, 0, store));
  std::latch start(kPlanners);
  std::vector<std::thread> threads;
  for (int p = 0; p < kPlanners; ++p)
    threads.emplace_back([&, p] {
      start.arrive_and_wait();
      for (const Query& q : work[p]) got[p].push_back(planners[p]->cost(q.from, q.to));
      stats[p] = planners[p]->stats();
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(store->builds(), goals_of(work[0]).size());
  for (int p = 0; p < kPlanners; ++p) {
    FieldTravelCost own(map);
    for (std::size_t k = 0; k < work[p].size(); ++k) {
      const CostResult want = own.cost(work[p][k].from, work[p][k].to);
      ASSERT_EQ(got[p][k].status, want.status);
      ASSERT_EQ(got[p][k].cost, want.cost);
    }
    EXPECT_EQ(stats[p].searches, own.stats().searches);
    EXPECT_EQ(stats[p].expanded_cells, own.stats().expanded_cells);
    EXPECT_EQ(stats[p].queries, own.stats().queries);
  }
}

// A map change moves a planner off the store: it repairs its own copies (charged as a
// private planner's repairs), answers as a planner on the new map, and the store's fields,
// still held by a planner on the old map, are untouched.
TEST(FieldStore, MapChangeLeavesTheStore) {
  const auto map = map_a();
  const auto store = std::make_shared<FieldStore>(map);
  FieldTravelCost moving(map, 0, store);
  FieldTravelCost staying(map, 0, store);
  FieldTravelCost own(map);
  const std::vector<Query> qs = queries(*map, 5, 40, 7);
  for (const Query& q : qs) {
    moving.cost(q.from, q.to);
    staying.cost(q.from, q.to);
    own.cost(q.from, q.to);
  }
  const MapUpdate update = testing::block_box(*map, {150, 100}, {160, 140});
  ASSERT_FALSE(update.changed.empty());
  moving.update_map(update);
  own.update_map(update);
  EXPECT_FALSE(moving.shares_fields());
  expect_same_planner(moving, own, 0);
  EXPECT_GT(moving.stats().repairs, 0u);
  FieldTravelCost fresh(update.map);
  FieldTravelCost before(map);
  const std::uint64_t builds = store->builds();
  const std::vector<Query> later = queries(*map, 8, 60, 9);
  for (std::size_t k = 0; k < later.size(); ++k) {
    const Query& q = later[k];
    const CostResult want = fresh.cost(q.from, q.to);
    EXPECT_EQ(own.cost(q.from, q.to).cost, want.cost);
    ASSERT_EQ(moving.cost(q.from, q.to).cost, want.cost) << "query " << k;
    expect_same_planner(moving, own, k);
    ASSERT_EQ(staying.cost(q.from, q.to).cost, before.cost(q.from, q.to).cost) << "query " << k;
  }
  EXPECT_GT(store->builds(), builds);  // `staying` still builds through the store
}

}  // namespace
}  // namespace mrta::planning
