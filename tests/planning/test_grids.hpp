#pragma once
// Small maps and an independent reference for the planning tests.
#include "mrta/core/grid_map.hpp"
#include "mrta/core/rng.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/planning/astar.hpp"
#include "mrta/planning/distance_field.hpp"
#include "mrta/planning/grid_graph.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace mrta {
/// Prints a cell in test failure messages.
inline void PrintTo(const Cell& c, std::ostream* os) { *os << "(" << c.x << ", " << c.y << ")"; }
}  // namespace mrta

namespace mrta::planning {
/// Prints move counts in test failure messages.
inline void PrintTo(const MoveCount& m, std::ostream* os) {
  *os << "{" << m.orthogonal << " orth, " << m.diagonal << " diag}";
}
}  // namespace mrta::planning

namespace mrta::planning::testing {

/// Committed map A inflated by the paper's agent radius (0.4 cells).
inline std::shared_ptr<const GridMap> map_a() {
  return std::make_shared<const GridMap>(
      inflate(io::load_map_png(std::string(MRTA_SOURCE_DIR) + "/assets/maps/map_a.png"), 0.4));
}

/// A map drawn as text rows: '#' is blocked, anything else free.
inline std::shared_ptr<const GridMap> grid(const std::vector<std::string>& rows) {
  auto map = std::make_shared<GridMap>(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()));
  for (int y = 0; y < map->height(); ++y)
    for (int x = 0; x < map->width(); ++x) map->set_blocked({x, y}, rows[y][x] == '#');
  return map;
}

/// A forest-like map: `count` random discs of radius 1-3 cells.
inline std::shared_ptr<const GridMap> forest(int width, int height, int count, std::uint64_t seed) {
  GridMap map(width, height);
  Rng rng(seed);
  for (int k = 0; k < count; ++k) {
    const int cx = static_cast<int>(rng.below(width));
    const int cy = static_cast<int>(rng.below(height));
    const int r = 1 + static_cast<int>(rng.below(3));
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if (map.in_bounds({x, y}) && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) map.set_blocked({x, y}, true);
  }
  return std::make_shared<GridMap>(inflate(map, 0.4));
}

/// A cave-like map: 45% random fill smoothed by four rounds of a 5-of-9 cellular automaton,
/// which leaves non-convex rock, narrow passages and sealed pockets.
inline std::shared_ptr<const GridMap> cave(int width, int height, std::uint64_t seed) {
  GridMap map(width, height);
  Rng rng(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) map.set_blocked({x, y}, rng.uniform() < 0.45);
  for (int round = 0; round < 4; ++round) {
    GridMap next(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        int rock = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) rock += map.blocked({x + dx, y + dy}) ? 1 : 0;
        next.set_blocked({x, y}, rock >= 5);
      }
    }
    map = next;
  }
  return std::make_shared<GridMap>(inflate(map, 0.4));
}

/// Free cells of a map in row-major order.
inline std::vector<Cell> free_cells(const GridMap& map) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map.cells()[i] == 0) cells.push_back(map.cell(i));
  return cells;
}

/// Exact a.cost() < b.cost() in integers: the sign of p + q*sqrt(2) from p^2 against 2 q^2.
inline bool exact_less(MoveCount a, MoveCount b) {
  const std::int64_t p = std::int64_t(a.orthogonal) - b.orthogonal;
  const std::int64_t q = std::int64_t(a.diagonal) - b.diagonal;
  if (p <= 0 && q <= 0) return p < 0 || q < 0;
  if (p >= 0 && q >= 0) return false;
  return p > 0 ? p * p < 2 * q * q : 2 * q * q < p * p;
}

/// Reference costs from `source` to every cell: label-correcting search (FIFO, no priority
/// queue, no floating point) over legal_move(), independent of the planners' code paths.
inline std::vector<std::optional<MoveCount>> reference_moves(const GridMap& map, Cell source) {
  std::vector<std::optional<MoveCount>> best(map.size());
  std::deque<Cell> queue{source};
  best[map.index(source)] = MoveCount{};
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const MoveCount m = *best[map.index(c)];
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (!legal_move(map, c, n)) continue;
        const MoveCount via =
            dx != 0 && dy != 0 ? MoveCount{m.orthogonal, m.diagonal + 1} : MoveCount{m.orthogonal + 1, m.diagonal};
        auto& slot = best[map.index(n)];
        if (slot && !exact_less(via, *slot)) continue;
        slot = via;
        queue.push_back(n);
      }
    }
  }
  return best;
}

/// What cross_check() saw: pairs with a path, and distance fields the field backend built.
struct CrossCheckCounts {
  int exact = 0;
  std::uint64_t field_searches = 0;
};

/// Asks both backends for `goals` random goals x `starts` random starts each (free cells) and
/// expects the same status and bit-identical costs.
inline CrossCheckCounts cross_check(const std::shared_ptr<const GridMap>& map, int goals, int starts,
                                    std::uint64_t seed) {
  AStarTravelCost astar(map);
  FieldTravelCost field(map);
  const std::vector<Cell> cells = free_cells(*map);
  Rng rng(seed);
  CrossCheckCounts counts;
  for (int g = 0; g < goals; ++g) {
    const Cell goal = cells[rng.below(cells.size())];
    for (int s = 0; s < starts; ++s) {
      const Cell from = cells[rng.below(cells.size())];
      const CostResult a = astar.cost(from, goal);
      const CostResult f = field.cost(from, goal);
      EXPECT_EQ(a.status, f.status);
      EXPECT_EQ(a.cost, f.cost);
      counts.exact += a.ok() ? 1 : 0;
    }
  }
  counts.field_searches = field.stats().searches;
  return counts;
}

/// One query of a planner.
struct Query {
  Cell from, to;
};
/// `count` queries from free cells of `map` to `goals` free goal cells, in a random order that
/// revisits every goal (so that a cache's dropped fields are needed again).
inline std::vector<Query> queries(const GridMap& map, int goals, int count, std::uint64_t seed) {
  const std::vector<Cell> cells = free_cells(map);
  Rng rng(seed);
  std::vector<Cell> targets;
  for (int g = 0; g < goals; ++g) targets.push_back(cells[rng.below(cells.size())]);
  std::vector<Query> out;
  for (int q = 0; q < count; ++q) out.push_back({cells[rng.below(cells.size())], targets[rng.below(targets.size())]});
  return out;
}

/// The change that blocks every free cell of `map` in [lo, hi) (x and y): the new map and the
/// cells that flipped.
inline MapUpdate block_box(const GridMap& map, Cell lo, Cell hi) {
  GridMap next = map;
  std::vector<Cell> changed;
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x)
      if (!next.blocked({x, y})) {
        next.set_blocked({x, y}, true);
        changed.push_back({x, y});
      }
  return MapUpdate{std::make_shared<const GridMap>(std::move(next)), std::move(changed)};
}

}  // namespace mrta::planning::testing
