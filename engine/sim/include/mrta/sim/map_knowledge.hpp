#pragma once
// What the agents know of a changing map (docs/method.md, "Map events"): the true obstacle map
// and its inflation, and per knowledge slot (one shared by all agents under global sensing,
// else one per agent) the map as known there. An event reaches a slot as patches, the
// 8-connected pieces of the cells it flipped; an agent learns a whole patch (its cells as they
// are now) when the centre of one of its cells lies within the sensing range.
#include "mrta/core/grid_map.hpp"
#include "mrta/core/map_change.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace mrta::sim {

/// The true map and what each agent knows of it.
class MapKnowledge {
 public:
  /// `map` is the obstacle map at t = 0 and `inflated` its inflation by `radius`; `range`
  /// empty = global sensing (one slot), else a range in map units (one slot per agent).
  MapKnowledge(const GridMap& map, const std::shared_ptr<const GridMap>& inflated, double radius,
               std::optional<double> range, std::size_t agents);

  /// The true obstacle map.
  const GridMap& world() const { return world_; }
  /// The true planning map (obstacles inflated by the agent radius); changed in place.
  const GridMap& world_inflated() const { return world_inflated_; }
  /// Applies an event to the true maps and queues its patches in every slot; returns the cells
  /// of the true planning map that flipped.
  std::vector<Cell> apply(const MapChange& change);

  /// One slot's new known planning map.
  struct Learnt {
    std::size_t slot = 0;
    MapUpdate update;
  };
  /// Learns the queued patches in sight of the agents at `positions` (every queued patch under
  /// global sensing); one entry per slot whose planning map changed, increasing slot.
  std::vector<Learnt> sense(const std::vector<Vec2>& positions);
  /// Learns every queued patch of one slot, in sight or not; the new known map if it changed.
  std::optional<Learnt> learn_all(std::size_t slot);
  /// True while some slot has queued patches.
  bool pending() const;

  /// The slot of an agent: 0 under global sensing, else the agent's index.
  std::size_t slot(std::size_t agent) const { return range_ ? agent : 0; }
  /// Number of slots.
  std::size_t slots() const { return slots_.size(); }
  /// The planning map known in a slot.
  std::shared_ptr<const GridMap> known(std::size_t slot) const { return slots_.at(slot).shared; }

 private:
  struct Patch {
    std::vector<Cell> cells;
    Cell lo, hi;  ///< bounding box, both corners included
  };
  struct Slot {
    GridMap map;       ///< known obstacles
    GridMap inflated;  ///< their inflation
    std::shared_ptr<const GridMap> shared;
    std::vector<std::size_t> queued;  ///< indices into patches_, in arrival order
  };
  bool in_sight(const Patch& p, const Vec2& at) const;
  std::optional<Learnt> learn(std::size_t slot, const std::vector<std::size_t>& patches);

  double radius_;
  std::optional<double> range_;
  GridMap world_;
  GridMap world_inflated_;
  std::vector<Patch> patches_;
  std::vector<Slot> slots_;
};

}  // namespace mrta::sim
