// The best plan possible of a static mission (docs/method.md): the large-neighbourhood search
// against exhaustive enumeration on small instances, the lower bound against every plan found,
// reproducibility from the seed, pricing on a grid map, and bad input.
#include "mrta/allocation/reference_plan.hpp"
#include "mrta/allocation/reference_lower_bound.hpp"
#include "mrta/allocation/reference_search.hpp"

#include "mrta/core/rng.hpp"
#include "mrta/planning/planners.hpp"
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace mrta::allocation {
namespace {

/// Points on a plane, Euclidean legs; each agent starts `offset` away from its start point.
struct PlaneInstance {
  std::vector<Vec2> starts;
  std::vector<double> offsets;
  std::vector<Vec2> tasks;

  ReferenceInstance build() const {
    const int m = static_cast<int>(starts.size());
    const int n = static_cast<int>(tasks.size());
    std::vector<double> start_cost, task_cost;
    for (int a = 0; a < m; ++a)
      for (int j = 0; j < n; ++j)
        start_cost.push_back(offsets[static_cast<std::size_t>(a)] +
                             distance(starts[static_cast<std::size_t>(a)], tasks[static_cast<std::size_t>(j)]));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        task_cost.push_back(distance(tasks[static_cast<std::size_t>(i)], tasks[static_cast<std::size_t>(j)]));
    return ReferenceInstance(m, n, start_cost, task_cost);
  }
};

PlaneInstance random_plane(int agents, int tasks, std::uint64_t seed) {
  Rng rng(seed);
  PlaneInstance p;
  for (int a = 0; a < agents; ++a) {
    p.starts.emplace_back(100.0 * rng.uniform(), 100.0 * rng.uniform());
    p.offsets.push_back(0.7 * rng.uniform());
  }
  for (int j = 0; j < tasks; ++j) p.tasks.emplace_back(100.0 * rng.uniform(), 100.0 * rng.uniform());
  return p;
}

/// Random asymmetric costs in [1, 50), closed under shortest paths as path costs are (so the
/// triangle inequality holds), with agents that reach only some tasks directly.
ReferenceInstance random_asymmetric(int agents, int tasks, std::uint64_t seed) {
  Rng rng(seed);
  const auto n = static_cast<std::size_t>(tasks);
  std::vector<double> start_cost, task_cost;
  for (int a = 0; a < agents; ++a)
    for (int j = 0; j < tasks; ++j)
      start_cost.push_back(a > 0 && rng.below(5) == 0 ? kNoPath : 1.0 + 49.0 * rng.uniform());
  for (int i = 0; i < tasks; ++i)
    for (int j = 0; j < tasks; ++j) task_cost.push_back(i == j ? 0.0 : 1.0 + 49.0 * rng.uniform());
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        task_cost[i * n + j] = std::min(task_cost[i * n + j], task_cost[i * n + k] + task_cost[k * n + j]);
  std::vector<double> closed = start_cost;
  for (std::size_t a = 0; a < static_cast<std::size_t>(agents); ++a)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        closed[a * n + j] = std::min(closed[a * n + j], start_cost[a * n + i] + task_cost[i * n + j]);
  return ReferenceInstance(agents, tasks, closed, task_cost);
}

/// The oracle: every ordering of the tasks cut into `agents` consecutive groups, group a
/// driven by agent a in that order, covers every plan exactly once.
double exhaustive_makespan(const ReferenceInstance& p) {
  const int n = p.tasks();
  const int m = p.agents();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  double best = kNoPath;
  std::vector<int> cut(static_cast<std::size_t>(m + 1), 0);
  cut[static_cast<std::size_t>(m)] = n;
  // Lengths of group [from, to) of `order` for agent a.
  const auto group = [&](int a, int from, int to) {
    double len = 0.0;
    for (int k = from; k < to; ++k)
      len += k == from ? p.start(a, order[static_cast<std::size_t>(k)])
                       : p.between(order[static_cast<std::size_t>(k - 1)], order[static_cast<std::size_t>(k)]);
    return len;
  };
  const std::function<void(int)> cuts = [&](int a) {
    if (a == m) {
      double makespan = 0.0;
      for (int g = 0; g < m; ++g)
        makespan = std::max(makespan, group(g, cut[static_cast<std::size_t>(g)], cut[static_cast<std::size_t>(g + 1)]));
      best = std::min(best, makespan);
      return;
    }
    for (int c = cut[static_cast<std::size_t>(a - 1)]; c <= n; ++c) {
      cut[static_cast<std::size_t>(a)] = c;
      cuts(a + 1);
    }
  };
  do {
    cuts(1);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

ReferenceSearchDef search_def(std::uint64_t seed, std::int64_t iterations = 300) { return {seed, iterations}; }

void expect_sound(const ReferenceInstance& p, const ReferenceSearchResult& r) {
  ASSERT_TRUE(plan_is_complete(p, r.plan));
  EXPECT_DOUBLE_EQ(plan_makespan(p, r.plan), r.makespan);
  EXPECT_LE(r.lower_bound, r.makespan * (1.0 + 1e-12));
}

// One agent at 0 and tasks at 1, 2, 3 on a line: the open path 1-2-3 is 3 long, and both
// bounds are 3 as well (the farthest task is 3 away; the forest is 1 + 1 + 1 over one agent).
TEST(ReferencePlan, OneAgentOnALine) {
  const PlaneInstance line{{Vec2(0, 0)}, {0.0}, {Vec2(3, 0), Vec2(1, 0), Vec2(2, 0)}};
  const ReferenceInstance p = line.build();
  const ReferenceLowerBound lb = reference_lower_bound(p);
  EXPECT_DOUBLE_EQ(lb.farthest, 3.0);
  EXPECT_DOUBLE_EQ(lb.forest, 3.0);
  const ReferenceSearchResult r = solve_reference(p, search_def(1));
  EXPECT_DOUBLE_EQ(r.makespan, 3.0);
  EXPECT_EQ(r.plan.routes[0], (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(r.status, ReferenceStatus::Optimal);
}

// Agents at 0 and 10 and tasks at 1..9: splitting after 4 (or 5) gives max(4, 5) = 5, which
// the farthest-task bound (task 5 is 5 from either agent) proves optimal.
TEST(ReferencePlan, TwoAgentsSplitALine) {
  PlaneInstance line{{Vec2(0, 0), Vec2(10, 0)}, {0.0, 0.0}, {}};
  for (int x = 9; x >= 1; --x) line.tasks.emplace_back(x, 0);
  const ReferenceSearchResult r = solve_reference(line.build(), search_def(7));
  EXPECT_DOUBLE_EQ(r.makespan, 5.0);
  EXPECT_DOUBLE_EQ(r.lower_bound, 5.0);
  EXPECT_EQ(r.status, ReferenceStatus::Optimal);
}

// The offset to the start cell's centre counts: it lengthens every leg from the start.
TEST(ReferencePlan, OffsetCountsOnTheFirstLeg) {
  const PlaneInstance p{{Vec2(0, 0)}, {0.5}, {Vec2(2, 0)}};
  const ReferenceSearchResult r = solve_reference(p.build(), search_def(1));
  EXPECT_DOUBLE_EQ(r.makespan, 2.5);
  EXPECT_EQ(length_to_steps(r.makespan), 3);
}

// An agent moving 1 unit per step from step 0 completes a task `length` along its path at
// step ceil(length), never before step 1; float noise just above an integer does not count.
TEST(ReferencePlan, LengthToSteps) {
  EXPECT_EQ(length_to_steps(0.0), 1);
  EXPECT_EQ(length_to_steps(0.4), 1);
  EXPECT_EQ(length_to_steps(3.0), 3);
  EXPECT_EQ(length_to_steps(3.0 + 1e-9), 3);
  EXPECT_EQ(length_to_steps(3.2), 4);
  EXPECT_EQ(length_to_steps(1.0 + 3 * 1.41421356237309504880), 6);
}

// The search equals exhaustive enumeration on every instance of up to 8 tasks tried (plane
// and asymmetric costs, legs no path joins, more agents than tasks), and the lower bound never
// exceeds the optimum.
TEST(ReferenceSearch, EqualsExhaustiveEnumerationOnSmallInstances) {
  int optimal_by_bound = 0, instances = 0;
  const int seeds = mrta::testing::sweep(6, 2);
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed)
    for (int n = 1; n <= 8; ++n)
      for (int m = 1; m <= (n <= 6 ? 4 : 3); ++m) {
        if (n == 8 && seed > 3) continue;  // keep the oracle's work small
        const ReferenceInstance plane = random_plane(m, n, seed * 100 + static_cast<std::uint64_t>(n * 10 + m)).build();
        const ReferenceInstance asym = random_asymmetric(m, n, seed * 1000 + static_cast<std::uint64_t>(n * 10 + m));
        for (const ReferenceInstance* p : {&plane, &asym}) {
          const double exact = exhaustive_makespan(*p);
          const ReferenceSearchResult r = solve_reference(*p, search_def(seed, 3000));
          SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(n) + " tasks, " + std::to_string(m) +
                       " agents");
          expect_sound(*p, r);
          EXPECT_NEAR(r.makespan, exact, 1e-9 * exact);
          EXPECT_LE(reference_lower_bound(*p).value, exact * (1.0 + 1e-12));
          optimal_by_bound += r.status == ReferenceStatus::Optimal ? 1 : 0;
          ++instances;
        }
      }
  EXPECT_GT(instances, 50 * seeds);
  EXPECT_GT(optimal_by_bound, 0);  // small instances often meet the bound and stop early
}

// On larger instances the bound stays below every plan the search finds, for every seed.
TEST(ReferenceSearch, LowerBoundNeverExceedsTheBestPlan) {
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(mrta::testing::sweep(5, 2)); ++seed) {
    const ReferenceInstance plane = random_plane(4, 30, seed).build();
    const ReferenceInstance asym = random_asymmetric(3, 25, seed);
    for (const ReferenceInstance* p : {&plane, &asym}) {
      const ReferenceSearchResult r = solve_reference(*p, search_def(seed, 200));
      expect_sound(*p, r);
      const ReferenceLowerBound lb = reference_lower_bound(*p);
      EXPECT_LE(lb.farthest, r.makespan);
      EXPECT_LE(lb.forest, r.makespan);
    }
  }
}

// The same seed gives the same plan; the iteration budget is the only budget.
TEST(ReferenceSearch, ReproducibleFromTheSeed) {
  const ReferenceInstance p = random_plane(4, 40, 99).build();
  const ReferenceSearchResult a = solve_reference(p, search_def(5, 150));
  const ReferenceSearchResult b = solve_reference(p, search_def(5, 150));
  EXPECT_EQ(a.plan.routes, b.plan.routes);
  EXPECT_EQ(a.makespan, b.makespan);
  EXPECT_EQ(a.iterations, b.iterations);
  // More iterations never end with a worse plan: the best plan is kept.
  const ReferenceSearchResult longer = solve_reference(p, search_def(5, 400));
  EXPECT_LE(longer.makespan, a.makespan);
}

// Improvement pays: on 40 plane tasks the search ends well below the first plan built by
// regret insertion alone (zero iterations).
TEST(ReferenceSearch, IterationsImproveOnTheFirstPlan) {
  const ReferenceInstance p = random_plane(4, 40, 3).build();
  const ReferenceSearchResult first = solve_reference(p, search_def(3, 0));
  const ReferenceSearchResult searched = solve_reference(p, search_def(3, 300));
  expect_sound(p, first);
  EXPECT_EQ(first.iterations, 0);
  EXPECT_LT(searched.makespan, first.makespan);
}

// A cap that is already reached ends the search before its first iteration, with a complete plan.
TEST(ReferenceSearch, CapEndsTheSearchWithACompletePlan) {
  const ReferenceInstance p = random_plane(3, 20, 4).build();
  const ReferenceSearchResult r = solve_reference(p, search_def(1, 1000), [] { return true; });
  EXPECT_EQ(r.status, ReferenceStatus::Capped);
  EXPECT_EQ(r.iterations, 0);
  expect_sound(p, r);
}

TEST(ReferenceSearch, StopRequestInterrupts) {
  const ReferenceInstance p = random_plane(3, 20, 4).build();
  std::atomic<bool> flag{true};
  EXPECT_THROW(solve_reference(p, search_def(1, 1000), {}, StopToken(&flag)), Interrupted);
}

TEST(ReferenceSearch, NoTasks) {
  const ReferenceInstance p(2, 0, {}, {});
  const ReferenceSearchResult r = solve_reference(p, search_def(1));
  EXPECT_EQ(r.makespan, 0.0);
  EXPECT_EQ(r.lower_bound, 0.0);
  EXPECT_EQ(r.plan.routes.size(), 2u);
}

// Two walled rooms, one agent in each: every task in a room goes to that room's agent, and a
// task in a sealed pocket is left out, as the simulator leaves it out of its makespan.
TEST(ReferencePrice, GridCostsOffsetsAndUnreachableTasks) {
  GridMap map(30, 20);
  for (int y = 0; y < 20; ++y) map.set_blocked(Cell{15, y}, true);
  for (int x = 24; x <= 28; ++x)
    for (int y = 14; y <= 18; ++y) map.set_blocked(Cell{x, y}, !(x == 26 && y == 16));
  const auto shared = std::make_shared<const GridMap>(map);
  const auto cost = planning::make_travel_cost("field", shared);
  const auto fresh = planning::make_travel_cost("astar", shared);
  const std::vector<ReferenceStart> starts{{Cell{2, 2}, 0.25}, {Cell{20, 3}, 0.0}};
  const std::vector<Cell> tasks{{5, 10}, {26, 16}, {18, 12}, {10, 1}, {27, 2}};
  const PricedReference priced = price_reference(starts, tasks, *cost);
  EXPECT_EQ(priced.kept, (std::vector<int>{0, 2, 3, 4}));
  const ReferenceInstance& p = priced.instance;
  EXPECT_DOUBLE_EQ(p.start(0, 0), 0.25 + fresh->cost(Cell{2, 2}, Cell{5, 10}).cost);
  EXPECT_EQ(p.start(0, 1), kNoPath);  // across the wall
  EXPECT_EQ(p.between(0, 1), kNoPath);
  EXPECT_DOUBLE_EQ(p.between(1, 3), fresh->cost(Cell{18, 12}, Cell{27, 2}).cost);
  const ReferenceSearchResult r = solve_reference(p, search_def(2));
  expect_sound(p, r);
  EXPECT_NEAR(r.makespan, exhaustive_makespan(p), 1e-9);
  for (int j : r.plan.routes[0]) EXPECT_TRUE(j == 0 || j == 2);
  for (int j : r.plan.routes[1]) EXPECT_TRUE(j == 1 || j == 3);
}

// Random grid maps with obstacles: priced legs, the search and the oracle agree.
TEST(ReferencePrice, RandomGridInstancesMatchTheOracle) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Rng rng(seed);
    GridMap map(40, 40);
    for (int k = 0; k < 300; ++k)
      map.set_blocked(Cell{static_cast<int>(rng.below(40)), static_cast<int>(rng.below(40))}, true);
    const auto free_cell = [&] {
      for (;;) {
        const Cell c{static_cast<int>(rng.below(40)), static_cast<int>(rng.below(40))};
        if (map.free(c)) return c;
      }
    };
    std::vector<ReferenceStart> starts;
    for (int a = 0; a < 3; ++a) starts.push_back({free_cell(), 0.5 * rng.uniform()});
    std::vector<Cell> tasks;
    for (int j = 0; j < 7; ++j) tasks.push_back(free_cell());
    const auto cost = planning::make_travel_cost("field", std::make_shared<const GridMap>(map));
    const PricedReference priced = price_reference(starts, tasks, *cost);
    const ReferenceSearchResult r = solve_reference(priced.instance, search_def(seed));
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_sound(priced.instance, r);
    EXPECT_NEAR(r.makespan, exhaustive_makespan(priced.instance), 1e-9);
  }
}

TEST(ReferenceInstanceInput, RejectsBadCosts) {
  EXPECT_THROW(ReferenceInstance(0, 1, {}, {0.0}), std::invalid_argument);
  EXPECT_THROW(ReferenceInstance(1, 2, {1.0}, {0, 1, 1, 0}), std::invalid_argument);        // start_cost size
  EXPECT_THROW(ReferenceInstance(1, 2, {1.0, 2.0}, {0, 1, 1}), std::invalid_argument);      // task_cost size
  EXPECT_THROW(ReferenceInstance(1, 1, {-1.0}, {0.0}), std::invalid_argument);              // negative
  EXPECT_THROW(ReferenceInstance(1, 1, {std::nan("")}, {0.0}), std::invalid_argument);      // NaN
  EXPECT_THROW(ReferenceInstance(2, 1, {kNoPath, kNoPath}, {0.0}), std::invalid_argument);  // nobody reaches it
  EXPECT_NO_THROW(ReferenceInstance(2, 1, {kNoPath, 3.0}, {0.0}));
}

}  // namespace
}  // namespace mrta::allocation
