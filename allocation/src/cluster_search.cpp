// Large-neighbourhood search over a packing by clusters of related agents (cluster_search.hpp).
#include "cluster_search.hpp"

#include <algorithm>
#include <bit>

namespace mrta::allocation {

namespace {

constexpr double kMoveGain = 1e-9;

/// Per agent, the tasks any of its columns holds (one mask of pool.words words).
std::vector<std::uint64_t> footprints(const ColumnPool& pool) {
  const auto words = static_cast<std::size_t>(pool.words);
  std::vector<std::uint64_t> out(static_cast<std::size_t>(pool.agents) * words, 0);
  for (std::size_t c = 0; c < pool.value.size(); ++c) {
    std::uint64_t* foot = &out[static_cast<std::size_t>(pool.agent[c]) * words];
    const std::uint64_t* mask = pool.mask(static_cast<int>(c));
    for (std::size_t w = 0; w < words; ++w) foot[w] |= mask[w];
  }
  return out;
}

/// The seeds of one cycle: agents without a column, then the others, each by index.
std::vector<int> seed_order(const std::vector<int>& pick) {
  std::vector<int> out;
  for (std::size_t a = 0; a < pick.size(); ++a)
    if (pick[a] < 0) out.push_back(static_cast<int>(a));
  for (std::size_t a = 0; a < pick.size(); ++a)
    if (pick[a] >= 0) out.push_back(static_cast<int>(a));
  return out;
}

}  // namespace

std::vector<std::vector<int>> related_agents(const ColumnPool& pool) {
  const std::vector<std::uint64_t> foot = footprints(pool);
  const auto words = static_cast<std::size_t>(pool.words);
  std::vector<std::vector<int>> out(static_cast<std::size_t>(pool.agents));
  std::vector<std::pair<int, int>> shared;  // (-tasks shared, agent)
  for (int a = 0; a < pool.agents; ++a) {
    shared.clear();
    const std::uint64_t* fa = &foot[static_cast<std::size_t>(a) * words];
    for (int b = 0; b < pool.agents; ++b) {
      if (b == a) continue;
      const std::uint64_t* fb = &foot[static_cast<std::size_t>(b) * words];
      int n = 0;
      for (std::size_t w = 0; w < words; ++w) n += std::popcount(fa[w] & fb[w]);
      if (n > 0) shared.emplace_back(-n, b);
    }
    std::sort(shared.begin(), shared.end());
    for (const auto& [n, b] : shared) out[static_cast<std::size_t>(a)].push_back(b);
  }
  return out;
}

ClusterResult improve_by_clusters(const ColumnPool& pool, const std::vector<int>& packing, const ClusterDef& def,
                                  std::int64_t budget, const SubSolve& solve,
                                  const std::function<bool()>& out_of_time) {
  ClusterResult out;
  std::vector<int> pick(static_cast<std::size_t>(pool.agents), -1);  // agent -> its column
  double value = 0.0;                                                // of the packing in `pick`
  for (int c : packing) {
    pick[static_cast<std::size_t>(pool.agent[static_cast<std::size_t>(c)])] = c;
    value += pool.value[static_cast<std::size_t>(c)];
  }
  const std::vector<std::vector<int>> related = related_agents(pool);
  std::vector<char> freed(static_cast<std::size_t>(pool.agents), 0);
  std::vector<std::uint64_t> fixed(static_cast<std::size_t>(pool.words), 0);
  bool gained = true;
  while (gained && out.work < budget && value < def.target) {
    gained = false;
    for (int seed : seed_order(pick)) {
      if (out.work >= budget || value >= def.target || out_of_time()) break;
      // The cluster: the seed and its most related agents.
      std::vector<int> cluster{seed};
      for (int b : related[static_cast<std::size_t>(seed)]) {
        if (static_cast<int>(cluster.size()) >= def.agents) break;
        cluster.push_back(b);
      }
      for (int a : cluster) freed[static_cast<std::size_t>(a)] = 1;
      std::fill(fixed.begin(), fixed.end(), 0);
      for (std::size_t a = 0; a < pick.size(); ++a) {
        if (freed[a] || pick[a] < 0) continue;
        const std::uint64_t* mask = pool.mask(pick[a]);
        for (std::size_t w = 0; w < fixed.size(); ++w) fixed[w] |= mask[w];
      }
      // The sub-round: the cluster's columns that keep clear of everyone else's tasks.
      WdpProblem sub;
      sub.agents = static_cast<int>(cluster.size());
      sub.tasks = pool.tasks;
      std::vector<int> column_of;  // sub column -> pool column
      double held = 0.0;           // what the cluster holds now
      for (std::size_t k = 0; k < cluster.size(); ++k) {
        const int a = cluster[k];
        if (pick[static_cast<std::size_t>(a)] >= 0)
          held += pool.value[static_cast<std::size_t>(pick[static_cast<std::size_t>(a)])];
        for (int c : pool.by_agent[static_cast<std::size_t>(a)]) {
          if (!pool.clear_of(c, fixed)) continue;
          const auto tasks = pool.tasks_of(c);
          sub.columns.push_back(
              WdpColumn{static_cast<int>(k), {tasks.begin(), tasks.end()}, pool.value[static_cast<std::size_t>(c)]});
          column_of.push_back(c);
        }
      }
      for (int a : cluster) freed[static_cast<std::size_t>(a)] = 0;
      const SolveResult r = solve(sub, std::min(def.move_budget, budget - out.work));
      out.work += r.nodes;
      ++out.moves;
      if (!(r.objective > held + kMoveGain)) continue;
      value += r.objective - held;
      for (int a : cluster) pick[static_cast<std::size_t>(a)] = -1;
      for (int s : r.chosen) {
        const int c = column_of[static_cast<std::size_t>(s)];
        pick[static_cast<std::size_t>(pool.agent[static_cast<std::size_t>(c)])] = c;
      }
      ++out.improving;
      gained = true;
    }
  }
  for (int c : pick)
    if (c >= 0) out.packing.push_back(c);
  std::sort(out.packing.begin(), out.packing.end());
  return out;
}

}  // namespace mrta::allocation
