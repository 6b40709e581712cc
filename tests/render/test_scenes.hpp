#pragma once
// Scenes for the render tests and the render benchmark: plain WorldSnapshots built in code.
#include "mrta/core/world_snapshot.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

namespace mrta::render::testing {

/// A task on `cell`, with its centre as position.
inline TaskInfo task_at(TaskId id, Cell cell) { return TaskInfo{id, cell, centre_of(cell)}; }

/// Marks the rectangle [x0, x1] x [y0, y1] (inclusive) blocked.
inline void block_rect(GridMap& map, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) map.set_blocked({x, y}, true);
  }
}

/// The 40x30 golden-test map: the top-left cell, a square block, a wall and a lower block.
inline GridMap small_map() {
  GridMap map(40, 30);
  map.set_blocked({0, 0}, true);
  block_rect(map, 5, 4, 9, 8);
  block_rect(map, 20, 0, 21, 15);
  block_rect(map, 30, 20, 35, 25);
  return map;
}

/// On small_map(): 3 open tasks, 1 completed, agent 0 (red) and agent 1 (blue) with paths.
inline WorldSnapshot small_scene(const GridMap& map) {
  WorldSnapshot s;
  s.time = 42;
  s.map = &map;
  s.open_tasks = {task_at(0, {12, 20}), task_at(2, {26, 6}), task_at(3, {37, 12})};
  s.completed_tasks = {task_at(1, {4, 14})};
  AgentView a0;
  a0.id = 0;
  a0.position = Vec2(3.5, 22.5);
  a0.path = {Vec2(6.5, 21.5), Vec2(9.5, 20.5), Vec2(12.5, 20.5)};
  AgentView a1;
  a1.id = 1;
  a1.position = Vec2(16.5, 24.5);
  a1.radius = 0.8;
  a1.path = {Vec2(22.5, 18.5), Vec2(26.5, 14.5), Vec2(26.5, 6.5)};
  s.agents = {a0, a1};
  return s;
}

/// On an empty 60x14 map: nine agents in a row, the eight palette colours then red again,
/// each with a short path straight down.
inline WorldSnapshot palette_scene(const GridMap& map) {
  WorldSnapshot s;
  s.time = 7;
  s.map = &map;
  for (int i = 0; i < 9; ++i) {
    AgentView a;
    a.id = i;
    a.position = Vec2(4.0 + 6.5 * i, 5.0);
    a.radius = 0.4;
    a.path = {Vec2(4.0 + 6.5 * i, 12.5)};
    s.agents.push_back(a);
  }
  return s;
}

/// A cave-like map: rock everywhere, one connected tunnel network carved by a seeded random
/// walk 3-5 cells wide.
inline GridMap cave_map(int width, int height, std::uint32_t seed) {
  GridMap map(width, height);
  block_rect(map, 0, 0, width - 1, height - 1);
  std::mt19937 rng(seed);
  int x = width / 2;
  int y = height / 2;
  int dir = 0;
  for (int walk = 0; walk < 6; ++walk) {
    for (int step = 0; step < width * 3; ++step) {
      if (rng() % 12 == 0) dir = int(rng() % 4);
      x = std::clamp(x + (dir == 0) - (dir == 1), 4, width - 5);
      y = std::clamp(y + (dir == 2) - (dir == 3), 4, height - 5);
      const int r = 1 + int(rng() % 2);
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) map.set_blocked({x + dx, y + dy}, false);
      }
    }
  }
  return map;
}

/// A shortest 8-connected path of cell centres from `from` to `to` (empty when unreachable).
inline std::vector<Vec2> grid_path(const GridMap& map, Cell from, Cell to) {
  std::vector<int> parent(map.size(), -1);
  std::deque<Cell> queue{from};
  parent[map.index(from)] = int(map.index(from));
  while (!queue.empty() && parent[map.index(to)] < 0) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (map.blocked(n) || parent[map.index(n)] >= 0) continue;
        if (map.blocked({c.x + dx, c.y}) || map.blocked({c.x, c.y + dy})) continue;
        parent[map.index(n)] = int(map.index(c));
        queue.push_back(n);
      }
    }
  }
  std::vector<Vec2> path;
  if (parent[map.index(to)] < 0) return path;
  for (Cell c = to; !(c == from); c = map.cell(std::size_t(parent[map.index(c)]))) path.push_back(centre_of(c));
  std::reverse(path.begin(), path.end());
  return path;
}

/// Free cells that touch rock (4-neighbourhood), in row-major order.
inline std::vector<Cell> cells_next_to_rock(const GridMap& map) {
  std::vector<Cell> out;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const Cell c = map.cell(i);
    if (map.blocked(c)) continue;
    if (map.blocked({c.x + 1, c.y}) || map.blocked({c.x - 1, c.y}) || map.blocked({c.x, c.y + 1}) ||
        map.blocked({c.x, c.y - 1})) {
      out.push_back(c);
    }
  }
  return out;
}

/// Agent `id` at `start`, with a path that visits `stops` in order.
inline AgentView agent_touring(const GridMap& map, AgentId id, Cell start, const std::vector<Cell>& stops) {
  AgentView a;
  a.id = id;
  a.position = centre_of(start);
  Cell at = start;
  for (const Cell& stop : stops) {
    const std::vector<Vec2> leg = grid_path(map, at, stop);
    a.path.insert(a.path.end(), leg.begin(), leg.end());
    if (!leg.empty()) at = stop;
  }
  return a;
}

/// A realistic mission frame on cave_map(): `open` inspection tasks next to rock, 10 done,
/// two agents each touring four of the open tasks.
inline WorldSnapshot cave_scene(const GridMap& map, int open, std::uint32_t seed) {
  std::vector<Cell> sites = cells_next_to_rock(map);
  std::mt19937 rng(seed);
  std::shuffle(sites.begin(), sites.end(), rng);
  WorldSnapshot s;
  s.time = 275;
  s.map = &map;
  for (int i = 0; i < open + 10 && i < int(sites.size()); ++i) {
    (i < open ? s.open_tasks : s.completed_tasks).push_back(task_at(i, sites[std::size_t(i)]));
  }
  auto stops = [&](int first) {
    std::vector<Cell> out;
    for (int k = first; k < first + 4 && k < int(s.open_tasks.size()); ++k) out.push_back(s.open_tasks[k].cell);
    return out;
  };
  s.agents.push_back(agent_touring(map, 0, s.completed_tasks.front().cell, stops(0)));
  s.agents.push_back(agent_touring(map, 1, s.completed_tasks.back().cell, stops(4)));
  return s;
}

}  // namespace mrta::render::testing
