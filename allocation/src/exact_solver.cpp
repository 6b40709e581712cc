// Exact winner determination (paper, eq. 1 with R_tot, "Centralized Optimization").
//
// Depth-first branch and bound over agents: each agent in turn takes one of its columns
// that fits the tasks used so far, or none; the tree is never deeper than the agent count.
// The bound at a node is the Lagrangian bound of lagrangian.hpp on what is left:
//   value so far + sum of p_t over free tasks + sum over remaining agents of
//   max(0, best reduced value v_j - p(B_j) among its columns that fit),
// valid for any prices p >= 0. With p = 0 it is "each remaining agent's best fitting bid",
// enough for a handful of agents. That bound counts every remaining agent in full even when
// they all want the same tasks (8 agents with clustered starts: minutes, docs/toolchain.md), so
// past a small node budget the search restarts with prices from subgradient descent (close
// to the LP duals) at the root, re-prices the subtrees of the first levels, and remembers
// bounds of finished subtrees by (level, used tasks) in a MemoTable.
//
// Anytime: the search stops after `SolverDef::budget` nodes and returns its incumbent with
// the best bound it can prove: the root's Lagrangian bound, or, when lower, the largest bound
// of the work still open (each expanding level's untried children and the node being
// entered). Columns that no optimum needs are dropped first (column_reduction.hpp).
// Rounds of more than 8 agents still far from proved after the root share the budget with
// cluster moves (cluster_search.hpp) and, with what is left, a bound exact within groups of
// agents (group_bound.hpp).
#include "exact_solver.hpp"

#include "cluster_search.hpp"
#include "column_reduction.hpp"
#include "group_bound.hpp"
#include "lagrangian.hpp"
#include "local_search.hpp"
#include "lp_branch.hpp"
#include "lp_relaxation.hpp"
#include "memo_table.hpp"
#include "set_packing.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace mrta::allocation {

namespace {

constexpr double kTolerance = 1e-9;           // a solution must beat the incumbent by this much
constexpr std::int64_t kPlainBudget = 1000;   // nodes searched with p = 0 before pricing
constexpr std::size_t kRepriceDepth = 2;      // subtrees at levels 1..2 get their own prices
constexpr std::size_t kRepriceMinAgents = 3;  // ... while at least this many agents remain
constexpr DescentDef kRootDescent{300, 5};
constexpr DescentDef kLpDescent{30, 3};  // heuristics around the LP prices
constexpr LpDef kRootLp{100000, 10, 1500, CliqueDef{0.02, 100, 300}, true, std::nullopt};  // see lp_relaxation.hpp
constexpr int kImprovePasses = 20;      // local search sweeps over the agents
constexpr int kImproveCandidates = 30;  // columns tried per agent and sweep
constexpr DescentDef kNodeDescent{30, 3};
constexpr ClusterDef kClusters{8, 1000};  // cluster moves (cluster_search.hpp), on rounds of more agents
constexpr double kClusterGap = 0.005;     // ... when the root's relative gap is above this
// How such rounds share the budget past the plain search: the priced search, the moves, and
// what is left for the group bound (group_bound.hpp), when the round has few enough agents
// for it (docs/performance.md); without it the moves take all but the priced search's share.
constexpr double kPricedShare = 0.05;
constexpr double kClusterShare = 0.25;
constexpr int kGroupMaxAgents = 32;
constexpr GroupBoundDef kGroups{8, 200, 1000, 0.5};
constexpr std::int64_t kGroupMinBudget = 10000;  // the group bound runs when at least this much budget is left
// Rounds of many agents with few columns each (a combinatorial auction's bidders) go from the
// root to an LP-based branch and bound (lp_branch.hpp) instead: the search over agents is as
// deep as the agents are many, and there the LP is close to integral (docs/performance.md).
constexpr int kLpBranchColumnsPerAgent = 64;  // columns per agent at most, on average
constexpr LpBranchDef kLpBranch{100000, 20, 0.0, std::nullopt};

/// Task prices of one subtree and what follows from them.
struct Pricing {
  std::vector<double> prices;        // per task; 0 on tasks used above the subtree
  std::vector<double> reduced;       // per pool column: v_j - p(B_j)
  std::vector<double> column_price;  // per pool column: p(B_j)
  AgentLists lists;                  // per agent: usable columns, reduced value decreasing
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// When a solve must end besides its node budget: a stop request or a wall-clock deadline.
struct Deadline {
  StopToken stop;
  std::optional<std::chrono::steady_clock::time_point> at;  // none: no wall-clock cap
  /// Throws on a stop request; true once the deadline has passed.
  bool passed() const {
    stop.throw_if_requested();
    return at && std::chrono::steady_clock::now() >= *at;
  }
  /// This deadline brought forward to `part` of the time it leaves from now (no cap: none).
  Deadline share(double part) const {
    Deadline out = *this;
    if (!at) return out;
    const auto now = std::chrono::steady_clock::now();
    if (now < *at) out.at = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>((*at - now) * part);
    return out;
  }
  /// Milliseconds left, at least a microsecond (for a sub-solve's own cap; 0: no cap).
  double left_ms() const {
    if (!at) return 0.0;
    return std::max(1e-3, std::chrono::duration<double, std::milli>(*at - std::chrono::steady_clock::now()).count());
  }
};

/// Bounds of the work an expanding level has not finished: its child being searched and
/// the children (and the "none" branch) it has not tried yet.
struct OpenLevel {
  double current = kInf;
  double rest = kInf;
};

/// Branch and bound over a column pool; the incumbent survives restarts.
class Search {
 public:
  Search(const ColumnPool& pool, Deadline deadline)
      : pool_(pool),
        used_(static_cast<std::size_t>(pool.words), 0),
        pricing_(1),
        memo_(pool.words),
        deadline_(deadline),
        // A node's bound visits every agent left: with many agents (an auction's thousands of
        // bidders) the deadline and stop requests are polled more often, so that they end the
        // search as promptly as on a robot round.
        poll_mask_(static_cast<std::int64_t>(
                       std::bit_floor(std::max(1u, 1024u / static_cast<unsigned>(std::max(1, pool.agents))))) -
                   1) {}

  /// Root prices: every column listed by reduced value; agents ordered by their best one.
  void set_root_prices(std::vector<double> prices);
  /// When the search must end besides its node cap, from now on.
  void set_deadline(Deadline deadline) { deadline_ = deadline; }
  /// Re-prices the subtrees of the first levels from now on.
  void enable_repricing() { reprice_ = true; }
  /// Searches until done (true) or until `node_cap` nodes were spent in total (false).
  bool run(std::int64_t node_cap);
  /// Keeps a packing (pool columns) if it beats the incumbent.
  void offer(const std::vector<int>& columns);
  /// Takes over another search's incumbent and node count (the same columns, in the same
  /// order, over a pool with more rows).
  void continue_from(const Search& other) {
    best_ = other.best_;
    best_choice_ = other.best_choice_;
    nodes_ = other.nodes_;
  }

  double best() const { return best_; }
  const std::vector<int>& best_choice() const { return best_choice_; }
  std::int64_t nodes() const { return nodes_; }
  /// After a run that did not finish: a bound on every packing it had not yet ruled out.
  double open_bound() const { return open_bound_; }

 private:
  void dfs(std::size_t level, double gained);
  void expand(std::size_t level, double gained);
  bool reprice(std::size_t level, double gained);
  void fill_pricing(Pricing& out, std::vector<double> prices, AgentLists lists) const;
  double best_reduced(int agent) const;
  bool fits(int c) const;
  void take(int c);
  void drop(int c);

  const ColumnPool& pool_;
  std::vector<std::uint64_t> used_;
  std::vector<Pricing> pricing_;  // slot 0: root; slot L: the subtree at level L on the path
  std::size_t ctx_ = 0;           // slot of the prices in force
  std::vector<int> order_;        // agents in branching order
  double free_price_ = 0.0;       // sum of the prices in force over free tasks
  bool reprice_ = false;
  std::vector<int> stack_;
  double best_ = 0.0;
  std::vector<int> best_choice_;
  MemoTable memo_;
  std::int64_t nodes_ = 0;
  Deadline deadline_;
  std::int64_t poll_mask_ = 1023;  // the deadline is polled when (nodes_ & poll_mask_) == 0
  std::int64_t node_cap_ = 0;
  bool stopped_ = false;
  std::vector<OpenLevel> open_;  // one per expand() on the current path
  double open_bound_ = kInf;

  void stop_here();
};

/// Records what is still open when the search stops at entering a node: the rest of every
/// level on the path, and the node itself (its parent's current child).
void Search::stop_here() {
  stopped_ = true;
  open_bound_ = open_.empty() ? kInf : open_.back().current;
  for (const OpenLevel& level : open_) open_bound_ = std::max(open_bound_, level.rest);
}

void Search::fill_pricing(Pricing& out, std::vector<double> prices, AgentLists lists) const {
  out.prices = std::move(prices);
  out.reduced.assign(pool_.value.size(), 0.0);
  out.column_price.assign(pool_.value.size(), 0.0);
  for (auto& list : lists) {
    for (int c : list) {
      const auto j = static_cast<std::size_t>(c);
      for (int t : pool_.tasks_of(c)) out.column_price[j] += out.prices[static_cast<std::size_t>(t)];
      out.reduced[j] = pool_.value[j] - out.column_price[j];
    }
    // Ties keep the lowest column index first, so that equal answers resolve the same way.
    std::sort(list.begin(), list.end(), [&](int a, int b) {
      const double ra = out.reduced[static_cast<std::size_t>(a)];
      const double rb = out.reduced[static_cast<std::size_t>(b)];
      return ra != rb ? ra > rb : a < b;
    });
  }
  out.lists = std::move(lists);
}

void Search::set_root_prices(std::vector<double> prices) {
  pricing_.resize(std::min<std::size_t>(kRepriceDepth, static_cast<std::size_t>(pool_.agents)) + 1);
  fill_pricing(pricing_[0], std::move(prices), pool_.by_agent);
  const Pricing& root = pricing_[0];
  order_.clear();
  for (int a = 0; a < pool_.agents; ++a) {
    if (!root.lists[static_cast<std::size_t>(a)].empty()) order_.push_back(a);
  }
  auto best_of = [&](int a) { return root.reduced[static_cast<std::size_t>(root.lists[a].front())]; };
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return best_of(a) > best_of(b); });
}

bool Search::run(std::int64_t node_cap) {
  node_cap_ = node_cap;
  stopped_ = false;
  open_.clear();
  open_bound_ = kInf;
  ctx_ = 0;
  free_price_ = std::accumulate(pricing_[0].prices.begin(), pricing_[0].prices.end(), 0.0);
  dfs(0, 0.0);
  return !stopped_;
}

void Search::offer(const std::vector<int>& columns) {
  double value = 0.0;
  for (int c : columns) value += pool_.value[static_cast<std::size_t>(c)];
  if (value <= best_ + kTolerance) return;
  best_ = value;
  best_choice_ = columns;
}

bool Search::fits(int c) const { return pool_.clear_of(c, used_); }

void Search::take(int c) {
  const std::uint64_t* mask = pool_.mask(c);
  for (std::size_t w = 0; w < used_.size(); ++w) used_[w] |= mask[w];
  free_price_ -= pricing_[ctx_].column_price[static_cast<std::size_t>(c)];
}

void Search::drop(int c) {
  const std::uint64_t* mask = pool_.mask(c);
  for (std::size_t w = 0; w < used_.size(); ++w) used_[w] &= ~mask[w];
}

double Search::best_reduced(int agent) const {
  const Pricing& cur = pricing_[ctx_];
  for (int c : cur.lists[static_cast<std::size_t>(agent)]) {
    const double r = cur.reduced[static_cast<std::size_t>(c)];
    if (r <= 0.0) return 0.0;
    if (fits(c)) return r;
  }
  return 0.0;
}

void Search::dfs(std::size_t level, double gained) {
  if (stopped_) return;
  if (++nodes_ > node_cap_ || ((nodes_ & poll_mask_) == 0 && deadline_.passed())) {
    stop_here();
    return;
  }
  if (level == order_.size()) {
    if (gained > best_ + kTolerance) {
      best_ = gained;
      best_choice_ = stack_;
    }
    return;
  }
  const bool memo = level > 0 && level + 1 < order_.size();
  if (memo && gained + memo_.find(level, used_) <= best_ + kTolerance) return;
  if (reprice_ && level >= 1 && level <= kRepriceDepth && order_.size() - level >= kRepriceMinAgents) {
    const std::size_t saved_ctx = ctx_;
    const double saved_price = free_price_;
    if (reprice(level, gained)) expand(level, gained);
    ctx_ = saved_ctx;
    free_price_ = saved_price;
  } else {
    expand(level, gained);
  }
  // A finished subtree found nothing above best_: its completions are worth <= best_ - gained.
  if (memo && !stopped_) memo_.store(level, used_, best_ - gained);
}

/// Prices for the subtree at `level` by a short descent from the prices in force; false when
/// its bound already shows the subtree cannot beat the incumbent.
bool Search::reprice(std::size_t level, double gained) {
  const Pricing& parent = pricing_[ctx_];
  AgentLists lists(static_cast<std::size_t>(pool_.agents));
  for (std::size_t k = level; k < order_.size(); ++k) {
    const auto a = static_cast<std::size_t>(order_[k]);
    for (int c : parent.lists[a]) {
      if (fits(c)) lists[a].push_back(c);
    }
  }
  std::vector<double> p = parent.prices;
  for (std::size_t t = 0; t < p.size(); ++t) {
    if (used_[t / 64] & (std::uint64_t{1} << (t % 64))) p[t] = 0.0;
  }
  Descent d = descend(
      pool_, lists, std::move(p), kNodeDescent, [&] { return best_ - gained; }, nullptr);
  if (gained + d.bound <= best_ + kTolerance) return false;
  fill_pricing(pricing_[level], std::move(d.prices), std::move(lists));
  ctx_ = level;
  free_price_ = std::accumulate(pricing_[level].prices.begin(), pricing_[level].prices.end(), 0.0);
  return true;
}

void Search::expand(std::size_t level, double gained) {
  const Pricing& cur = pricing_[ctx_];
  double rest = 0.0;  // optimistic reduced value of the agents after this one
  for (std::size_t k = level + 1; k < order_.size(); ++k) rest += best_reduced(order_[k]);
  const double base = gained + free_price_ + rest;  // bound of taking none here
  if (base + best_reduced(order_[level]) <= best_ + kTolerance) return;
  // A child's bound is at most base + its reduced value, and the list is sorted by it.
  const std::vector<int>& list = cur.lists[static_cast<std::size_t>(order_[level])];
  open_.push_back(OpenLevel{});
  for (std::size_t k = 0; k < list.size(); ++k) {
    const int c = list[k];
    if (base + cur.reduced[static_cast<std::size_t>(c)] <= best_ + kTolerance) break;
    if (!fits(c)) continue;
    const double next = k + 1 < list.size() ? cur.reduced[static_cast<std::size_t>(list[k + 1])] : 0.0;
    open_.back() = OpenLevel{base + cur.reduced[static_cast<std::size_t>(c)], base + std::max(0.0, next)};
    const double saved = free_price_;
    take(c);
    stack_.push_back(c);
    dfs(level + 1, gained + pool_.value[static_cast<std::size_t>(c)]);
    stack_.pop_back();
    drop(c);
    free_price_ = saved;
    if (stopped_) return;
  }
  open_.back() = OpenLevel{base, -kInf};
  if (base > best_ + kTolerance) dfs(level + 1, gained);
  if (!stopped_) open_.pop_back();
}

/// Root prices over `pool`, and their bound: the LP duals when Clp solves the relaxation,
/// else a long descent. Incumbents are offered on the way: the LP solution rounded (columns
/// by decreasing x, then by reduced value), the LP dive's packing, and the descent's picks
/// packed by value and (every tenth iteration) all columns packed by reduced value.
Descent root_prices(const ColumnPool& pool, const LpSolution& lp, Search& search) {
  std::vector<int> all(pool.value.size());
  std::iota(all.begin(), all.end(), 0);
  auto heuristics = [&](const std::vector<double>& p, const std::vector<int>& pick, int it) {
    std::vector<int> picked;
    for (int c : pick) {
      if (c >= 0) picked.push_back(c);
    }
    search.offer(pack_greedily(pool, picked, pool.value));
    if (it % 10 != 0) return;
    search.offer(pack_greedily(pool, all, reduced_values(pool, p)));
  };
  if (lp.solved) {
    search.offer(round_lp(pool, lp.x, lp.prices));
    search.offer(lp.dive);
    Descent d = descend(
        pool, pool.by_agent, lp.prices, kLpDescent, [&] { return search.best(); }, heuristics);
    if (lp.bound < d.bound) d = Descent{lp.prices, lp.bound};
    search.offer(improve_packing(pool, search.best_choice(), kImprovePasses, kImproveCandidates));
    return d;
  }
  std::vector<double> zero(static_cast<std::size_t>(pool.tasks), 0.0);
  return descend(
      pool, pool.by_agent, zero, kRootDescent, [&] { return search.best(); }, heuristics);
}

}  // namespace

SolveResult ExactSolver::solve(const WdpProblem& problem) {
  check_problem(problem);
  if (const double scale = unit_scale(problem); scale != 1.0)
    return unscaled(problem, solve(scaled_values(problem, scale)), scale);
  const std::vector<int> columns = undominated_columns(problem, positive_columns(problem), kTolerance);
  SolveResult result;
  result.status = SolveStatus::Optimal;
  if (columns.empty()) return result;

  const ColumnPool pool = make_pool(problem, columns);
  Deadline deadline{def_.stop, std::nullopt};
  if (def_.time_limit_ms > 0.0)
    deadline.at = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double, std::milli>(def_.time_limit_ms));
  Search search(pool, deadline);
  std::vector<int> every(columns.size());
  std::iota(every.begin(), every.end(), 0);
  search.offer(pack_greedily(pool, every, pool.value));
  search.set_root_prices(std::vector<double>(static_cast<std::size_t>(pool.tasks), 0.0));
  const std::int64_t limit = std::max<std::int64_t>(def_.budget, 0);
  bool done = search.run(std::min(limit, kPlainBudget));
  double bound = search.open_bound();
  const Search* last = &search;
  // The gap tolerance: the incumbent is proved within def_.gap of the optimum (relative to
  // the bound), checked between phases and within the bounding ones; never met with gap 0.
  auto close_enough = [&] { return within_gap(bound, last->best(), def_.gap); };
  std::optional<LpSolution> lp;
  std::optional<Search> priced;
  std::int64_t extra_work = 0;  // work units of cluster moves and the group bound
  if (!done && !close_enough()) {
    // The root runs even when no budget is left for a second search: its bound (and its
    // incumbents) are what an exhausted budget reports. Past it the search works on the pool
    // with the LP's cuts as rows: the same columns and packings, tighter bounds.
    LpDef root_lp = kRootLp;
    if (!root_cuts_) root_lp.cut_passes = 0;
    root_lp.deadline = deadline.at;
    lp = solve_lp_relaxation(pool, root_lp, def_.stop);
    const ColumnPool& rows = lp->solved ? lp->pool : pool;
    priced.emplace(rows, deadline);
    priced->continue_from(search);
    last = &*priced;
    Descent root = root_prices(rows, *lp, *priced);
    bound = root.bound;
    const std::int64_t past_plain = std::max<std::int64_t>(limit - kPlainBudget, 0);
    std::optional<LpBranchResult> branched;
    if (lp->solved && past_plain > 0 && pool.agents > kClusters.agents &&
        pool.value.size() <=
            static_cast<std::size_t>(kLpBranchColumnsPerAgent) * static_cast<std::size_t>(pool.agents) &&
        !close_enough()) {
      LpBranchDef branching = kLpBranch;
      branching.gap = def_.gap;
      branching.deadline = deadline.at;
      branched = lp_branch_and_bound(
          rows, priced->best_choice(), branching, past_plain, [&] { return deadline.passed(); }, def_.stop);
      if (!branched->solved) branched.reset();
    }
    if (branched) {
      priced->offer(branched->packing);
      extra_work = branched->work;
      bound = std::min(bound, branched->bound);
      done = branched->proved;
      if (!done) priced->offer(improve_packing(rows, priced->best_choice(), kImprovePasses, kImproveCandidates));
    } else if (!close_enough()) {
      // Rounds of more agents than a cluster, with a gap at the root worth closing, keep part
      // of the budget for cluster moves: past the root, the priced search rarely proves such a
      // round, and its incumbents improve less per node than those of the moves
      // (docs/performance.md).
      const bool moves =
          pool.agents > kClusters.agents && bound > 0.0 && (bound - priced->best()) / bound > kClusterGap;
      const bool groups_run = moves && lp->solved && pool.agents <= kGroupMaxAgents;
      auto share = [&](double part) { return static_cast<std::int64_t>(static_cast<double>(past_plain) * part); };
      const std::int64_t priced_budget = moves ? kPlainBudget + share(kPricedShare) : limit;
      const std::int64_t cluster_budget = !moves ? 0 : share(groups_run ? kClusterShare : 1.0 - kPricedShare);
      // Under a wall-clock cap the phases share the time left after the root as they share the
      // nodes, so that a cap reached first does not leave the later phases nothing.
      if (limit > kPlainBudget) {
        priced->set_root_prices(std::move(root.prices));
        priced->enable_repricing();
        if (moves) priced->set_deadline(deadline.share(kPricedShare));
        done = priced->run(priced_budget);
        priced->set_deadline(deadline);
        bound = std::min(bound, priced->open_bound());
      }
      // Cluster moves with `budget` work units until `end`.
      auto run_moves = [&](std::int64_t budget, const Deadline& end) {
        if (done || budget <= 0 || close_enough() || end.passed()) return;
        const SubSolve sub = [&](const WdpProblem& round, std::int64_t sub_budget) {
          const SolverDef def{.budget = sub_budget, .time_limit_ms = end.left_ms(), .stop = def_.stop};
          return ExactSolver(def, false).solve(round);
        };
        ClusterDef clusters = kClusters;
        if (def_.gap > 0.0) clusters.target = bound * (1.0 - def_.gap);
        const ClusterResult moved =
            improve_by_clusters(pool, priced->best_choice(), clusters, budget, sub, [&] { return end.passed(); });
        priced->offer(moved.packing);
        extra_work += moved.work;
      };
      // The bound exact within groups of agents, with `budget` work units until `end`: past the
      // root, nothing else lowers the bound of such rounds.
      auto run_groups = [&](std::int64_t budget, const Deadline& end) {
        if (done || !groups_run || budget < kGroupMinBudget || close_enough() || end.passed()) return;
        GroupBoundDef grouping = kGroups;
        grouping.gap = def_.gap;
        const GroupBound groups =
            group_bound(rows, lp->x, lp->prices, priced->best_choice(), grouping, budget, [&] { return end.passed(); });
        extra_work += groups.work;
        priced->offer(groups.packing);
        bound = std::min(bound, groups.bound);
      };
      if (def_.gap > 0.0 && groups_run) {
        // With a gap tolerance the group bound goes first, on its share of the budget and of the
        // time: the packing of the root and the priced search is often within the tolerance of
        // the bound it proves, and the moves, which then aim at that bound, cost more per node
        // (docs/performance.md, "The gap tolerance").
        run_groups(limit - priced->nodes() - cluster_budget,
                   deadline.share((1.0 - kPricedShare - kClusterShare) / (1.0 - kPricedShare)));
        run_moves(cluster_budget, deadline);
        if (!done) priced->offer(improve_packing(rows, priced->best_choice(), kImprovePasses, kImproveCandidates));
      } else {
        run_moves(cluster_budget, groups_run ? deadline.share(kClusterShare / (1.0 - kPricedShare)) : deadline);
        if (!done) priced->offer(improve_packing(rows, priced->best_choice(), kImprovePasses, kImproveCandidates));
        // What is left of the budget goes to the group bound.
        run_groups(limit - priced->nodes() - extra_work, deadline);
      }
      // Whatever the moves and the group bound left goes back to the priced search, which
      // starts again from the root with their incumbent (rounds of a dozen agents are often
      // proved this way).
      if (!done && moves && limit > kPlainBudget && limit - extra_work > priced->nodes() &&
          bound > priced->best() + kTolerance && !close_enough()) {
        done = priced->run(limit - extra_work);
        bound = std::min(bound, priced->open_bound());
      }
    }
  }
  for (int c : last->best_choice()) result.chosen.push_back(pool.original[static_cast<std::size_t>(c)]);
  std::sort(result.chosen.begin(), result.chosen.end());
  result.objective = packing_value(problem, result.chosen);
  result.status = done ? SolveStatus::Optimal : SolveStatus::Feasible;
  result.bound = done ? result.objective : std::max(result.objective, bound);
  if (!done && result.bound <= result.objective + kTolerance) result.status = SolveStatus::Optimal;
  result.nodes = last->nodes() + extra_work;
  return result;
}

SolverEntry exact_solver_entry() {
  SolverEntry e;
  e.name = "exact";
  e.description = "specialised branch and bound over agents with Lagrangian bounds and a memo (docs/method.md)";
  e.make = [](const SolverDef& def) { return std::make_unique<ExactSolver>(def); };
  return e;
}

}  // namespace mrta::allocation
