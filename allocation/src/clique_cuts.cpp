// Clique separation for the set-packing LP (clique_cuts.hpp).
#include "clique_cuts.hpp"

#include "set_packing.hpp"

#include <algorithm>
#include <cstdint>
#include <set>

namespace mrta::allocation {

namespace {

constexpr double kPositive = 1e-6;  // x above this counts as used by the LP

bool conflict(const ColumnPool& pool, int a, int b) {
  return pool.agent[static_cast<std::size_t>(a)] == pool.agent[static_cast<std::size_t>(b)] || pool.overlap(a, b);
}

bool conflicts_with_all(const ColumnPool& pool, int c, const std::vector<int>& clique) {
  return std::all_of(clique.begin(), clique.end(), [&](int m) { return m == c || conflict(pool, c, m); });
}

/// Every pool column conflicting with column `c` (sharing a task or its agent), increasing.
/// `mark` (one entry a pool column, none equal to `stamp`) keeps each column once: with cut
/// rows among the tasks a column's rows list the same columns many times over.
std::vector<int> neighbours(const ColumnPool& pool, const std::vector<std::vector<int>>& by_task, int c,
                            std::vector<int>& mark, int stamp) {
  std::vector<int> out;
  auto add = [&](const std::vector<int>& list) {
    for (int m : list) {
      if (mark[static_cast<std::size_t>(m)] == stamp) continue;
      mark[static_cast<std::size_t>(m)] = stamp;
      out.push_back(m);
    }
  };
  add(pool.by_agent[static_cast<std::size_t>(pool.agent[static_cast<std::size_t>(c)])]);
  for (int t : pool.tasks_of(c)) add(by_task[static_cast<std::size_t>(t)]);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::vector<int>> violated_cliques(const ColumnPool& pool, const std::vector<double>& x,
                                               const std::vector<double>& reduced, const CliqueDef& def) {
  std::vector<int> used;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (x[c] > kPositive) used.push_back(static_cast<int>(c));
  }
  std::stable_sort(used.begin(), used.end(),
                   [&](int a, int b) { return x[static_cast<std::size_t>(a)] > x[static_cast<std::size_t>(b)]; });
  std::vector<std::vector<int>> by_task(static_cast<std::size_t>(pool.tasks));
  for (std::size_t c = 0; c < pool.value.size(); ++c) {
    for (int t : pool.tasks_of(static_cast<int>(c)))
      by_task[static_cast<std::size_t>(t)].push_back(static_cast<int>(c));
  }
  std::vector<int> mark(pool.value.size(), 0);
  int stamp = 0;
  std::set<std::vector<int>> grown, seen;
  std::vector<std::pair<double, std::vector<int>>> found;
  for (int seed : used) {
    std::vector<int> clique{seed};
    double sum = x[static_cast<std::size_t>(seed)];
    for (int c : used) {
      if (c == seed || !conflicts_with_all(pool, c, clique)) continue;
      clique.push_back(c);
      sum += x[static_cast<std::size_t>(c)];
    }
    if (sum <= 1.0 + def.min_violation) continue;
    std::vector<int> key = clique;
    std::sort(key.begin(), key.end());
    if (!grown.insert(std::move(key)).second) continue;  // another seed grew the same clique
    std::vector<int> extra = neighbours(pool, by_task, seed, mark, ++stamp);
    std::stable_sort(extra.begin(), extra.end(), [&](int a, int b) {
      return reduced[static_cast<std::size_t>(a)] < reduced[static_cast<std::size_t>(b)];
    });
    int tried = 0;
    for (int c : extra) {
      if (x[static_cast<std::size_t>(c)] > kPositive) continue;  // members already, or not in every conflict
      if (++tried > def.max_lift) break;
      if (conflicts_with_all(pool, c, clique)) clique.push_back(c);
    }
    std::sort(clique.begin(), clique.end());
    if (!seen.insert(clique).second) continue;
    found.emplace_back(sum, std::move(clique));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (found.size() > static_cast<std::size_t>(std::max(def.max_cuts, 0)))
    found.resize(static_cast<std::size_t>(std::max(def.max_cuts, 0)));
  std::vector<std::vector<int>> out;
  out.reserve(found.size());
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

ColumnPool with_rows(const ColumnPool& pool, const std::vector<std::vector<int>>& rows) {
  std::vector<std::vector<int>> extra(pool.value.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int c : rows[k]) extra[static_cast<std::size_t>(c)].push_back(pool.tasks + static_cast<int>(k));
  }
  ColumnPool out;
  out.agents = pool.agents;
  out.tasks = pool.tasks + static_cast<int>(rows.size());
  out.words = task_words(out.tasks);
  out.original = pool.original;
  out.agent = pool.agent;
  out.value = pool.value;
  out.by_agent = pool.by_agent;
  out.task_start.push_back(0);
  out.masks.assign(pool.value.size() * static_cast<std::size_t>(out.words), 0);
  for (std::size_t c = 0; c < pool.value.size(); ++c) {
    const auto tasks = pool.tasks_of(static_cast<int>(c));
    out.task_index.insert(out.task_index.end(), tasks.begin(), tasks.end());
    out.task_index.insert(out.task_index.end(), extra[c].begin(), extra[c].end());
    out.task_start.push_back(static_cast<int>(out.task_index.size()));
    std::uint64_t* mask = &out.masks[c * static_cast<std::size_t>(out.words)];
    for (int t : out.tasks_of(static_cast<int>(c))) mask[t / 64] |= std::uint64_t{1} << (t % 64);
  }
  return out;
}

}  // namespace mrta::allocation
