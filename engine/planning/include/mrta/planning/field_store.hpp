#pragma once
// The distance fields of one run, shared read-only by every field planner on the same map.
// A field is a pure function of (map, goal), so on a map that does not change the fields of
// a goal that several agents (and the simulation) price are equal; the store builds each
// once and hands out shared, immutable copies (docs/method.md, "Shared distance fields").
#include "mrta/planning/distance_field.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace mrta::planning {

/// A thread-safe get-or-build store of the distance fields of one map instance, keyed by
/// goal cell. It keeps fields only through weak references: a field lives while some planner
/// holds it and is freed when the last one drops it, so the planners' own caches (and their
/// memory budgets) bound the memory as if each held private fields.
class FieldStore {
 public:
  /// A store for an (already inflated) map, non-null; the planners sharing it must plan on
  /// this very instance.
  explicit FieldStore(std::shared_ptr<const GridMap> map);
  FieldStore(const FieldStore&) = delete;
  FieldStore& operator=(const FieldStore&) = delete;

  /// The map the fields are built on.
  const std::shared_ptr<const GridMap>& map() const { return map_; }
  /// The graph of that map, shared with the planners.
  const std::shared_ptr<const GridGraph>& graph() const { return graph_; }

  /// The field of `goal` (an in-bounds cell): the live one when some holder still has it,
  /// else a new lazy one (DistanceField::Lazy), which its holders grow as their reads need.
  /// Concurrent calls for one goal make it once.
  std::shared_ptr<const DistanceField> get(Cell goal);

  /// Fields made since construction.
  std::uint64_t builds() const { return builds_.load(std::memory_order_relaxed); }
  /// get() calls answered with a live field.
  std::uint64_t hits() const { return hits_.load(std::memory_order_relaxed); }
  /// Fields alive now (held by some planner); waits for builds in progress.
  std::size_t live() const;
  /// Goals tracked: the live fields and expired ones not purged yet (at most about twice the
  /// most goals ever live at once, and 64).
  std::size_t slots() const;

 private:
  // One goal: its mutex is held while its field is made, so that a second caller takes that
  // field instead of making another.
  struct Slot {
    std::mutex mutex;
    std::weak_ptr<const DistanceField> field;
  };
  void purge();  // drops slots of expired fields no caller holds; mutex_ held

  std::shared_ptr<const GridMap> map_;
  std::shared_ptr<const GridGraph> graph_;
  mutable std::mutex mutex_;  // guards slots_ (never held during a build)
  std::unordered_map<std::uint32_t, std::shared_ptr<Slot>> slots_;
  std::size_t purge_at_ = 64;  // slots_ size at which purge() runs next
  std::atomic<std::uint64_t> builds_{0};
  std::atomic<std::uint64_t> hits_{0};
};

}  // namespace mrta::planning
