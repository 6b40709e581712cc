#include "mrta/sim/map_knowledge.hpp"

#include <algorithm>
#include <cmath>

namespace mrta::sim {

namespace {

// The 8-connected pieces of a set of cells (row-major order in, each piece row-major).
std::vector<std::vector<Cell>> pieces(const GridMap& map, std::vector<Cell> cells) {
  std::vector<int> piece(map.size(), -2);  // -2: not in the set, -1: in it, unassigned
  for (const Cell& c : cells) piece[map.index(c)] = -1;
  std::sort(cells.begin(), cells.end(), [&](Cell a, Cell b) { return map.index(a) < map.index(b); });
  std::vector<std::vector<Cell>> out;
  for (const Cell& seed : cells) {
    if (piece[map.index(seed)] != -1) continue;
    const int id = static_cast<int>(out.size());
    out.emplace_back();
    std::vector<Cell> stack{seed};
    piece[map.index(seed)] = id;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      out.back().push_back(c);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if (!map.in_bounds(n) || piece[map.index(n)] != -1) continue;
          piece[map.index(n)] = id;
          stack.push_back(n);
        }
    }
    std::sort(out.back().begin(), out.back().end(), [&](Cell a, Cell b) { return map.index(a) < map.index(b); });
  }
  return out;
}

}  // namespace

MapKnowledge::MapKnowledge(const GridMap& map, const std::shared_ptr<const GridMap>& inflated, double radius,
                           std::optional<double> range, std::size_t agents)
    : radius_(radius), range_(range), world_(map), world_inflated_(*inflated) {
  slots_.resize(range_ ? agents : 1);
  for (Slot& s : slots_) {
    s.map = map;
    s.inflated = *inflated;
    s.shared = inflated;
  }
}

std::vector<Cell> MapKnowledge::apply(const MapChange& change) {
  mrta::apply(world_, change);
  std::vector<Cell> flipped = change.blocked;
  flipped.insert(flipped.end(), change.cleared.begin(), change.cleared.end());
  for (std::vector<Cell>& cells : pieces(world_, flipped)) {
    Patch p{std::move(cells), {}, {}};
    p.lo = p.hi = p.cells.front();
    for (const Cell& c : p.cells) {
      p.lo = Cell{std::min(p.lo.x, c.x), std::min(p.lo.y, c.y)};
      p.hi = Cell{std::max(p.hi.x, c.x), std::max(p.hi.y, c.y)};
    }
    for (Slot& s : slots_) s.queued.push_back(patches_.size());
    patches_.push_back(std::move(p));
  }
  return reinflate(world_, radius_, flipped, world_inflated_);
}

bool MapKnowledge::in_sight(const Patch& p, const Vec2& at) const {
  if (!range_) return true;
  const double r = *range_;
  // The box of cell centres first: most patches are far from most agents.
  const double bx = std::clamp(at.x(), p.lo.x + 0.5, p.hi.x + 0.5);
  const double by = std::clamp(at.y(), p.lo.y + 0.5, p.hi.y + 0.5);
  if (std::hypot(at.x() - bx, at.y() - by) > r) return false;
  return std::any_of(p.cells.begin(), p.cells.end(), [&](const Cell& c) { return distance(centre_of(c), at) <= r; });
}

std::vector<MapKnowledge::Learnt> MapKnowledge::sense(const std::vector<Vec2>& positions) {
  std::vector<Learnt> out;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    Slot& slot = slots_[s];
    if (slot.queued.empty()) continue;
    const Vec2 at = range_ ? positions.at(s) : Vec2::Zero();
    std::vector<std::size_t> seen, still;
    for (std::size_t p : slot.queued) (in_sight(patches_[p], at) ? seen : still).push_back(p);
    if (seen.empty()) continue;
    slot.queued = std::move(still);
    if (auto l = learn(s, seen)) out.push_back(std::move(*l));
  }
  return out;
}

std::optional<MapKnowledge::Learnt> MapKnowledge::learn(std::size_t s, const std::vector<std::size_t>& patches) {
  Slot& slot = slots_[s];
  std::vector<Cell> flipped;
  for (std::size_t p : patches)
    for (const Cell& c : patches_[p].cells)
      if (slot.map.blocked(c) != world_.blocked(c)) {
        slot.map.set_blocked(c, world_.blocked(c));
        flipped.push_back(c);
      }
  std::vector<Cell> changed = reinflate(slot.map, radius_, flipped, slot.inflated);
  if (changed.empty()) return std::nullopt;
  slot.shared = std::make_shared<const GridMap>(slot.inflated);
  return Learnt{s, MapUpdate{slot.shared, std::move(changed)}};
}

std::optional<MapKnowledge::Learnt> MapKnowledge::learn_all(std::size_t s) {
  std::vector<std::size_t> all;
  all.swap(slots_.at(s).queued);
  return learn(s, all);
}

bool MapKnowledge::pending() const {
  return std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.queued.empty(); });
}

}  // namespace mrta::sim
