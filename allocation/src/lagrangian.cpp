// Lagrangian bound of the set-packing program (paper, eq. 1) by subgradient descent.
#include "lagrangian.hpp"

#include "set_packing.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace mrta::allocation {

namespace {

constexpr double kTolerance = 1e-9;

/// One projected step p <- max(0, p - step g) with g_t = 1 - times task t is picked;
/// false when the projected subgradient is zero (the picks are then an optimal packing).
bool subgradient_step(const ColumnPool& pool, const std::vector<int>& pick, double bound, double target, double scale,
                      std::vector<double>& p) {
  std::vector<double> g(p.size(), 1.0);
  for (int c : pick) {
    if (c < 0) continue;
    for (int t : pool.tasks_of(c)) g[static_cast<std::size_t>(t)] -= 1.0;
  }
  double norm = 0.0;
  for (std::size_t t = 0; t < p.size(); ++t) {
    if (p[t] > 0.0 || g[t] < 0.0) norm += g[t] * g[t];
  }
  if (norm == 0.0) return false;
  const double step = scale * (bound - target) / norm;
  for (std::size_t t = 0; t < p.size(); ++t) p[t] = std::max(0.0, p[t] - step * g[t]);
  return true;
}

}  // namespace

ColumnPool make_pool(const WdpProblem& problem, const std::vector<int>& columns) {
  ColumnPool pool;
  pool.agents = problem.agents;
  pool.tasks = problem.tasks;
  pool.words = task_words(problem.tasks);
  pool.by_agent.resize(static_cast<std::size_t>(problem.agents));
  pool.task_start.push_back(0);
  pool.masks.assign(columns.size() * static_cast<std::size_t>(pool.words), 0);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const WdpColumn& column = problem.columns[static_cast<std::size_t>(columns[c])];
    pool.original.push_back(columns[c]);
    pool.agent.push_back(column.agent);
    pool.value.push_back(column.value);
    pool.task_index.insert(pool.task_index.end(), column.tasks.begin(), column.tasks.end());
    pool.task_start.push_back(static_cast<int>(pool.task_index.size()));
    for (int t : column.tasks) {
      pool.masks[c * static_cast<std::size_t>(pool.words) + static_cast<std::size_t>(t / 64)] |= std::uint64_t{1}
                                                                                                 << (t % 64);
    }
    pool.by_agent[static_cast<std::size_t>(column.agent)].push_back(static_cast<int>(c));
  }
  return pool;
}

double lagrangian_value(const ColumnPool& pool, const AgentLists& lists, const std::vector<double>& p,
                        std::vector<int>& pick) {
  double bound = std::accumulate(p.begin(), p.end(), 0.0);
  for (std::size_t a = 0; a < lists.size(); ++a) {
    double best = 0.0;
    pick[a] = -1;
    for (int c : lists[a]) {
      double r = pool.value[static_cast<std::size_t>(c)];
      for (int t : pool.tasks_of(c)) r -= p[static_cast<std::size_t>(t)];
      if (r > best) {
        best = r;
        pick[a] = c;
      }
    }
    bound += best;
  }
  return bound;
}

Descent descend(const ColumnPool& pool, const AgentLists& lists, std::vector<double> p, const DescentDef& def,
                const std::function<double()>& target,
                const std::function<void(const std::vector<double>&, const std::vector<int>&, int)>& on_picks) {
  Descent best{p, std::numeric_limits<double>::infinity()};
  std::vector<int> pick(lists.size(), -1);
  double scale = 2.0;
  int stall = 0;
  for (int it = 0; it < def.iterations && scale > 1e-3; ++it) {
    const double bound = lagrangian_value(pool, lists, p, pick);
    if (on_picks) on_picks(p, pick, it);
    if (bound < best.bound - kTolerance) {
      best = Descent{p, bound};
      stall = 0;
    } else if (++stall >= def.stall) {
      scale *= 0.5;
      stall = 0;
    }
    if (best.bound <= target() + kTolerance) break;
    if (!subgradient_step(pool, pick, bound, target(), scale, p)) break;
  }
  return best;
}

std::vector<double> reduced_values(const ColumnPool& pool, const std::vector<double>& p) {
  std::vector<double> reduced = pool.value;
  for (std::size_t c = 0; c < reduced.size(); ++c) {
    for (int t : pool.tasks_of(static_cast<int>(c))) reduced[c] -= p[static_cast<std::size_t>(t)];
  }
  return reduced;
}

std::vector<int> pack_greedily(const ColumnPool& pool, std::vector<int> columns, const std::vector<double>& key) {
  std::stable_sort(columns.begin(), columns.end(),
                   [&](int a, int b) { return key[static_cast<std::size_t>(a)] > key[static_cast<std::size_t>(b)]; });
  PackingState state(pool.agents, pool.tasks);
  std::vector<int> out;
  for (int c : columns) {
    const auto j = static_cast<std::size_t>(c);
    if (!state.fits(pool.agent[j], pool.tasks_of(c))) continue;
    state.take(pool.agent[j], pool.tasks_of(c));
    out.push_back(c);
  }
  return out;
}

}  // namespace mrta::allocation
