#include "mrta/planning/grid_graph.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace mrta::planning {

MoveCount octile_moves(Cell a, Cell b) {
  const auto dx = static_cast<std::uint32_t>(std::abs(a.x - b.x));
  const auto dy = static_cast<std::uint32_t>(std::abs(a.y - b.y));
  const std::uint32_t diagonal = std::min(dx, dy);
  return MoveCount{std::max(dx, dy) - diagonal, diagonal};
}

bool legal_move(const GridMap& map, Cell a, Cell b) {
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return false;
  if (map.blocked(a) || map.blocked(b)) return false;
  if (dx != 0 && dy != 0) return map.free({a.x + dx, a.y}) && map.free({a.x, a.y + dy});
  return true;
}

std::optional<MoveCount> count_moves(const GridMap& map, const std::vector<Cell>& path) {
  if (path.empty() || map.blocked(path.front())) return std::nullopt;
  MoveCount moves;
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (!legal_move(map, path[k - 1], path[k])) return std::nullopt;
    const bool diagonal = path[k].x != path[k - 1].x && path[k].y != path[k - 1].y;
    ++(diagonal ? moves.diagonal : moves.orthogonal);
  }
  return moves;
}

PlanResult trivial_plan(PlanStatus status, Cell from) {
  PlanResult result{status, 0.0, {}};
  if (status == PlanStatus::Exact) result.path = {from};
  return result;
}

GridGraph::GridGraph(std::shared_ptr<const GridMap> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("GridGraph: null map");
  const GridMap& m = *map_;
  for (int d = 0; d < kDirections; ++d) offsets_[d] = std::ptrdiff_t(kSteps[d].y) * m.width() + kSteps[d].x;
  masks_.assign(m.size(), 0);
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) {
      const Cell c{x, y};
      std::uint8_t mask = 0;
      for (int d = 0; d < kDirections; ++d)
        if (legal_move(m, c, Cell{x + kSteps[d].x, y + kSteps[d].y})) mask |= std::uint8_t(1u << d);
      masks_[m.index(c)] = mask;
    }
  }
  label_components(m, components_);
}

std::optional<PlanStatus> GridGraph::trivial(Cell from, Cell to) const {
  if (map_->blocked(from)) return PlanStatus::InvalidStart;
  if (map_->blocked(to)) return PlanStatus::InvalidGoal;
  if (from == to) return PlanStatus::Exact;
  if (components_[map_->index(from)] != components_[map_->index(to)]) return PlanStatus::Unreachable;
  return std::nullopt;
}

}  // namespace mrta::planning
