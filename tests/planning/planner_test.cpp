// Unit tests of the move graph, the distance field, each backend's caching and the factory.
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/planners.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mrta::planning {
namespace {

using testing::grid;

// (0,0) -> (5,2) on open ground: 2 diagonal and 3 orthogonal moves.
TEST(OctileMoves, CountsDiagonalsThenStraights) {
  EXPECT_EQ(octile_moves({0, 0}, {5, 2}), (MoveCount{3, 2}));
  EXPECT_EQ(octile_moves({4, 1}, {1, 7}), (MoveCount{3, 3}));
  EXPECT_EQ(octile_moves({2, 2}, {2, 2}), (MoveCount{0, 0}));
  EXPECT_EQ((MoveCount{3, 2}).cost(), 3.0 + 2 * kDiagonalCost);
}

// With (1,0) blocked, (0,0) -> (1,1) cuts its corner and is illegal; (0,0) -> (0,1) is fine;
// a two-cell jump is never a move.
TEST(LegalMove, RejectsCornerCutsAndJumps) {
  const auto map = grid({".#", ".."});
  EXPECT_FALSE(legal_move(*map, {0, 0}, {1, 1}));
  EXPECT_TRUE(legal_move(*map, {0, 0}, {0, 1}));
  EXPECT_TRUE(legal_move(*map, {0, 1}, {1, 1}));
  EXPECT_FALSE(legal_move(*map, {0, 0}, {1, 0}));  // into rock
  EXPECT_FALSE(legal_move(*map, {0, 0}, {0, 0}));
  const auto open = grid({"...", "..."});
  EXPECT_FALSE(legal_move(*open, {0, 0}, {2, 0}));
  EXPECT_TRUE(legal_move(*open, {0, 0}, {1, 1}));
}

// (0,0)-(0,1)-(1,1)-(2,0) on an open 3x2 map: 2 straight moves and 1 diagonal; a path
// through rock or with a jump has no move count.
TEST(CountMoves, CountsALegalPathAndRejectsOthers) {
  const auto open = grid({"...", "..."});
  EXPECT_EQ(count_moves(*open, {{0, 0}, {0, 1}, {1, 1}, {2, 0}}), (MoveCount{2, 1}));
  EXPECT_EQ(count_moves(*open, {{0, 0}}), (MoveCount{0, 0}));
  EXPECT_FALSE(count_moves(*open, {{0, 0}, {2, 0}}).has_value());
  EXPECT_FALSE(count_moves(*open, {}).has_value());
  const auto rock = grid({".#.", "..."});
  EXPECT_FALSE(count_moves(*rock, {{0, 0}, {1, 0}, {2, 0}}).has_value());
}

// A 3x3 map with the centre blocked: the corner (0,0) may move only E and S (its diagonal
// is rock), the edge cell (1,0) only E and W (its diagonals would cut the centre).
TEST(GridGraph, MasksHonourCornerCutting) {
  const auto map = grid({"...", ".#.", "..."});
  const GridGraph graph(map);
  EXPECT_EQ(graph.moves(graph.index({0, 0})), 0b0000'0011);  // E, S
  EXPECT_EQ(graph.moves(graph.index({1, 0})), 0b0000'0101);  // E, W
  EXPECT_EQ(graph.moves(graph.index({1, 1})), 0);
  EXPECT_EQ(graph.offset(1), 3);   // S is one row down
  EXPECT_EQ(graph.offset(6), -4);  // NW
  EXPECT_EQ(graph.trivial({0, 0}, {2, 2}), std::nullopt);
  EXPECT_EQ(graph.trivial({1, 1}, {2, 2}), PlanStatus::InvalidStart);
}

// Field of goal (4,0) on the wall-with-gap map: (0,0) needs 8 straight + 2 diagonal moves,
// (3,4) needs 3 + 1, the rock cell has none; storage is 4 bytes per cell.
TEST(DistanceField, HoldsExactMoveCounts) {
  const auto map = grid({"..#..", "..#..", "..#..", "..#..", "....."});
  const GridGraph graph(map);
  const DistanceField field(graph, {4, 0});
  EXPECT_EQ(field.moves(graph.index({0, 0})), (MoveCount{8, 2}));
  EXPECT_EQ(field.moves(graph.index({3, 4})), (MoveCount{3, 1}));
  EXPECT_EQ(field.moves(graph.index({4, 0})), (MoveCount{0, 0}));
  EXPECT_EQ(field.moves(graph.index({2, 1})), std::nullopt);
  EXPECT_EQ(field.expanded(), 21u);  // every free cell
  EXPECT_EQ(field.memory_bytes(), 4u * 25u);
  const DistanceField rock(graph, {2, 1});  // a blocked goal reaches nothing
  EXPECT_EQ(rock.moves(graph.index({0, 0})), std::nullopt);
  EXPECT_EQ(rock.expanded(), 0u);
}

// Descending the field from (0,0) gives 11 cells, a legal path with the field's counts.
TEST(DistanceField, DescendFollowsTheField) {
  const auto map = grid({"..#..", "..#..", "..#..", "..#..", "....."});
  const GridGraph graph(map);
  const DistanceField field(graph, {4, 0});
  const std::vector<Cell> path = field.descend(graph, {0, 0});
  ASSERT_EQ(path.size(), 11u);
  EXPECT_EQ(path.front(), (Cell{0, 0}));
  EXPECT_EQ(path.back(), (Cell{4, 0}));
  EXPECT_EQ(count_moves(*map, path), (MoveCount{8, 2}));
  EXPECT_TRUE(field.descend(graph, {2, 0}).empty());  // rock
}

// A 70000x1 corridor: (69999,0) is 69999 straight moves from the goal (0,0), more than 16
// bits hold, so the field switches to 8 bytes per cell and still answers exactly.
TEST(DistanceField, WidensWhenACountOverflows16Bits) {
  const auto map = std::make_shared<GridMap>(70000, 1);
  const GridGraph graph(map);
  const DistanceField field(graph, {0, 0});
  EXPECT_EQ(field.moves(graph.index({69999, 0})), (MoveCount{69999, 0}));
  EXPECT_EQ(field.moves(graph.index({3, 0})), (MoveCount{3, 0}));
  EXPECT_EQ(field.memory_bytes(), 8u * 70000u);
  EXPECT_EQ(field.expanded(), 70000u);
  EXPECT_EQ(field.descend(graph, {70, 0}).size(), 71u);
  AStarTravelCost astar(map);
  EXPECT_EQ(astar.cost({69999, 0}, {0, 0}).cost, 69999.0);
}

// Every cell of a cave map gets exactly the reference counts; sealed pockets stay unreached.
TEST(DistanceField, EqualsReferenceOnEveryCell) {
  const auto map = testing::cave(48, 40, 7);
  const GridGraph graph(map);
  const std::vector<Cell> cells = testing::free_cells(*map);
  Rng rng(9);
  for (int s = 0; s < 3; ++s) {
    const Cell goal = cells[rng.below(cells.size())];
    const DistanceField field(graph, goal);
    const auto reference = testing::reference_moves(*map, goal);
    for (std::uint32_t i = 0; i < graph.size(); ++i) ASSERT_EQ(field.moves(i), reference[i]) << "cell " << i;
  }
}

// A lazy field read cell by cell in random order, on a cave map with sealed pockets, answers
// every cell as a whole build does. Each read charges the cells of every cost bucket below the
// cell's (the whole component when the cell is unreached), whatever was read before, and a read
// near the goal grows only part of the field.
TEST(DistanceField, LazyReadsEqualTheWholeBuild) {
  const auto map = testing::cave(48, 40, 7);
  const GridGraph graph(map);
  const std::vector<Cell> cells = testing::free_cells(*map);
  Rng rng(21);
  for (int trial = 0; trial < 6; ++trial) {
    const Cell goal = cells[rng.below(cells.size())];
    const DistanceField whole(graph, goal);
    // Cells of the whole field by the integer part of their cost.
    std::vector<std::uint64_t> below(2, 0);
    for (std::uint32_t i = 0; i < graph.size(); ++i) {
      if (const auto m = whole.moves(i)) {
        const auto b = static_cast<std::size_t>(std::floor(m->cost()));
        if (below.size() < b + 2) below.resize(b + 2, 0);
        ++below[b + 1];
      }
    }
    for (std::size_t b = 1; b < below.size(); ++b) below[b] += below[b - 1];
    const DistanceField lazy(graph, goal, DistanceField::Lazy{});
    EXPECT_FALSE(lazy.is_complete());
    EXPECT_THROW(lazy.moves(graph.index(goal)), std::logic_error);
    EXPECT_EQ(lazy.read(graph, graph.index(goal)).moves, (MoveCount{0, 0}));
    EXPECT_EQ(lazy.read(graph, graph.index(goal)).expanded, 0u);
    EXPECT_LT(lazy.expanded(), whole.expanded());
    std::vector<std::uint32_t> order(graph.size());
    for (std::uint32_t i = 0; i < graph.size(); ++i) order[i] = i;
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.below(k)]);
    for (const std::uint32_t i : order) {
      const DistanceField::Reading r = lazy.read(graph, i);
      ASSERT_EQ(r.moves, whole.moves(i)) << "goal " << goal.x << "," << goal.y << " cell " << i;
      const std::uint64_t want =
          r.moves ? below[static_cast<std::size_t>(std::floor(r.moves->cost()))] : whole.expanded();
      ASSERT_EQ(r.expanded, want) << "cell " << i;
    }
    EXPECT_TRUE(lazy.is_complete());
    EXPECT_EQ(lazy.expanded(), whole.expanded());
    EXPECT_EQ(lazy.memory_bytes(), whole.memory_bytes());
  }
}

// Descending a lazy field grows it only as far as the start and walks the whole build's path.
TEST(DistanceField, LazyDescendEqualsTheWholeBuild) {
  const auto map = testing::forest(120, 90, 160, 4);
  const GridGraph graph(map);
  const std::vector<Cell> cells = testing::free_cells(*map);
  const Cell goal = cells[cells.size() / 2];
  const DistanceField whole(graph, goal);
  const DistanceField lazy(graph, goal, DistanceField::Lazy{});
  const Cell near{goal.x + 3, goal.y + 2};
  ASSERT_TRUE(map->free(near));
  EXPECT_EQ(lazy.descend(graph, near), whole.descend(graph, near));
  EXPECT_LT(lazy.expanded(), whole.expanded() / 10);
  for (std::size_t k = 0; k < cells.size(); k += 97)
    EXPECT_EQ(lazy.descend(graph, cells[k]), whole.descend(graph, cells[k]));
}

// A lazy field whose far end needs more than 16 bits widens when a read gets there, and the
// planner holding it charges the wider storage to its memory.
TEST(DistanceField, LazyFieldWidensWhenReadFar) {
  const auto map = std::make_shared<GridMap>(70000, 1);
  const GridGraph graph(map);
  const DistanceField lazy(graph, {0, 0}, DistanceField::Lazy{});
  EXPECT_EQ(lazy.read(graph, graph.index({3, 0})).moves, (MoveCount{3, 0}));
  EXPECT_EQ(lazy.memory_bytes(), 4u * 70000u);
  EXPECT_EQ(lazy.read(graph, graph.index({69999, 0})).moves, (MoveCount{69999, 0}));
  EXPECT_EQ(lazy.memory_bytes(), 8u * 70000u);
  EXPECT_EQ(lazy.read(graph, graph.index({3, 0})).expanded, 3u);
  FieldTravelCost planner(map);
  EXPECT_EQ(planner.cost({10, 0}, {0, 0}).cost, 10.0);
  EXPECT_EQ(planner.memory_bytes(), 4u * 70000u);
  EXPECT_EQ(planner.cost({69000, 0}, {0, 0}).cost, 69000.0);
  EXPECT_EQ(planner.memory_bytes(), 8u * 70000u);
  EXPECT_EQ(planner.peak_memory_bytes(), 8u * 70000u);
  EXPECT_EQ(planner.stats().expanded_cells, 69000u);
}

// Field backend: the first query to a goal builds one field; other starts reuse it; release
// drops it, and the next query builds it again.
TEST(FieldTravelCost, CachesOneFieldPerGoal) {
  const auto map = grid({"......", "..##..", "......"});
  FieldTravelCost planner(map);
  EXPECT_FALSE(planner.cached({0, 0}, {5, 2}));
  EXPECT_EQ(planner.cost({0, 0}, {5, 2}).cost, octile_cost(5, 1));  // a row-1 rock pair allows one diagonal
  EXPECT_EQ(planner.stats().searches, 1u);
  // The field grows lazily: (0,0) is 5 + sqrt(2) from the goal, so the read needed the cells
  // of cost below 6: the 15 free cells but (0,0) itself.
  EXPECT_EQ(planner.stats().expanded_cells, 15u);
  EXPECT_TRUE(planner.cached({0, 2}, {5, 2}));
  EXPECT_FALSE(planner.cached({5, 2}, {0, 0}));
  EXPECT_EQ(planner.plan({0, 2}, {5, 2}).cost, 5.0);
  EXPECT_EQ(planner.stats().searches, 1u);
  EXPECT_EQ(planner.stats().expanded_cells, 15u);  // cost 5: no bucket beyond those read
  EXPECT_EQ(planner.field_count(), 1u);
  EXPECT_EQ(planner.memory_bytes(), 4u * 18u);
  planner.release({5, 2});
  planner.release({-3, 0});  // off the map: nothing to drop
  EXPECT_EQ(planner.field_count(), 0u);
  EXPECT_FALSE(planner.cached({0, 0}, {5, 2}));
  planner.cost({0, 0}, {5, 2});
  EXPECT_EQ(planner.stats().searches, 2u);
  EXPECT_EQ(planner.stats().queries, 3u);
}

// A* backend: every non-trivial query is a new search; on a 1x6 corridor (0,0) -> (5,0)
// expands exactly the 6 cells, since the heuristic is exact there.
TEST(AStarTravelCost, SearchesPerQuery) {
  const auto map = grid({"......"});
  AStarTravelCost planner(map);
  EXPECT_FALSE(planner.cached({0, 0}, {5, 0}));
  EXPECT_EQ(planner.cost({0, 0}, {5, 0}).cost, 5.0);
  EXPECT_EQ(planner.stats().expanded_cells, 6u);
  planner.cost({0, 0}, {5, 0});
  planner.release({5, 0});
  EXPECT_FALSE(planner.cached({0, 0}, {5, 0}));
  EXPECT_EQ(planner.stats().searches, 2u);
  EXPECT_EQ(planner.stats().queries, 2u);
}

// A* on open ground with exact tie-breaking walks straight to the goal: (0,0) -> (9,4) on an
// open 12x8 map expands only the 10 cells of one optimal path.
TEST(AStarTravelCost, TieBreakingExpandsOnlyThePath) {
  const auto map = std::make_shared<GridMap>(12, 8);
  AStarTravelCost planner(map);
  EXPECT_EQ(planner.cost({0, 0}, {9, 4}).cost, octile_cost(5, 4));
  EXPECT_EQ(planner.stats().expanded_cells, 10u);
}

// The factory builds both backends by name and names them when asked for another.
TEST(MakeTravelCost, BuildsByNameAndRejectsUnknown) {
  const auto map = grid({"...."});
  EXPECT_EQ(planners().names(), (std::vector<std::string>{"astar", "field"}));
  for (const std::string& name : planners().names()) {
    const auto planner = make_travel_cost(name, map);
    ASSERT_NE(planner, nullptr);
    EXPECT_EQ(planner->cost({0, 0}, {3, 0}).cost, 3.0);
  }
  EXPECT_NE(dynamic_cast<FieldTravelCost*>(make_travel_cost("field", map).get()), nullptr);
  try {
    make_travel_cost("dstar", map);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("dstar"), std::string::npos);
    EXPECT_NE(what.find("astar"), std::string::npos);
    EXPECT_NE(what.find("field"), std::string::npos);
  }
  EXPECT_THROW(make_travel_cost("astar", nullptr), std::invalid_argument);
}

// Both backends agree bit for bit on random pairs of procedural forest and cave maps
// (30 goals x 5 starts each); most pairs are connected.
TEST(CrossCheck, BackendsAgreeOnProceduralMaps) {
  EXPECT_GT(testing::cross_check(testing::forest(160, 120, 300, 1), 30, 5, 31).exact, 75);
  EXPECT_GT(testing::cross_check(testing::cave(160, 120, 2), 30, 5, 32).exact, 50);
}

}  // namespace
}  // namespace mrta::planning
