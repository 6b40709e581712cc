#include "mrta/planning/field_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrta::planning {

FieldStore::FieldStore(std::shared_ptr<const GridMap> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("FieldStore: null map");
  graph_ = std::make_shared<const GridGraph>(map_);
}

std::shared_ptr<const DistanceField> FieldStore::get(Cell goal) {
  if (!map_->in_bounds(goal)) throw std::out_of_range("FieldStore::get: goal off the map");
  std::shared_ptr<Slot> slot;
  {
    const std::lock_guard lock(mutex_);
    std::shared_ptr<Slot>& s = slots_[graph_->index(goal)];
    if (!s) s = std::make_shared<Slot>();
    slot = s;
    if (slots_.size() >= purge_at_) purge();
  }
  const std::lock_guard lock(slot->mutex);
  if (std::shared_ptr<const DistanceField> live = slot->field.lock()) {
    hits_.fetch_add(1, std::memory_order_relaxed);
    return live;
  }
  auto built = std::make_shared<const DistanceField>(*graph_, goal, DistanceField::Lazy{});
  slot->field = built;
  builds_.fetch_add(1, std::memory_order_relaxed);
  return built;
}

// A slot only this map holds (use_count 1: copies are taken under mutex_, which is held) has
// no caller building or reading it; its lock is free and taken only to see the last writer's
// field. Purging when the table doubled keeps get() amortised constant.
void FieldStore::purge() {
  for (auto it = slots_.begin(); it != slots_.end();) {
    bool dead = false;
    if (it->second.use_count() == 1) {
      const std::lock_guard lock(it->second->mutex);
      dead = it->second->field.expired();
    }
    it = dead ? slots_.erase(it) : std::next(it);
  }
  purge_at_ = std::max<std::size_t>(64, 2 * slots_.size());
}

std::size_t FieldStore::live() const {
  const std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& [goal, slot] : slots_) {
    const std::lock_guard slot_lock(slot->mutex);
    if (!slot->field.expired()) ++n;
  }
  return n;
}

std::size_t FieldStore::slots() const {
  const std::lock_guard lock(mutex_);
  return slots_.size();
}

}  // namespace mrta::planning
