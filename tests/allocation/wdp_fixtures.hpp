#pragma once
// Winner-determination instances for the solver tests, and their optimum by enumeration.
#include "lagrangian.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/rng.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace mrta::allocation::fixtures {

namespace detail {
inline double best_from(const WdpProblem& p, int agent, std::vector<char>& used) {
  if (agent == p.agents) return 0.0;
  double best = best_from(p, agent + 1, used);
  for (const WdpColumn& c : p.columns) {
    if (c.agent != agent) continue;
    bool clash = false;
    for (int t : c.tasks) clash = clash || used[static_cast<std::size_t>(t)];
    if (clash) continue;
    for (int t : c.tasks) used[static_cast<std::size_t>(t)] = 1;
    best = std::max(best, c.value + best_from(p, agent + 1, used));
    for (int t : c.tasks) used[static_cast<std::size_t>(t)] = 0;
  }
  return best;
}
}  // namespace detail

/// The best packing's value, by enumerating, agent by agent, none or each of its columns.
inline double brute_force_optimum(const WdpProblem& p) {
  std::vector<char> used(static_cast<std::size_t>(p.tasks), 0);
  return detail::best_from(p, 0, used);
}

/// A small random round: 2 to 1 + `max_agents` agents, 3 to 2 + `max_tasks` tasks, each agent
/// 1 to `max_bids` bids on bundles holding each task with chance 1/3 (one task at least),
/// worth 1 to `max_value`.
inline WdpProblem small_random_round(Rng& rng, int max_agents, int max_tasks, int max_bids, int max_value) {
  const int agents = 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_agents)));
  const int tasks = 3 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_tasks)));
  WdpProblem p{agents, tasks, {}};
  for (int a = 0; a < agents; ++a) {
    const int bids = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_bids)));
    for (int b = 0; b < bids; ++b) {
      std::vector<int> bundle;
      for (int t = 0; t < tasks; ++t)
        if (rng.below(3) == 0) bundle.push_back(t);
      if (bundle.empty()) bundle.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(tasks))));
      p.columns.push_back(
          WdpColumn{a, bundle, 1.0 + static_cast<double>(rng.below(static_cast<std::uint64_t>(max_value)))});
    }
  }
  return p;
}

/// An `out_of_time` that never says so.
inline bool never() { return false; }

/// The solvers' column pool of every column of `p`.
inline ColumnPool pool_of_all(const WdpProblem& p) {
  std::vector<int> all(p.columns.size());
  std::iota(all.begin(), all.end(), 0);
  return make_pool(p, all);
}

}  // namespace mrta::allocation::fixtures
