#include "mrta/core/grid_map.hpp"

#include <algorithm>
#include <cmath>

namespace mrta {

std::size_t GridMap::free_count() const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{0}));
}

int label_components(const GridMap& map, std::vector<int>& labels) {
  labels.assign(map.size(), -1);
  int count = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < map.size(); ++seed) {
    if (map.cells()[seed] != 0 || labels[seed] >= 0) continue;
    labels[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Cell c = map.cell(stack.back());
      stack.pop_back();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const Cell n{c.x + dx, c.y + dy};
          if (map.blocked(n)) continue;
          // A diagonal move needs both orthogonal neighbours free (no corner cutting).
          if (dx != 0 && dy != 0 && (map.blocked({c.x + dx, c.y}) || map.blocked({c.x, c.y + dy}))) continue;
          const std::size_t i = map.index(n);
          if (labels[i] >= 0) continue;
          labels[i] = count;
          stack.push_back(i);
        }
      }
    }
    ++count;
  }
  return count;
}

}  // namespace mrta

namespace mrta {

namespace {

// The offsets whose cell square comes strictly closer than `radius` to a cell's centre
// (excluding the cell itself): a free cell stays free when a disc of `radius` at its centre
// overlaps no obstacle cell at these offsets.
std::vector<Cell> inflation_disc(double radius) {
  const int k = static_cast<int>(std::ceil(radius + 0.5));
  std::vector<Cell> disc;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      const double gx = std::max(std::abs(dx) - 0.5, 0.0);
      const double gy = std::max(std::abs(dy) - 0.5, 0.0);
      if ((dx != 0 || dy != 0) && gx * gx + gy * gy < radius * radius) disc.push_back({dx, dy});
    }
  return disc;
}

// The inflated occupancy of cell c: an obstacle, or a free cell near one (off-map counts).
bool inflated_blocked(const GridMap& map, Cell c, const std::vector<Cell>& disc) {
  if (map.blocked(c)) return true;
  return std::any_of(disc.begin(), disc.end(), [&](const Cell& d) { return map.blocked({c.x + d.x, c.y + d.y}); });
}

}  // namespace

// The same rule as inflated_blocked over every cell, in time linear in the cells times the
// disc's height instead of its area: for each row the distance along it to the nearest
// obstacle (off-map cells count) is computed once, and a free cell is blocked when, for some
// row offset dy of the disc, the nearest obstacle of that row is close enough:
// max(|dx| - 0.5, 0)^2 + max(|dy| - 0.5, 0)^2 < radius^2, the nearest |dx| being the one that
// can meet it.
GridMap inflate(const GridMap& map, double radius, StopToken stop) {
  GridMap out = map;
  if (inflation_disc(radius).empty()) return out;
  const int w = map.width(), h = map.height();
  const int k = static_cast<int>(std::ceil(radius + 0.5));
  // near[y * w + x]: |dx| to the nearest obstacle in row y, the cells past either end included.
  std::vector<int> near(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    int* row = near.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    int last = -1;  // the cell left of the map
    for (int x = 0; x < w; ++x) {
      if (map.blocked({x, y})) last = x;
      row[x] = x - last;
    }
    last = w;  // the cell right of the map
    for (int x = w - 1; x >= 0; --x) {
      if (map.blocked({x, y})) last = x;
      row[x] = std::min(row[x], last - x);
    }
  }
  const double r2 = radius * radius;
  auto gap2 = [](int d) {
    const double g = std::max(std::abs(d) - 0.5, 0.0);
    return g * g;
  };
  for (int y = 0; y < h; ++y) {
    if ((y & 63) == 0) stop.throw_if_requested();  // a large map at a large radius takes seconds
    for (int x = 0; x < w; ++x) {
      if (!map.free({x, y})) continue;
      for (int dy = -k; dy <= k; ++dy) {
        const int yy = y + dy;
        // A row off the map is all obstacle: its nearest cell is straight above or below.
        const int dx =
            yy < 0 || yy >= h
                ? 0
                : near[static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
        if ((dx != 0 || dy != 0) && gap2(dx) + gap2(dy) < r2) {
          out.set_blocked({x, y}, true);
          break;
        }
      }
    }
  }
  return out;
}

std::vector<Cell> reinflate(const GridMap& map, double radius, const std::vector<Cell>& changed, GridMap& inflated) {
  const std::vector<Cell> disc = inflation_disc(radius);
  std::vector<std::size_t> near;  // every cell whose inflated value a change can alter
  for (const Cell& c : changed) {
    near.push_back(map.index(c));
    for (const Cell& d : disc) {
      const Cell n{c.x + d.x, c.y + d.y};
      if (map.in_bounds(n)) near.push_back(map.index(n));
    }
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  std::vector<Cell> flipped;
  for (std::size_t i : near) {
    const Cell c = map.cell(i);
    const bool now = inflated_blocked(map, c, disc);
    if (now != inflated.blocked(c)) {
      inflated.set_blocked(c, now);
      flipped.push_back(c);
    }
  }
  return flipped;
}

}  // namespace mrta
