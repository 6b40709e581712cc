// The group search (group_search.hpp): exact against brute force on random groups at values
// of either sign, a valid bound when cut short, its shortcut for disjoint best columns, and
// what it reports on the way.
#include "group_search.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/core/rng.hpp"
#include "set_packing.hpp"
#include "wdp_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace mrta::allocation {
namespace {

std::vector<int> all_agents(const WdpProblem& p) {
  std::vector<int> agents(static_cast<std::size_t>(p.agents));
  std::iota(agents.begin(), agents.end(), 0);
  return agents;
}

// The problem's columns at the values `v` (those at 0 or less dropped), as a round.
WdpProblem at_values(const WdpProblem& p, const std::vector<double>& v) {
  WdpProblem out{p.agents, p.tasks, {}};
  for (std::size_t c = 0; c < p.columns.size(); ++c) {
    if (v[c] > 0.0) out.columns.push_back(WdpColumn{p.columns[c].agent, p.columns[c].tasks, v[c]});
  }
  return out;
}

double value_at(const std::vector<int>& packing, const std::vector<double>& v) {
  double sum = 0.0;
  for (int c : packing) sum += v[static_cast<std::size_t>(c)];
  return sum;
}

// Pool column c is problem column c here (every column is in the pool, in order).
std::vector<int> as_problem_columns(const ColumnPool& pool, const std::vector<int>& packing) {
  std::vector<int> out;
  for (int c : packing) out.push_back(pool.original[static_cast<std::size_t>(c)]);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GroupSearch, FindsTheBestPackingOfEveryRandomGroup) {
  Rng rng(515);
  for (int i = 0; i < 150; ++i) {
    const WdpProblem p = fixtures::small_random_round(rng, 6, 10, 6, 40);
    const ColumnPool pool = fixtures::pool_of_all(p);
    // Reduced values: some columns fall to 0 or below and must take no part.
    std::vector<double> v(pool.value.size());
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = pool.value[c] - static_cast<double>(rng.below(20));
    const double optimum = fixtures::brute_force_optimum(at_values(p, v));
    const GroupSearchResult r = search_group(pool, all_agents(p), v, {}, 100000000, fixtures::never);
    ASSERT_TRUE(r.complete) << "instance " << i;
    EXPECT_NEAR(r.best, optimum, 1e-9) << "instance " << i;
    EXPECT_NEAR(r.upper, optimum, 1e-9) << "instance " << i;
    EXPECT_NEAR(value_at(r.packing, v), r.best, 1e-9) << "instance " << i;
    EXPECT_TRUE(is_packing(p, as_problem_columns(pool, r.packing))) << "instance " << i;
    for (int c : r.packing) EXPECT_GT(v[static_cast<std::size_t>(c)], 0.0) << "instance " << i;
    // The packings it reports improved one on another, the last being its answer.
    for (std::size_t k = 1; k < r.better.size(); ++k)
      EXPECT_GT(value_at(r.better[k], v), value_at(r.better[k - 1], v)) << "instance " << i;
    if (optimum > 0.0) {
      ASSERT_FALSE(r.better.empty()) << "instance " << i;
      EXPECT_NEAR(value_at(r.better.back(), v), r.best, 1e-9) << "instance " << i;
    }
    // A subset of the agents: the best packing of their columns alone.
    const std::vector<int> some{0, p.agents - 1};
    WdpProblem two{p.agents, p.tasks, {}};
    for (const WdpColumn& c : p.columns)
      if (c.agent == some[0] || c.agent == some[1]) two.columns.push_back(c);
    std::vector<double> v_two;
    for (std::size_t c = 0; c < p.columns.size(); ++c)
      if (p.columns[c].agent == some[0] || p.columns[c].agent == some[1]) v_two.push_back(v[c]);
    const GroupSearchResult part = search_group(pool, some, v, {}, 100000000, fixtures::never);
    EXPECT_NEAR(part.best, fixtures::brute_force_optimum(at_values(two, v_two)), 1e-9) << "instance " << i;
    for (int c : part.packing) {
      const int agent = pool.agent[static_cast<std::size_t>(c)];
      EXPECT_TRUE(agent == some[0] || agent == some[1]) << "instance " << i;
    }
  }
}

// Eight agents crowding 24 tasks, 40 bundles of 4 each: a search of many thousand nodes.
WdpProblem crowded(Rng& rng) {
  WdpProblem p{8, 24, {}};
  for (int a = 0; a < 8; ++a) {
    for (int b = 0; b < 40; ++b) {
      std::vector<int> bundle;
      while (bundle.size() < 4) {
        const int t = static_cast<int>(rng.below(24));
        if (std::find(bundle.begin(), bundle.end(), t) == bundle.end()) bundle.push_back(t);
      }
      p.columns.push_back(WdpColumn{a, bundle, 10.0 + static_cast<double>(rng.below(1000)) / 100.0});
    }
  }
  return p;
}

TEST(GroupSearch, CutShortItStillBoundsTheGroup) {
  Rng rng(516);
  std::map<std::int64_t, int> cut;  // per cap: searches it cut short
  for (int i = 0; i < 150; ++i) {
    const WdpProblem p = fixtures::small_random_round(rng, 6, 10, 6, 40);
    const ColumnPool pool = fixtures::pool_of_all(p);
    const double optimum = fixtures::brute_force_optimum(p);
    for (std::int64_t cap : {0, 1, 3, 10}) {
      const GroupSearchResult r = search_group(pool, all_agents(p), pool.value, {}, cap, fixtures::never);
      EXPECT_GE(r.upper, optimum - 1e-9) << "instance " << i << " cap " << cap;
      EXPECT_LE(r.best, optimum + 1e-9) << "instance " << i << " cap " << cap;
      EXPECT_TRUE(is_packing(p, as_problem_columns(pool, r.packing))) << "instance " << i;
      EXPECT_LE(r.nodes, cap) << "instance " << i << " cap " << cap;
      if (r.complete) {
        EXPECT_NEAR(r.best, optimum, 1e-9) << "instance " << i << " cap " << cap;
      } else {
        ++cut[cap];
      }
    }
  }
  for (std::int64_t cap : {0, 1, 3, 10}) EXPECT_GT(cut[cap], 10) << "cap " << cap;  // the caps did cut searches short
}

TEST(GroupSearch, APassedDeadlineStopsItWithAValidBound) {
  Rng rng(517);
  const WdpProblem p = crowded(rng);
  const ColumnPool pool = fixtures::pool_of_all(p);
  const GroupSearchResult full = search_group(pool, all_agents(p), pool.value, {}, 100000000, fixtures::never);
  ASSERT_TRUE(full.complete);
  ASSERT_GT(full.nodes, 5000);
  const GroupSearchResult stopped = search_group(pool, all_agents(p), pool.value, {}, 100000000, [] { return true; });
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(stopped.nodes, 1024);  // checked every 1024 nodes
  EXPECT_GE(stopped.upper, full.best - 1e-9);
  EXPECT_LE(stopped.best, full.best + 1e-9);
  EXPECT_TRUE(is_packing(p, as_problem_columns(pool, stopped.packing)));
}

TEST(GroupSearch, EndsAtOnceWhenTheBestColumnsAreDisjoint) {
  // Three agents, each best on tasks of its own, with lesser bids that overlap.
  const WdpProblem p{
      3,
      6,
      {{0, {0, 1}, 10.0}, {0, {0, 2}, 4.0}, {1, {2, 3}, 9.0}, {1, {1, 3}, 5.0}, {2, {4, 5}, 8.0}, {2, {0, 5}, 7.0}}};
  const ColumnPool pool = fixtures::pool_of_all(p);
  const GroupSearchResult r = search_group(pool, all_agents(p), pool.value, {}, 1000, fixtures::never);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.nodes, 1);
  EXPECT_NEAR(r.best, 27.0, 1e-12);
  EXPECT_EQ(as_problem_columns(pool, r.packing), (std::vector<int>{0, 2, 4}));
}

TEST(GroupSearch, StartsFromTheGivenPacking) {
  // Agents 0 and 1 both want task 0; the best is 0 on {0} (6) with 1 on {1} (5).
  const WdpProblem p{2, 2, {{0, {0}, 6.0}, {0, {1}, 1.0}, {1, {0}, 7.0}, {1, {1}, 5.0}}};
  const ColumnPool pool = fixtures::pool_of_all(p);
  const GroupSearchResult fresh = search_group(pool, all_agents(p), pool.value, {}, 1000, fixtures::never);
  EXPECT_NEAR(fresh.best, 11.0, 1e-12);
  // Given the optimum to beat, it proves it and reports no packing that improved on it.
  const GroupSearchResult warm = search_group(pool, all_agents(p), pool.value, {0, 3}, 1000, fixtures::never);
  EXPECT_TRUE(warm.complete);
  EXPECT_NEAR(warm.best, 11.0, 1e-12);
  EXPECT_TRUE(warm.better.empty());
  EXPECT_LE(warm.nodes, fresh.nodes);
}

}  // namespace
}  // namespace mrta::allocation
