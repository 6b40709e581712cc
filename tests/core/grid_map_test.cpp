#include "mrta/core/grid_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>

namespace mrta {

// A 3x3 map with a wall down the middle column has two free components.
TEST(GridMap, WallSplitsIntoTwoComponents) {
  GridMap m(3, 3);
  for (int y = 0; y < 3; ++y) m.set_blocked({1, y}, true);
  std::vector<int> labels;
  EXPECT_EQ(label_components(m, labels), 2);
  EXPECT_EQ(m.free_count(), 6u);
  EXPECT_NE(labels[m.index({0, 0})], labels[m.index({2, 0})]);
  EXPECT_EQ(labels[m.index({1, 1})], -1);
}

// Two free cells touching only at a corner are not connected (no corner cutting).
TEST(GridMap, DiagonalThroughCornerIsNotAConnection) {
  GridMap m(2, 2);
  m.set_blocked({1, 0}, true);
  m.set_blocked({0, 1}, true);
  std::vector<int> labels;
  EXPECT_EQ(label_components(m, labels), 2);
}

// Off-map cells count as blocked.
TEST(GridMap, OffMapIsBlocked) {
  GridMap m(4, 2);
  EXPECT_TRUE(m.blocked({-1, 0}));
  EXPECT_TRUE(m.blocked({4, 0}));
  EXPECT_TRUE(m.blocked({0, 2}));
  EXPECT_TRUE(m.free({3, 1}));
}

}  // namespace mrta

namespace mrta {

// Radius 0.4: no obstacle square comes within 0.4 of a neighbour's centre (the nearest, an
// edge, is 0.5 away), so inflation changes nothing.
TEST(Inflate, SmallRadiusChangesNothing) {
  GridMap m(5, 5);
  m.set_blocked({2, 2}, true);
  const GridMap out = inflate(m, 0.4);
  EXPECT_EQ(out.cells(), m.cells());
}

// A body of radius 0.8 at a diagonal neighbour's centre would overlap the obstacle's corner
// (0.707 away): all 8 neighbours are blocked. At radius 0.7 the diagonal ones stay free and
// the edge neighbours (0.5 away) are blocked; the next ring (1.5 away) stays free.
TEST(Inflate, BodyMayNotOverlapACorner) {
  GridMap m(9, 9);
  m.set_blocked({4, 4}, true);
  const GridMap wide = inflate(m, 0.8);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) EXPECT_TRUE(wide.blocked({4 + dx, 4 + dy}));
  EXPECT_TRUE(wide.free({6, 4}));
  EXPECT_TRUE(wide.free({6, 5}));
  const GridMap narrow = inflate(m, 0.7);
  EXPECT_TRUE(narrow.blocked({5, 4}));
  EXPECT_TRUE(narrow.blocked({4, 3}));
  EXPECT_TRUE(narrow.free({5, 5}));
  EXPECT_TRUE(narrow.free({3, 3}));
  EXPECT_TRUE(narrow.free({6, 4}));
}

// Radius 1: the 8 neighbours (edges 0.5, corners 0.707 away) are blocked, the 8 neighbours (distances 1 and 1.414) of
// an obstacle, not cells at distance 2; on a 7x7 map the border ring is blocked too (off-map is an obstacle).
TEST(Inflate, RadiusOneBlocksEightNeighbours) {
  GridMap m(7, 7);
  m.set_blocked({3, 3}, true);
  const GridMap out = inflate(m, 1.0);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) EXPECT_TRUE(out.blocked({3 + dx, 3 + dy}));
  EXPECT_TRUE(out.free({3, 1}));
  EXPECT_TRUE(out.free({1, 3}));
  EXPECT_TRUE(out.blocked({0, 3}));
  EXPECT_EQ(out.free_count(), 25u - 9u);
}

// The map convention's rule, cell by cell: a free cell is blocked when an obstacle cell's square
// (cells off the map included) comes strictly closer than the radius to its centre. inflate
// computes it row by row; on random maps of every density and on radii from 0.3 to 7 the two
// agree on every cell.
TEST(Inflate, AgreesWithTheRuleCellByCell) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 30);
    const double density = static_cast<double>(rng() % 100) / 400.0;
    GridMap m(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (static_cast<double>(rng() % 1000) / 1000.0 < density) m.set_blocked({x, y}, true);
    for (double r : {0.3, 0.5, 0.6, 0.75, 1.0, 1.5, 2.2, 3.7, 7.0}) {
      const GridMap out = inflate(m, r);
      const int k = static_cast<int>(std::ceil(r + 0.5));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          bool blocked = m.blocked({x, y});
          for (int dy = -k; dy <= k && !blocked; ++dy)
            for (int dx = -k; dx <= k && !blocked; ++dx) {
              const double gx = std::max(std::abs(dx) - 0.5, 0.0), gy = std::max(std::abs(dy) - 0.5, 0.0);
              if ((dx != 0 || dy != 0) && gx * gx + gy * gy < r * r && m.blocked({x + dx, y + dy})) blocked = true;
            }
          ASSERT_EQ(out.blocked({x, y}), blocked) << "trial " << trial << " radius " << r << " cell " << x << "," << y;
        }
    }
  }
}

// Inflating a large map takes seconds: a stop request ends it.
TEST(Inflate, AStopRequestEndsIt) {
  const GridMap m(200, 200);
  const std::atomic<bool> stop{true};
  EXPECT_THROW(inflate(m, 3.0, StopToken(&stop)), Interrupted);
  const std::atomic<bool> go{false};
  EXPECT_EQ(inflate(m, 3.0, StopToken(&go)).free_count(), inflate(m, 3.0).free_count());
}

}  // namespace mrta
