// LP-based branch and bound (lp_branch.hpp). The model holds every pool column: rows
// 0..tasks-1 are the pool's rows (tasks, then cuts), then one row an agent of several columns; Clp minimises the
// negated values. A node is the list of its fixings from the root: switching nodes resets the
// bounds of the last node's columns and sets the new node's, and the dual simplex starts from
// the basis the last node left (a fixing makes the old basis primal infeasible, not dual).
#include "lp_branch.hpp"

#include "clp_stop.hpp"
#include "lp_relaxation.hpp"

#include <ClpSimplex.hpp>
#include <CoinError.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace mrta::allocation {

// A named namespace, not an anonymous one: unity builds put several sources in one unit.
namespace lp_branching {

constexpr double kTolerance = 1e-9;  // a packing must beat the incumbent by this much
constexpr double kIntegral = 1e-6;   // x within this of 0 or 1 counts as integral
constexpr double kInf = std::numeric_limits<double>::infinity();

double value_in(const ColumnPool& pool, const std::vector<int>& packing) {
  double v = 0.0;
  for (int c : packing) v += pool.value[static_cast<std::size_t>(c)];
  return v;
}

struct Fix {
  int column = 0;
  bool one = false;
};

struct Node {
  double bound = kInf;     // a bound on the packings of the node (its parent's)
  std::int64_t order = 0;  // creation order, for ties
  std::vector<Fix> fixes;  // from the root
};

// Best bound first; ties: deeper first (closer to a packing), then the older.
struct Lower {
  bool operator()(const Node& a, const Node& b) const {
    if (a.bound != b.bound) return a.bound < b.bound;
    if (a.fixes.size() != b.fixes.size()) return a.fixes.size() < b.fixes.size();
    return a.order > b.order;
  }
};

class Branching {
 public:
  Branching(const ColumnPool& pool, const LpBranchDef& def, StopToken stop)
      : pool_(pool), stop_(stop), def_(def), banned_at_(pool.value.size(), -1), key_(pool.value.size()) {
    lp_.setLogLevel(0);
    stop_on_request(lp_, stop, def.deadline);
    lp_.scaling(0);  // every coefficient is 1 (as at the root, lp_relaxation.cpp)
    lp_.setMaximumIterations(def.iterations);
    // An agent of one column needs no row: the column's own bound x <= 1 is its row (a
    // combinatorial auction's single bids, each its own bidder, would double the rows).
    std::vector<int> agent_row(static_cast<std::size_t>(pool.agents), -1);
    int rows = pool.tasks;
    for (int a = 0; a < pool.agents; ++a) {
      if (pool.by_agent[static_cast<std::size_t>(a)].size() > 1) agent_row[static_cast<std::size_t>(a)] = rows++;
    }
    std::vector<CoinBigIndex> start{0};
    std::vector<int> index;
    for (std::size_t c = 0; c < pool.value.size(); ++c) {
      for (int t : pool.tasks_of(static_cast<int>(c))) index.push_back(t);
      const int row = agent_row[static_cast<std::size_t>(pool.agent[c])];
      if (row >= 0) index.push_back(row);
      start.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    const std::vector<double> ones(index.size(), 1.0);
    const std::size_t n = pool.value.size();
    std::vector<double> lower(n, 0.0), upper(n, 1.0), objective(n);
    for (std::size_t c = 0; c < n; ++c) objective[c] = -pool.value[c];
    const std::vector<double> row_lower(static_cast<std::size_t>(rows), -COIN_DBL_MAX);
    const std::vector<double> row_upper(static_cast<std::size_t>(rows), 1.0);
    lp_.loadProblem(static_cast<int>(n), rows, start.data(), index.data(), ones.data(), lower.data(), upper.data(),
                    objective.data(), row_lower.data(), row_upper.data());
  }

  LpBranchResult run(const std::vector<int>& incumbent, std::int64_t budget, const std::function<bool()>& out_of_time) {
    LpBranchResult out;
    out.packing = incumbent;
    out.value = value_of(incumbent);
    std::vector<Node> queue;
    std::optional<Node> current = Node{};
    std::int64_t created = 1;
    double lost = -kInf;  // bounds of nodes Clp could not solve: they stay open
    for (;;) {
      if (!current) {
        if (queue.empty()) break;
        std::pop_heap(queue.begin(), queue.end(), Lower{});
        current = std::move(queue.back());
        queue.pop_back();
      }
      if (current->bound <= out.value + kTolerance) {
        // Best bound first: once the best open node cannot beat the packing, none can.
        if (queue.empty() || queue.front().bound <= out.value + kTolerance) queue.clear();
        current.reset();
        continue;
      }
      // The heap's front is its highest bound, so the open bound is known without a scan.
      const double open = std::max({current->bound, queue.empty() ? -kInf : queue.front().bound, lost});
      // A node's simplex may take the pivots the budget has left, no more: one it cannot
      // finish stays open, so the work never passes the budget by more than a node's unit.
      const std::int64_t pivots_left = (budget - out.work - 1) / std::max<std::int64_t>(def_.pivot_units, 1);
      if (within_gap(open, out.value, def_.gap) || pivots_left <= 0 || out_of_time()) {
        out.bound = std::max(out.value, open);
        return out;
      }
      lp_.setMaximumIterations(static_cast<int>(std::min<std::int64_t>(def_.iterations, pivots_left)));
      apply(current->fixes);
      // The dual simplex stops once its objective (a bound on the node, every iterate being
      // dual feasible) cannot beat the packing; the node is then pruned when its Lagrangian
      // bound at those duals confirms it, else solved to the end.
      lp_.setDualObjectiveLimit(-(out.value + kTolerance));
      lp_.dual();
      stop_.throw_if_requested();
      ++out.nodes;
      out.work += 1 + def_.pivot_units * lp_.numberIterations();
      if (lp_.isProvenPrimalInfeasible()) {
        current.reset();
        continue;
      }
      if (lp_.isDualObjectiveLimitReached()) {
        if (node_bound(current->fixes) <= out.value + kTolerance) {
          current.reset();
          continue;
        }
        lp_.setDualObjectiveLimit(COIN_DBL_MAX);
        const std::int64_t rest = (budget - out.work) / std::max<std::int64_t>(def_.pivot_units, 1);
        if (rest <= 0) {
          lost = std::max(lost, current->bound);
          current.reset();
          continue;
        }
        lp_.setMaximumIterations(static_cast<int>(std::min<std::int64_t>(def_.iterations, rest)));
        lp_.dual();
        stop_.throw_if_requested();
        out.work += def_.pivot_units * lp_.numberIterations();
        if (lp_.isProvenPrimalInfeasible()) {
          current.reset();
          continue;
        }
      }
      if (!lp_.isProvenOptimal()) {
        lost = std::max(lost, current->bound);
        current.reset();
        continue;
      }
      const double bound = std::min(current->bound, node_bound(current->fixes));
      if (bound <= out.value + kTolerance) {
        current.reset();
        continue;
      }
      const double* x = lp_.primalColumnSolution();
      const int branch = fractional(x);
      offer(out, rounded(x));
      if (branch < 0) {  // integral: the node's best packing is its LP solution
        current.reset();
        continue;
      }
      if (bound <= out.value + kTolerance) {  // the rounded packing raised the incumbent to it
        current.reset();
        continue;
      }
      Node zero{bound, created++, current->fixes};
      zero.fixes.push_back(Fix{branch, false});
      queue.push_back(std::move(zero));
      std::push_heap(queue.begin(), queue.end(), Lower{});
      current->bound = bound;
      current->order = created++;
      current->fixes.push_back(Fix{branch, true});
    }
    out.proved = lost == -kInf;
    out.bound = std::max(out.value, lost);
    return out;
  }

 private:
  double value_of(const std::vector<int>& packing) const { return value_in(pool_, packing); }

  void offer(LpBranchResult& out, const std::vector<int>& packing) const {
    const double v = value_of(packing);
    if (v <= out.value + kTolerance) return;
    out.value = v;
    out.packing = packing;
  }

  // Resets the bounds the last node set and sets those of `fixes`.
  void apply(const std::vector<Fix>& fixes) {
    for (int c : applied_) lp_.setColumnBounds(c, 0.0, 1.0);
    applied_.clear();
    for (const Fix& f : fixes) {
      lp_.setColumnBounds(f.column, f.one ? 1.0 : 0.0, f.one ? 1.0 : 0.0);
      applied_.push_back(f.column);
    }
  }

  // The Lagrangian bound of the node at the LP's row duals: the fixed columns' value, plus
  // the prices of the rows they leave free, plus each free agent's best reduced value over
  // the columns the fixings allow.
  double node_bound(const std::vector<Fix>& fixes) {
    ++stamp_;
    std::vector<std::uint64_t> used(static_cast<std::size_t>(pool_.words), 0);
    std::vector<char> agent_used(static_cast<std::size_t>(pool_.agents), 0);
    double fixed = 0.0;
    for (const Fix& f : fixes) {
      const auto c = static_cast<std::size_t>(f.column);
      if (!f.one) {
        banned_at_[c] = stamp_;
        continue;
      }
      const std::uint64_t* m = pool_.mask(f.column);
      for (std::size_t w = 0; w < used.size(); ++w) used[w] |= m[w];
      agent_used[static_cast<std::size_t>(pool_.agent[c])] = 1;
      fixed += pool_.value[c];
    }
    AgentLists lists(static_cast<std::size_t>(pool_.agents));
    for (int a = 0; a < pool_.agents; ++a) {
      if (agent_used[static_cast<std::size_t>(a)]) continue;
      for (int c : pool_.by_agent[static_cast<std::size_t>(a)]) {
        if (banned_at_[static_cast<std::size_t>(c)] != stamp_ && pool_.clear_of(c, used))
          lists[static_cast<std::size_t>(a)].push_back(c);
      }
    }
    const double* dual = lp_.getRowPrice();
    prices_.assign(static_cast<std::size_t>(pool_.tasks), 0.0);
    for (int t = 0; t < pool_.tasks; ++t) {
      if (!(used[static_cast<std::size_t>(t / 64)] & (std::uint64_t{1} << (t % 64))))
        prices_[static_cast<std::size_t>(t)] = std::max(0.0, -dual[t]);
    }
    std::vector<int> pick(lists.size(), -1);
    return fixed + lagrangian_value(pool_, lists, prices_, pick);
  }

  // The fractional column of largest min(x, 1 - x) times its value (ties: the lowest index);
  // -1 when x is integral. Weighing by value puts first the fixings that move the bound
  // most: on 12 generated auctions at the default budget it proved 11 in 3.4 s, the column
  // nearest 0.5 proved 9 in 6.0 s, the largest fractional x none of 5 (docs/performance.md).
  int fractional(const double* x) const {
    int best = -1;
    double score = kInf;
    for (std::size_t c = 0; c < pool_.value.size(); ++c) {
      if (x[c] <= kIntegral || x[c] >= 1.0 - kIntegral) continue;
      const double d = -std::min(x[c], 1.0 - x[c]) * pool_.value[c];
      if (d < score) {
        score = d;
        best = static_cast<int>(c);
      }
    }
    return best;
  }

  // The LP solution rounded: columns by decreasing x, then by reduced value at the node's prices.
  std::vector<int> rounded(const double* x) {
    for (std::size_t c = 0; c < key_.size(); ++c) key_[c] = x[c];
    return round_lp(pool_, key_, prices_);
  }

  const ColumnPool& pool_;
  StopToken stop_;
  LpBranchDef def_;
  ClpSimplex lp_;
  std::vector<int> applied_;    // columns whose bounds the last node set
  std::vector<int> banned_at_;  // column -> the stamp of the last node that fixed it at 0
  int stamp_ = 0;
  std::vector<double> prices_;  // the last node's row prices (0 on rows its fixings use)
  std::vector<double> key_;
};

}  // namespace lp_branching

LpBranchResult lp_branch_and_bound(const ColumnPool& pool, const std::vector<int>& incumbent, const LpBranchDef& def,
                                   std::int64_t budget, const std::function<bool()>& out_of_time, StopToken stop) {
  try {
    lp_branching::Branching search(pool, def, stop);
    return search.run(incumbent, budget, out_of_time);
  } catch (const CoinError&) {
    LpBranchResult out;
    out.packing = incumbent;
    out.value = lp_branching::value_in(pool, incumbent);
    out.bound = std::numeric_limits<double>::infinity();
    out.solved = false;
    return out;
  }
}

}  // namespace mrta::allocation
