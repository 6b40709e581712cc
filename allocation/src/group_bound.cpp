// The group-decomposition bound (group_bound.hpp). The master LP has one row per pool row
// (tasks and cuts, <= 1) and one per group (<= 1: a group takes one of its packings); a
// column is a packing of one group, with a 1 in the rows its columns hold and in its group's
// row. Clp minimises, so the objective is the negated value and the prices are the negated
// duals, clipped at 0 (any prices >= 0 give a valid bound; the master only proposes them).
#include "group_bound.hpp"

#include "group_search.hpp"

#include <ClpSimplex.hpp>
#include <CoinError.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <tuple>

namespace mrta::allocation {

namespace {

constexpr double kInLp = 1e-6;     // x above this: the column is in the LP's solution
constexpr double kAttract = 1e-9;  // a group packing joins when its reduced value is above this

/// The master LP over group packings.
class GroupMaster {
 public:
  GroupMaster(const ColumnPool& pool, int groups) : pool_(pool), seen_(static_cast<std::size_t>(groups)) {
    lp_.setLogLevel(0);
    lp_.scaling(0);
    lp_.resize(pool.tasks + groups, 0);
    for (int r = 0; r < pool.tasks + groups; ++r) lp_.setRowBounds(r, -COIN_DBL_MAX, 1.0);
  }

  /// Adds the packing (pool columns) of group g unless it is empty or already in.
  bool add(int g, std::vector<int> packing) {
    if (packing.empty()) return false;
    std::sort(packing.begin(), packing.end());
    if (!seen_[static_cast<std::size_t>(g)].insert(packing).second) return false;
    std::vector<int> rows;
    double value = 0.0;
    for (int c : packing) {
      const auto held = pool_.tasks_of(c);
      rows.insert(rows.end(), held.begin(), held.end());
      value += pool_.value[static_cast<std::size_t>(c)];
    }
    rows.push_back(pool_.tasks + g);
    columns_.emplace_back(g, std::move(packing));
    const std::vector<double> ones(rows.size(), 1.0);
    const CoinBigIndex start[2] = {0, static_cast<CoinBigIndex>(rows.size())};
    // No upper bound of 1: the group row implies it, and a bound at 1 would take a dual of
    // its own that the row prices leave out.
    const double lower = 0.0, upper = COIN_DBL_MAX, objective = -value;
    lp_.addColumns(1, &lower, &upper, &objective, start, rows.data(), ones.data());
    return true;
  }

  bool solve() {
    lp_.primal();
    return lp_.isProvenOptimal();
  }
  /// Prices of the pool's rows (>= 0).
  std::vector<double> prices() const {
    const double* dual = lp_.getRowPrice();
    std::vector<double> p(static_cast<std::size_t>(pool_.tasks));
    for (int r = 0; r < pool_.tasks; ++r) p[static_cast<std::size_t>(r)] = std::max(0.0, -dual[r]);
    return p;
  }
  /// Price of group g's row (>= 0).
  double group_price(int g) const { return std::max(0.0, -lp_.getRowPrice()[pool_.tasks + g]); }
  /// Per group, the packing of its master column of largest x (ties: the first added;
  /// empty when none is above 0.5): with an integral master, its solution.
  std::vector<std::vector<int>> rounded(int groups) const {
    std::vector<std::vector<int>> out(static_cast<std::size_t>(groups));
    std::vector<double> top(static_cast<std::size_t>(groups), 0.5);
    const double* x = lp_.primalColumnSolution();
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      const auto g = static_cast<std::size_t>(columns_[k].first);
      if (x[k] > top[g]) {
        top[g] = x[k];
        out[g] = columns_[k].second;
      }
    }
    return out;
  }

 private:
  const ColumnPool& pool_;
  ClpSimplex lp_;
  std::vector<std::set<std::vector<int>>> seen_;
  std::vector<std::pair<int, std::vector<int>>> columns_;  // master column -> (group, packing)
};

}  // namespace

std::vector<std::vector<int>> conflict_groups(const ColumnPool& pool, const std::vector<double>& x, int max_group) {
  const auto agents = static_cast<std::size_t>(pool.agents);
  std::vector<std::vector<int>> in_lp(agents);
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (x[c] > kInLp) in_lp[static_cast<std::size_t>(pool.agent[c])].push_back(static_cast<int>(c));
  }
  std::vector<std::tuple<double, int, int>> pairs;  // (-weight, a, b)
  for (std::size_t a = 0; a < agents; ++a) {
    for (std::size_t b = a + 1; b < agents; ++b) {
      double weight = 0.0;
      for (int i : in_lp[a]) {
        for (int j : in_lp[b]) {
          if (pool.overlap(i, j)) weight += std::min(x[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(j)]);
        }
      }
      if (weight > 0.0) pairs.emplace_back(-weight, static_cast<int>(a), static_cast<int>(b));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> root(agents), size(agents, 1);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int a) {
    while (root[static_cast<std::size_t>(a)] != a) a = root[static_cast<std::size_t>(a)];
    return a;
  };
  for (const auto& [weight, a, b] : pairs) {
    const int ra = find(a), rb = find(b);
    if (ra == rb || size[static_cast<std::size_t>(ra)] + size[static_cast<std::size_t>(rb)] > max_group) continue;
    const int keep = std::min(ra, rb), gone = std::max(ra, rb);
    root[static_cast<std::size_t>(gone)] = keep;
    size[static_cast<std::size_t>(keep)] += size[static_cast<std::size_t>(gone)];
  }
  std::vector<std::vector<int>> out;
  std::vector<int> slot(agents, -1);
  for (std::size_t a = 0; a < agents; ++a) {
    const auto r = static_cast<std::size_t>(find(static_cast<int>(a)));
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot[r])].push_back(static_cast<int>(a));
  }
  return out;
}

GroupBound group_bound(const ColumnPool& pool, const std::vector<double>& x, const std::vector<double>& start,
                       const std::vector<int>& incumbent, const GroupBoundDef& def, std::int64_t budget,
                       const std::function<bool()>& out_of_time) {
  GroupBound out;
  out.bound = std::numeric_limits<double>::infinity();
  out.packing = incumbent;
  const std::vector<std::vector<int>> groups = conflict_groups(pool, x, std::max(def.max_group, 1));
  const int count = static_cast<int>(groups.size());
  std::vector<int> group_of(static_cast<std::size_t>(pool.agents));
  for (int g = 0; g < count; ++g) {
    for (int a : groups[static_cast<std::size_t>(g)]) group_of[static_cast<std::size_t>(a)] = g;
  }
  // Each group's packing so far: the incumbent's columns of its agents.
  std::vector<std::vector<int>> held(static_cast<std::size_t>(count));
  for (int c : incumbent)
    held[static_cast<std::size_t>(group_of[static_cast<std::size_t>(pool.agent[static_cast<std::size_t>(c)])])]
        .push_back(c);
  double best = 0.0;
  for (int c : incumbent) best += pool.value[static_cast<std::size_t>(c)];
  // The bound is within the tolerance of the best packing (relative to the bound).
  auto close_enough = [&] { return within_gap(out.bound, best, def.gap); };
  auto offer = [&](const std::vector<std::vector<int>>& per_group) {
    std::vector<int> joined;
    for (const auto& packing : per_group) joined.insert(joined.end(), packing.begin(), packing.end());
    std::vector<int> owner(static_cast<std::size_t>(pool.tasks), 0);
    bool disjoint = true;
    double value = 0.0;
    for (int c : joined) {
      value += pool.value[static_cast<std::size_t>(c)];
      for (int t : pool.tasks_of(c)) disjoint = disjoint && owner[static_cast<std::size_t>(t)]++ == 0;
    }
    if (!disjoint || value <= best) return;
    best = value;
    std::sort(joined.begin(), joined.end());
    out.packing = joined;
  };
  try {
    GroupMaster master(pool, count);
    for (std::size_t c = 0; c < x.size(); ++c) {
      if (x[c] > kInLp) master.add(group_of[static_cast<std::size_t>(pool.agent[c])], {static_cast<int>(c)});
    }
    for (int g = 0; g < count; ++g) master.add(g, held[static_cast<std::size_t>(g)]);
    std::vector<double> r(pool.value.size());
    std::vector<std::vector<std::vector<int>>> better(static_cast<std::size_t>(count));
    // U at prices p, with each group's search given at most `cap` nodes; the groups' best
    // packings end up in `held`, the packings their searches improved on the way in `better`.
    auto evaluate = [&](const std::vector<double>& p, std::int64_t cap, bool& exact) {
      for (std::size_t c = 0; c < r.size(); ++c) {
        r[c] = pool.value[c];
        for (int t : pool.tasks_of(static_cast<int>(c))) r[c] -= p[static_cast<std::size_t>(t)];
      }
      double bound = std::accumulate(p.begin(), p.end(), 0.0);
      exact = true;
      for (int g = 0; g < count; ++g) {
        const auto k = static_cast<std::size_t>(g);
        GroupSearchResult found = search_group(
            pool, groups[k], r, held[k], std::min(cap, std::max<std::int64_t>(budget - out.work, 0)), out_of_time);
        out.work += found.nodes;
        bound += found.upper;
        exact = exact && found.complete;
        held[k] = std::move(found.packing);
        better[k] = std::move(found.better);
      }
      return bound;
    };
    // Adds the packings of the last evaluation that the master's prices `dual` find attractive.
    auto add_attractive = [&](const std::vector<double>& dual) {
      bool added = false;
      auto consider = [&](int g, const std::vector<int>& packing) {
        double value = 0.0;
        for (int c : packing) {
          value += pool.value[static_cast<std::size_t>(c)];
          for (int t : pool.tasks_of(c)) value -= dual[static_cast<std::size_t>(t)];
        }
        if (value > master.group_price(g) + kAttract) added = master.add(g, packing) || added;
      };
      for (int g = 0; g < count; ++g) {
        consider(g, held[static_cast<std::size_t>(g)]);
        for (const auto& packing : better[static_cast<std::size_t>(g)]) consider(g, packing);
      }
      return added;
    };
    std::vector<double> centre;  // the prices of the lowest U so far
    if (start.size() == static_cast<std::size_t>(pool.tasks)) {
      centre = start;
      for (double& p : centre) p = std::max(p, 0.0);  // U needs prices >= 0
      bool exact = true;
      out.bound = evaluate(centre, budget, exact);
      for (int g = 0; g < count; ++g) master.add(g, held[static_cast<std::size_t>(g)]);
      offer(held);
    }
    bool heuristic = def.heuristic_cap > 0;
    bool smooth = !centre.empty();
    for (int it = 0; it < def.iterations && out.work < budget && !close_enough() && !out_of_time(); ++it) {
      if (!master.solve()) break;
      ++out.iterations;
      const std::vector<double> dual = master.prices();
      std::vector<double> p = dual;
      if (smooth) {
        for (std::size_t t = 0; t < p.size(); ++t) p[t] = def.smoothing * centre[t] + (1.0 - def.smoothing) * dual[t];
      }
      bool exact = true;
      const double bound = evaluate(p, heuristic ? def.heuristic_cap : budget, exact);
      if (bound < out.bound) {
        out.bound = bound;
        centre = p;
      }
      // Packings: the master's solution rounded, and the groups' best packings at these
      // prices together, each when no row between groups is taken twice.
      offer(master.rounded(count));
      offer(held);
      if (add_attractive(dual)) {
        smooth = !centre.empty();
      } else if (heuristic && !exact) {
        heuristic = false;  // the short searches found nothing more: search in full from now on
      } else if (smooth) {
        smooth = false;  // the smoothed prices priced nothing in: try the master's own
      } else {
        out.converged = exact;
        break;
      }
    }
  } catch (const CoinError&) {
    // The bound so far (or none) stands: every value of it was computed in full.
  }
  return out;
}

}  // namespace mrta::allocation
