// Ejection moves over a packing (local_search.hpp).
#include "local_search.hpp"

#include <algorithm>

namespace mrta::allocation {

namespace {

constexpr double kGainTolerance = 1e-9;

class Packing {
 public:
  Packing(const ColumnPool& pool, const std::vector<int>& columns)
      : pool_(pool),
        owner_(static_cast<std::size_t>(pool.tasks), -1),
        pick_(static_cast<std::size_t>(pool.agents), -1),
        by_value_(pool.by_agent) {
    for (int c : columns) take(c);
    for (auto& list : by_value_) {
      std::stable_sort(list.begin(), list.end(), [&](int a, int b) {
        return pool_.value[static_cast<std::size_t>(a)] > pool_.value[static_cast<std::size_t>(b)];
      });
    }
  }

  /// One sweep of moves over every agent; true when something improved.
  bool sweep(int candidates) {
    bool improved = false;
    for (int a = 0; a < pool_.agents; ++a) {
      int tried = 0;
      for (int c : by_value_[static_cast<std::size_t>(a)]) {
        if (tried++ >= candidates) break;
        if (c == pick_[static_cast<std::size_t>(a)]) break;  // the rest are worth less than its own
        if (try_move(a, c)) {
          improved = true;
          break;
        }
      }
    }
    return improved;
  }

  std::vector<int> columns() const {
    std::vector<int> out;
    for (int c : pick_)
      if (c >= 0) out.push_back(c);
    return out;
  }

 private:
  double value_of(int c) const { return c < 0 ? 0.0 : pool_.value[static_cast<std::size_t>(c)]; }
  int agent_of(int c) const { return pool_.agent[static_cast<std::size_t>(c)]; }

  void take(int c) {
    pick_[static_cast<std::size_t>(agent_of(c))] = c;
    for (int t : pool_.tasks_of(c)) owner_[static_cast<std::size_t>(t)] = c;
  }
  void drop(int c) {
    pick_[static_cast<std::size_t>(agent_of(c))] = -1;
    for (int t : pool_.tasks_of(c)) owner_[static_cast<std::size_t>(t)] = -1;
  }
  bool fits(int c) const {
    for (int t : pool_.tasks_of(c))
      if (owner_[static_cast<std::size_t>(t)] >= 0) return false;
    return true;
  }
  int best_fitting(int agent) const {
    for (int c : by_value_[static_cast<std::size_t>(agent)])
      if (fits(c)) return c;
    return -1;
  }

  // Gives `agent` column c, evicting and refilling the agents in its way; undone unless it gains.
  bool try_move(int agent, int c) {
    const int own = pick_[static_cast<std::size_t>(agent)];
    std::vector<int> evicted;  // their columns before the move
    for (int t : pool_.tasks_of(c)) {
      const int holder = owner_[static_cast<std::size_t>(t)];
      if (holder >= 0 && holder != own && std::find(evicted.begin(), evicted.end(), holder) == evicted.end())
        evicted.push_back(holder);
    }
    double before = value_of(own);
    for (int e : evicted) before += value_of(e);
    if (own >= 0) drop(own);
    for (int e : evicted) drop(e);
    take(c);
    double after = value_of(c);
    std::vector<int> refills;
    for (int e : evicted) {
      const int r = best_fitting(agent_of(e));
      if (r >= 0) {
        take(r);
        refills.push_back(r);
        after += value_of(r);
      }
    }
    if (after > before + kGainTolerance) return true;
    for (int r : refills) drop(r);
    drop(c);
    for (int e : evicted) take(e);
    if (own >= 0) take(own);
    return false;
  }

  const ColumnPool& pool_;
  std::vector<int> owner_;  // task -> column holding it, -1
  std::vector<int> pick_;   // agent -> its column, -1
  AgentLists by_value_;     // agent -> its columns by decreasing value
};

}  // namespace

std::vector<int> improve_packing(const ColumnPool& pool, const std::vector<int>& packing, int passes, int candidates) {
  Packing p(pool, packing);
  for (int i = 0; i < passes && p.sweep(candidates); ++i) {}
  return p.columns();
}

}  // namespace mrta::allocation
