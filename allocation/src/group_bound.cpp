// The group-decomposition bound (group_bound.hpp). The master LP has one row per pool row
// (tasks and cuts, <= 1) and one per group (<= 1: a group takes one of its packings); a
// column is a packing of one group, with a 1 in the rows its columns hold and in its group's
// row. Clp minimises, so the objective is the negated value and the prices are the negated
// duals, clipped at 0 (any prices >= 0 give a valid bound; the master only proposes them).
#include "group_bound.hpp"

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
constexpr double kWorth = 0.0;     // columns priced above this take part in a group search

/// The best packing of one group at reduced values `r`, by depth-first search.
class GroupSearch {
 public:
  struct Result {
    double best = 0.0;         ///< value at r of the best packing found
    std::vector<int> packing;  ///< its pool columns
    double upper = 0.0;        ///< a bound on the group's best packing at r
    std::int64_t nodes = 0;
    bool complete = false;
  };

  GroupSearch(const ColumnPool& pool, const std::vector<int>& agents, const std::vector<double>& r)
      : pool_(pool), r_(r), used_(static_cast<std::size_t>(pool.words), 0) {
    for (int a : agents) {
      std::vector<int> list;
      for (int c : pool.by_agent[static_cast<std::size_t>(a)]) {
        if (r[static_cast<std::size_t>(c)] > kWorth) list.push_back(c);
      }
      std::stable_sort(list.begin(), list.end(),
                       [&](int x, int y) { return r[static_cast<std::size_t>(x)] > r[static_cast<std::size_t>(y)]; });
      if (!list.empty()) lists_.push_back(std::move(list));
    }
    // Agents with the most to gain first (ties: the order given).
    std::stable_sort(lists_.begin(), lists_.end(), [&](const auto& x, const auto& y) {
      return r[static_cast<std::size_t>(x.front())] > r[static_cast<std::size_t>(y.front())];
    });
  }

  /// Searches with at most `cap` nodes, starting from the packing `start` (its columns worth
  /// more than 0 at r) as the one to beat; `out_of_time()` is checked every 1024 nodes.
  Result run(const std::vector<int>& start, std::int64_t cap, const std::function<bool()>& out_of_time) {
    out_of_time_ = &out_of_time;
    Result out;
    for (const auto& list : lists_) out.upper += r_[static_cast<std::size_t>(list.front())];
    for (int c : start) {
      if (r_[static_cast<std::size_t>(c)] > kWorth) {
        best_ += r_[static_cast<std::size_t>(c)];
        best_packing_.push_back(c);
      }
    }
    cap_ = cap;
    dfs(0, 0.0);
    out.best = best_;
    out.packing = best_packing_;
    out.nodes = nodes_;
    out.complete = !stopped_;
    if (out.complete) out.upper = best_;
    return out;
  }

 private:
  bool fits(int c) const {
    const std::uint64_t* mask = pool_.mask(c);
    for (std::size_t w = 0; w < used_.size(); ++w) {
      if (mask[w] & used_[w]) return false;
    }
    return true;
  }
  void flip(int c) {
    const std::uint64_t* mask = pool_.mask(c);
    for (std::size_t w = 0; w < used_.size(); ++w) used_[w] ^= mask[w];
  }
  double best_fitting(std::size_t k) const {
    for (int c : lists_[k]) {
      if (fits(c)) return r_[static_cast<std::size_t>(c)];
    }
    return 0.0;
  }

  void dfs(std::size_t level, double gained) {
    if (stopped_) return;
    if (++nodes_ > cap_ || ((nodes_ & 1023) == 0 && (*out_of_time_)())) {
      stopped_ = true;
      return;
    }
    if (level == lists_.size()) {
      if (gained > best_) {
        best_ = gained;
        best_packing_ = stack_;
      }
      return;
    }
    double rest = 0.0;  // the agents after this one, each at its best fitting column
    for (std::size_t k = level + 1; k < lists_.size(); ++k) rest += best_fitting(k);
    for (int c : lists_[level]) {
      const double v = r_[static_cast<std::size_t>(c)];
      if (gained + v + rest <= best_) break;  // the list is sorted: no later column does better
      if (!fits(c)) continue;
      flip(c);
      stack_.push_back(c);
      dfs(level + 1, gained + v);
      stack_.pop_back();
      flip(c);
      if (stopped_) return;
    }
    if (gained + rest > best_) dfs(level + 1, gained);
  }

  const ColumnPool& pool_;
  const std::vector<double>& r_;
  std::vector<std::vector<int>> lists_;  // per agent with a column worth more than 0
  std::vector<std::uint64_t> used_;
  std::vector<int> stack_;
  double best_ = 0.0;
  std::vector<int> best_packing_;
  std::int64_t nodes_ = 0;
  std::int64_t cap_ = 0;
  bool stopped_ = false;
  const std::function<bool()>* out_of_time_ = nullptr;
};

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

GroupBound group_bound(const ColumnPool& pool, const std::vector<double>& x, const std::vector<int>& incumbent,
                       const GroupBoundDef& def, std::int64_t budget, const std::function<bool()>& out_of_time) {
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
    for (int it = 0; it < def.iterations && out.work < budget && !out_of_time(); ++it) {
      if (!master.solve()) break;
      ++out.iterations;
      const std::vector<double> p = master.prices();
      for (std::size_t c = 0; c < r.size(); ++c) {
        r[c] = pool.value[c];
        for (int t : pool.tasks_of(static_cast<int>(c))) r[c] -= p[static_cast<std::size_t>(t)];
      }
      double bound = std::accumulate(p.begin(), p.end(), 0.0);
      bool exact = true, added = false;
      for (int g = 0; g < count; ++g) {
        GroupSearch search(pool, groups[static_cast<std::size_t>(g)], r);
        const GroupSearch::Result found =
            search.run(held[static_cast<std::size_t>(g)], std::max<std::int64_t>(budget - out.work, 0), out_of_time);
        out.work += found.nodes;
        bound += found.upper;
        exact = exact && found.complete;
        held[static_cast<std::size_t>(g)] = found.packing;
        if (found.best > master.group_price(g) + kAttract) added = master.add(g, found.packing) || added;
      }
      out.bound = std::min(out.bound, bound);
      // Packings: the master's solution rounded, and the groups' best packings at these
      // prices together, each when no row between groups is taken twice.
      offer(master.rounded(count));
      offer(held);
      if (!added) {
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
