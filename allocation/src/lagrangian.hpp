#pragma once
// Lagrangian relaxation of the task rows of the set-packing program (paper, eq. 1), used by
// the exact winner solver for its bounds. For task prices p >= 0,
//   L(p) = sum_t p_t + sum_agents max(0, max_j (v_j - p(B_j)))
// bounds every packing from above (each agent keeps its own row, the task rows are priced).
// Its minimum over p equals the LP bound; subgradient descent gets close to it cheaply.
#include "mrta/allocation/winner_solver.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace mrta::allocation {

/// The positive columns of an instance in search form: flat task masks and per-agent lists.
struct ColumnPool {
  int agents = 0;
  int tasks = 0;
  int words = 0;                           ///< 64-bit words per task set
  std::vector<int> original;               ///< pool column -> problem column
  std::vector<int> agent;                  ///< pool column -> dense agent
  std::vector<double> value;               ///< pool column -> value
  std::vector<int> task_start;             ///< column c's tasks: task_index[task_start[c] ..
  std::vector<int> task_index;             ///< .. task_start[c+1]), flat for the inner loops
  std::vector<std::uint64_t> masks;        ///< column c -> words [c*words, (c+1)*words)
  std::vector<std::vector<int>> by_agent;  ///< agent -> its pool columns, increasing

  /// The tasks of pool column c.
  std::span<const int> tasks_of(int c) const {
    const auto j = static_cast<std::size_t>(c);
    return {task_index.data() + task_start[j], static_cast<std::size_t>(task_start[j + 1] - task_start[j])};
  }
  /// The task mask of pool column c.
  const std::uint64_t* mask(int c) const {
    return &masks[static_cast<std::size_t>(c) * static_cast<std::size_t>(words)];
  }
  /// True when pool column c holds no task (or row) of the task set `used` (words words).
  bool clear_of(int c, const std::vector<std::uint64_t>& used) const {
    const std::uint64_t* m = mask(c);
    const std::uint64_t* u = used.data();
    for (std::size_t w = 0, n = used.size(); w < n; ++w) {
      if (m[w] & u[w]) return false;
    }
    return true;
  }
  /// True when pool columns a and b hold a task (or row) in common.
  bool overlap(int a, int b) const {
    const std::uint64_t* ma = mask(a);
    const std::uint64_t* mb = mask(b);
    for (int w = 0; w < words; ++w) {
      if (ma[w] & mb[w]) return true;
    }
    return false;
  }
};

/// The pool of the given problem columns (indices increasing).
ColumnPool make_pool(const WdpProblem& problem, const std::vector<int>& columns);

/// Per agent, the pool columns a subproblem may use.
using AgentLists = std::vector<std::vector<int>>;

/// L(p) over `lists`; `pick` gets each agent's maximising column (-1: none).
double lagrangian_value(const ColumnPool& pool, const AgentLists& lists, const std::vector<double>& p,
                        std::vector<int>& pick);

/// Settings of one subgradient descent.
struct DescentDef {
  int iterations = 300;  ///< at most this many evaluations of L
  int stall = 5;         ///< halve the step after this many iterations without improvement
};

/// Best prices found and their bound.
struct Descent {
  std::vector<double> prices;
  double bound = 0.0;
};

/// Projected subgradient descent with Polyak steps from prices `p` towards `target()`, a lower
/// bound on the subproblem (the incumbent). Stops once the bound is <= target(). `on_picks`,
/// if set, sees each iteration's prices, picks and index (for primal heuristics).
Descent descend(const ColumnPool& pool, const AgentLists& lists, std::vector<double> p, const DescentDef& def,
                const std::function<double()>& target,
                const std::function<void(const std::vector<double>&, const std::vector<int>&, int)>& on_picks);

/// Reduced values v_j - p(B_j) of every pool column.
std::vector<double> reduced_values(const ColumnPool& pool, const std::vector<double>& p);

/// Packs `columns` greedily by decreasing `key` (ties: lower index first), skipping any that
/// shares a task or an agent with those taken.
std::vector<int> pack_greedily(const ColumnPool& pool, std::vector<int> columns, const std::vector<double>& key);

}  // namespace mrta::allocation
