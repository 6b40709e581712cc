#pragma once
// Random test maps: iid noise, and forest/cave-like maps of overlapping disks and rectangles.
#include "mrta/core/grid_map.hpp"
#include "mrta/core/rng.hpp"

#include <algorithm>
#include <cstdint>

namespace mrta::physics::testing {

/// Each cell blocked independently with probability p: the worst case for merging.
inline GridMap noise_map(int width, int height, double p, std::uint64_t seed) {
  Rng rng(seed);
  GridMap map(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) map.set_blocked({x, y}, rng.uniform() < p);
  }
  return map;
}

/// Blocks the cells whose centres lie within r of (cx, cy).
inline void block_disk(GridMap& map, double cx, double cy, double r) {
  for (int y = std::max(0, int(cy - r)); y < std::min(map.height(), int(cy + r) + 1); ++y) {
    for (int x = std::max(0, int(cx - r)); x < std::min(map.width(), int(cx + r) + 1); ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) map.set_blocked({x, y}, true);
    }
  }
}

/// Disks (radius 3-15) and rectangles (4-40 cells a side) until `fraction` of the cells are
/// blocked: a stand-in for the paper's forest and cave maps.
inline GridMap blob_map(int width, int height, double fraction, std::uint64_t seed) {
  Rng rng(seed);
  GridMap map(width, height);
  const std::size_t target = static_cast<std::size_t>(fraction * static_cast<double>(map.size()));
  while (map.size() - map.free_count() < target) {
    const double cx = rng.uniform() * width, cy = rng.uniform() * height;
    if (rng.uniform() < 0.5) {
      block_disk(map, cx, cy, 3.0 + 12.0 * rng.uniform());
      continue;
    }
    const int w = 4 + static_cast<int>(rng.below(37)), h = 4 + static_cast<int>(rng.below(37));
    for (int y = static_cast<int>(cy); y < static_cast<int>(cy) + h && y < height; ++y) {
      for (int x = static_cast<int>(cx); x < static_cast<int>(cx) + w && x < width; ++x) map.set_blocked({x, y}, true);
    }
  }
  return map;
}

}  // namespace mrta::physics::testing
