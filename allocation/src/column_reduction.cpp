// Dominance pre-filtering of winner-determination columns (column_reduction.hpp). Task sets
// are found through Zobrist hashes (the XOR of one random word per task and one per agent),
// so that the set less one task is a lookup, not a scan: linear in the bids' total size.
// Every column's sorted tasks live in one flat array: this runs on every round, and one
// allocation per bid would cost more than the rest.
#include "column_reduction.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>

namespace mrta::allocation {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t task_key(int task) { return splitmix(2 * static_cast<std::uint64_t>(task)); }
std::uint64_t agent_key(int agent) { return splitmix(2 * static_cast<std::uint64_t>(agent) + 1); }

/// The given columns' sorted task sets and hashes, and an open-addressing table from
/// (agent, task set) to the best column on it.
class SetTable {
 public:
  SetTable(const WdpProblem& problem, const std::vector<int>& columns)
      : slots_(std::bit_ceil(2 * columns.size() + 2), -1),
        mask_(slots_.size() - 1),
        keys_(static_cast<std::size_t>(problem.tasks)) {
    for (std::size_t t = 0; t < keys_.size(); ++t) keys_[t] = task_key(static_cast<int>(t));
    std::size_t total = 0;
    for (int c : columns) total += problem.columns[static_cast<std::size_t>(c)].tasks.size();
    // Written through plain pointers into storage sized up front: growing a vector a task at
    // a time kept its end in memory across the loop and was most of this function's time.
    tasks_.resize(total);
    sets_.resize(columns.size());
    std::uint32_t first = 0;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const WdpColumn& col = problem.columns[static_cast<std::size_t>(columns[k])];
      const int* in = col.tasks.data();
      const std::size_t n = col.tasks.size();
      int* set = tasks_.data() + first;
      std::uint64_t h = agent_key(col.agent);
      for (std::size_t j = 0; j < n; ++j) {
        const int t = in[j];
        h ^= keys_[static_cast<std::size_t>(t)];
        // Insertion sort: bundles hold a handful of tasks.
        std::size_t i = j;
        for (; i > 0 && set[i - 1] > t; --i) set[i] = set[i - 1];
        set[i] = t;
      }
      sets_[k] = Set{h, col.agent, first, static_cast<std::uint32_t>(n)};
      first += static_cast<std::uint32_t>(n);
    }
  }

  /// Sorted tasks of the k-th given column.
  std::span<const int> tasks(std::size_t k) const { return {tasks_.data() + sets_[k].first, sets_[k].size}; }
  std::uint64_t hash(std::size_t k) const { return sets_[k].hash; }
  /// The hash word of task `t` (0 <= t < the problem's tasks).
  std::uint64_t key(int t) const { return keys_[static_cast<std::size_t>(t)]; }
  int agent(std::size_t k) const { return sets_[k].agent; }

  /// The slot holding (agent, `tasks` less `skip`) with hash `h` (skip -1: none), or the
  /// empty slot where it would go. Slots hold positions k in the given columns.
  std::size_t find(std::uint64_t h, int agent, std::span<const int> tasks, int skip) const {
    for (std::size_t s = h & mask_;; s = (s + 1) & mask_) {
      const int k = slots_[s];
      if (k < 0) return s;
      const Set& set = sets_[static_cast<std::size_t>(k)];
      if (set.hash == h && set.agent == agent && same_set(this->tasks(static_cast<std::size_t>(k)), tasks, skip))
        return s;
    }
  }
  int at(std::size_t slot) const { return slots_[slot]; }
  /// Calls `f(k)` for every column position the table holds.
  template <class F>
  void for_each_held(F f) const {
    for (int k : slots_)
      if (k >= 0) f(k);
  }
  void put(std::size_t slot, int k) { slots_[slot] = k; }

 private:
  static bool same_set(std::span<const int> mine, std::span<const int> tasks, int skip) {
    if (mine.size() + (skip >= 0 ? 1 : 0) != tasks.size()) return false;
    std::size_t i = 0;
    for (int t : tasks) {
      if (t == skip) continue;
      if (mine[i++] != t) return false;
    }
    return true;
  }

  struct Set {
    std::uint64_t hash;
    int agent;
    std::uint32_t first;  // into tasks_
    std::uint32_t size;
  };
  std::vector<int> tasks_;
  std::vector<Set> sets_;
  std::vector<int> slots_;
  std::size_t mask_;
  std::vector<std::uint64_t> keys_;  // task_key of every task
};

}  // namespace

std::vector<int> undominated_columns(const WdpProblem& problem, const std::vector<int>& columns, double tolerance) {
  SetTable table(problem, columns);
  auto value = [&](std::size_t k) { return problem.columns[static_cast<std::size_t>(columns[k])].value; };
  // Rule 1: one column per (agent, task set), the best (ties: the first).
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::size_t slot = table.find(table.hash(k), table.agent(k), table.tasks(k), -1);
    const int holder = table.at(slot);
    if (holder < 0 || value(k) > value(static_cast<std::size_t>(holder))) table.put(slot, static_cast<int>(k));
  }
  std::vector<char> kept(columns.size(), 0);
  table.for_each_held([&](int k) { kept[static_cast<std::size_t>(k)] = 1; });
  // Rule 2: drop a kept column beaten by its own agent's bid on one task fewer.
  std::vector<int> out;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!kept[k]) continue;
    const std::span<const int> tasks = table.tasks(k);
    bool dominated = false;
    for (std::size_t i = 0; i < tasks.size() && tasks.size() > 1 && !dominated; ++i) {
      const int other = table.at(table.find(table.hash(k) ^ table.key(tasks[i]), table.agent(k), tasks, tasks[i]));
      dominated = other >= 0 && value(static_cast<std::size_t>(other)) > value(k) + tolerance;
    }
    if (!dominated) out.push_back(columns[k]);
  }
  return out;
}

}  // namespace mrta::allocation
