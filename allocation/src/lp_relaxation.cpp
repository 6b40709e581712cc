// LP relaxation of the set-packing program by Clp (lp_relaxation.hpp). Rows 0..tasks-1 are
// the tasks, then one per agent, then the cuts; each column has a 1 in its tasks' rows, its
// agent's row and the rows of the cuts holding it. Clp minimises, so the objective is the
// negated value; the duals of a minimisation's <= rows are <= 0, so the prices are their
// negation. The prices only need to be >= 0 for the Lagrangian bound to be valid: a dual off
// by Clp's tolerances loosens the bound a little, it never makes it wrong.
//
// Column generation: the model holds only some pool columns (each agent's most valuable
// ones at first); after each solve every pool column is priced with the row duals and the
// most attractive ones join, until none is attractive, when the model's optimum is the LP
// optimum over the whole pool. Large rounds hold tens of thousands of columns of which the
// optimum uses a few hundred, and a simplex pivot costs time in the columns it holds.
#include "lp_relaxation.hpp"

#include "clp_stop.hpp"

#include <ClpSimplex.hpp>
#include <CoinError.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrta::allocation {

namespace {

constexpr double kIntegral = 1e-6;     // x within this of 0 or 1 counts as integral
constexpr double kCutProgress = 1e-3;  // a pass must lower the LP bound by this fraction
constexpr int kStartColumns = 30;      // per agent, the most valuable, in the first model
constexpr int kJoinColumns = 20;       // per agent and pricing round, the most attractive
constexpr double kAttractive = 1e-7;   // reduced value above this joins the model
constexpr int kPricingRounds = 200;    // at most, per solve

/// The model over a growing subset of the pool's columns.
class Master {
 public:
  Master(const ColumnPool& pool, int iterations, StopToken stop, WallDeadline deadline = std::nullopt)
      : pool_(&pool), in_(pool.value.size(), -1), stop_(stop) {
    lp_.setLogLevel(0);
    stop_on_request(lp_, stop, deadline);
    // Every coefficient is 1: scaling buys nothing, and without it the same pivots run about
    // a quarter faster (measured on the 50 x 500 rounds, docs/performance.md).
    lp_.scaling(0);
    const int rows = pool.tasks + pool.agents;
    lp_.resize(rows, 0);
    for (int r = 0; r < rows; ++r) lp_.setRowBounds(r, -COIN_DBL_MAX, 1.0);
    lp_.setMaximumIterations(iterations);
    tasks_ = pool.tasks;
    std::vector<int> start;
    for (const std::vector<int>& list : pool.by_agent) {
      std::vector<int> best = list;
      std::stable_sort(best.begin(), best.end(), [&](int a, int b) {
        return pool.value[static_cast<std::size_t>(a)] > pool.value[static_cast<std::size_t>(b)];
      });
      if (best.size() > static_cast<std::size_t>(kStartColumns)) best.resize(static_cast<std::size_t>(kStartColumns));
      start.insert(start.end(), best.begin(), best.end());
    }
    std::sort(start.begin(), start.end());
    add(start);
  }

  /// The pool whose rows the model holds (the cuts after the tasks); same columns.
  void set_rows(const ColumnPool& pool) { pool_ = &pool; }
  ClpSimplex& lp() { return lp_; }

  /// Solves (the dual simplex first, the primal after columns join) and generates columns
  /// until none is attractive; false when Clp gives no optimal basis.
  bool solve() {
    lp_.dual();
    stop_.throw_if_requested();
    pivots_ += lp_.numberIterations();
    for (int round = 0; round < kPricingRounds; ++round) {
      if (!lp_.isProvenOptimal()) return false;
      if (!add(attractive())) return true;
      lp_.primal();
      stop_.throw_if_requested();
      pivots_ += lp_.numberIterations();
    }
    return lp_.isProvenOptimal();
  }
  /// Simplex pivots of every solve so far.
  long pivots() const { return pivots_; }

  /// Row prices (>= 0) of the pool's rows, tasks then cuts.
  std::vector<double> prices() const {
    const double* dual = lp_.getRowPrice();
    std::vector<double> p(static_cast<std::size_t>(pool_->tasks));
    for (int r = 0; r < pool_->tasks; ++r) p[static_cast<std::size_t>(r)] = std::max(0.0, -dual[model_row(r)]);
    return p;
  }
  /// x over the whole pool (0 outside the model).
  std::vector<double> x() const {
    std::vector<double> out(pool_->value.size(), 0.0);
    const double* v = lp_.primalColumnSolution();
    for (std::size_t k = 0; k < columns_.size(); ++k) out[static_cast<std::size_t>(columns_[k])] = v[k];
    return out;
  }
  /// LP reduced cost (>= 0 at an optimum: how far each pool column is from entering).
  std::vector<double> reduced_costs() const {
    const std::vector<double> p = prices();
    const std::vector<double> mu = agent_prices();
    std::vector<double> out(pool_->value.size());
    for (std::size_t c = 0; c < out.size(); ++c) out[c] = -reduced_value(static_cast<int>(c), p, mu);
    return out;
  }
  /// Adds a cut row over pool columns (those in the model get their coefficient now, the
  /// others when they join, from the pool's rows).
  void add_rows(const std::vector<std::vector<int>>& rows) {
    std::vector<CoinBigIndex> start{0};
    std::vector<int> members;
    for (const auto& row : rows) {
      for (int c : row) {
        if (in_[static_cast<std::size_t>(c)] >= 0) members.push_back(in_[static_cast<std::size_t>(c)]);
      }
      start.push_back(static_cast<CoinBigIndex>(members.size()));
    }
    const std::vector<double> ones(members.size(), 1.0);
    const std::vector<double> lower(rows.size(), -COIN_DBL_MAX), upper(rows.size(), 1.0);
    lp_.addRows(static_cast<int>(rows.size()), lower.data(), upper.data(), start.data(), members.data(), ones.data());
  }
  /// Model column k -> pool column.
  const std::vector<int>& columns() const { return columns_; }

 private:
  int model_row(int r) const { return r < tasks_ ? r : r + pool_->agents; }

  /// Value of pool column c less the prices of its rows (`p`: tasks and cuts) and its agent's.
  double reduced_value(int c, const std::vector<double>& p, const std::vector<double>& mu) const {
    const auto j = static_cast<std::size_t>(c);
    double r = pool_->value[j] - mu[static_cast<std::size_t>(pool_->agent[j])];
    for (int t : pool_->tasks_of(c)) r -= p[static_cast<std::size_t>(t)];
    return r;
  }

  std::vector<double> agent_prices() const {
    const double* dual = lp_.getRowPrice();
    std::vector<double> mu(static_cast<std::size_t>(pool_->agents));
    for (int a = 0; a < pool_->agents; ++a) mu[static_cast<std::size_t>(a)] = std::max(0.0, -dual[tasks_ + a]);
    return mu;
  }

  /// Per agent, its most attractive columns outside the model (reduced value > 0).
  std::vector<int> attractive() const {
    const std::vector<double> p = prices();
    const std::vector<double> mu = agent_prices();
    std::vector<int> out;
    std::vector<std::pair<double, int>> best;
    for (int a = 0; a < pool_->agents; ++a) {
      best.clear();
      for (int c : pool_->by_agent[static_cast<std::size_t>(a)]) {
        if (in_[static_cast<std::size_t>(c)] >= 0) continue;
        const double r = reduced_value(c, p, mu);
        if (r > kAttractive) best.emplace_back(-r, c);
      }
      const std::size_t keep = std::min(best.size(), static_cast<std::size_t>(kJoinColumns));
      std::partial_sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(keep), best.end());
      for (std::size_t k = 0; k < keep; ++k) out.push_back(best[k].second);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  /// Adds pool columns to the model; false when there are none.
  bool add(const std::vector<int>& pool_columns) {
    if (pool_columns.empty()) return false;
    std::vector<CoinBigIndex> start{0};
    std::vector<int> rows;
    std::vector<double> objective;
    for (int c : pool_columns) {
      for (int t : pool_->tasks_of(c)) rows.push_back(model_row(t));
      rows.push_back(tasks_ + pool_->agent[static_cast<std::size_t>(c)]);
      start.push_back(static_cast<CoinBigIndex>(rows.size()));
      objective.push_back(-pool_->value[static_cast<std::size_t>(c)]);
      in_[static_cast<std::size_t>(c)] = static_cast<int>(columns_.size());
      columns_.push_back(c);
    }
    const std::vector<double> ones(rows.size(), 1.0);
    const std::vector<double> lower(pool_columns.size(), 0.0), upper(pool_columns.size(), 1.0);
    lp_.addColumns(static_cast<int>(pool_columns.size()), lower.data(), upper.data(), objective.data(), start.data(),
                   rows.data(), ones.data());
    return true;
  }

  const ColumnPool* pool_;
  int tasks_ = 0;  // the pool's own tasks: rows before the agents
  ClpSimplex lp_;
  std::vector<int> in_;       // pool column -> model column, -1 outside
  std::vector<int> columns_;  // model column -> pool column
  long pivots_ = 0;
  StopToken stop_;
};

/// The Lagrangian bound of `pool` at the master's prices, which it stores in `prices`.
double bound_of(const Master& master, const ColumnPool& pool, std::vector<double>& prices) {
  prices = master.prices();
  std::vector<int> pick(pool.by_agent.size(), -1);
  return lagrangian_value(pool, pool.by_agent, prices, pick);
}

/// Fixes columns at 1 until the model's LP is integral; returns the columns at 1 (a packing).
/// Every column above 0.5 is fixed at once (two such columns never conflict: their shared
/// row would exceed 1), else the fractional one of largest x.
std::vector<int> dive(ClpSimplex lp, const std::vector<int>& pool_of, const ColumnPool& pool, StopToken stop) {
  const int columns = lp.numberColumns();
  for (int step = 0; step <= pool.agents; ++step) {
    const double* x = lp.primalColumnSolution();
    int pick = -1;
    bool fixed = false;
    for (int k = 0; k < columns; ++k) {
      if (lp.getColLower()[k] >= 1.0) continue;
      if (x[k] > 0.5) {
        lp.setColumnLower(k, 1.0);
        fixed = fixed || x[k] < 1.0 - kIntegral;
      } else if (x[k] > kIntegral && (pick < 0 || x[k] > x[pick])) {
        pick = k;
      }
    }
    if (pick < 0 && !fixed) break;
    if (!fixed) lp.setColumnLower(pick, 1.0);
    lp.dual();
    stop.throw_if_requested();
    if (!lp.isProvenOptimal()) break;
  }
  // Whatever the last solve left, keep only what packs: the columns at (nearly) 1.
  const double* x = lp.primalColumnSolution();
  std::vector<int> high;
  std::vector<double> key(pool.value.size(), 0.0);
  for (int k = 0; k < columns; ++k) {
    const auto c = static_cast<std::size_t>(pool_of[static_cast<std::size_t>(k)]);
    key[c] = x[k];
    if (x[k] > 0.5) high.push_back(static_cast<int>(c));
  }
  std::sort(high.begin(), high.end());
  return pack_greedily(pool, high, key);
}

}  // namespace

std::vector<int> round_lp(const ColumnPool& pool, const std::vector<double>& x, const std::vector<double>& prices) {
  const std::vector<double> reduced = reduced_values(pool, prices);
  double spread = 1.0;
  for (double r : reduced) spread = std::max(spread, 4.0 * std::abs(r));
  std::vector<double> key(reduced.size());
  for (std::size_t c = 0; c < key.size(); ++c) key[c] = x[c] * spread + reduced[c];
  std::vector<int> all(pool.value.size());
  std::iota(all.begin(), all.end(), 0);
  return pack_greedily(pool, std::move(all), key);
}

LpSolution solve_lp_relaxation(const ColumnPool& pool, const LpDef& def, StopToken stop) {
  LpSolution out;
  if (pool.value.empty()) return out;
  try {
    Master master(pool, def.iterations, stop, def.deadline);
    if (!master.solve()) return out;
    out.pool = pool;
    out.bound = bound_of(master, out.pool, out.prices);
    out.x = master.x();
    std::vector<std::vector<int>> cuts;
    bool settled = true;  // the model's last solve was optimal with the cuts in out.pool
    const long root_pivots = master.pivots();
    for (int pass = 0; pass < def.cut_passes && master.pivots() - root_pivots < def.cut_pivots; ++pass) {
      const std::vector<std::vector<int>> found =
          violated_cliques(out.pool, out.x, master.reduced_costs(), def.cliques);
      if (found.empty()) break;
      const double before = master.lp().objectiveValue();
      cuts.insert(cuts.end(), found.begin(), found.end());
      master.add_rows(found);
      out.pool = with_rows(pool, cuts);
      master.set_rows(out.pool);
      if (!master.solve()) {
        settled = false;
        break;
      }
      out.cuts = static_cast<int>(cuts.size());
      out.bound = bound_of(master, out.pool, out.prices);
      out.x = master.x();
      if (std::abs(before - master.lp().objectiveValue()) <= kCutProgress * std::abs(before)) break;
    }
    if (!settled) {
      // The cuts of the failed pass are in out.pool but not priced: fall back to the last
      // priced pool (its prices and x were computed over it).
      cuts.resize(static_cast<std::size_t>(out.cuts));
      out.pool = with_rows(pool, cuts);
    } else if (def.dive) {
      out.dive = dive(master.lp(), master.columns(), out.pool, stop);
    }
    out.solved = true;
  } catch (const CoinError&) {
    return LpSolution{};
  }
  return out;
}

}  // namespace mrta::allocation
