// The sequential single-item auction ("ssi"): award orders computed by hand on a line (a free
// one-row grid, where the octile cost between cells is |dx|), its limits, the insertion bid,
// an independent from-scratch oracle on random maps, determinism and its scenario keys.
#include "mrta/allocation/methods.hpp"
#include "mrta/allocation/ssi_auction.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/scenario_loader.hpp"

#include "bidder_fixtures.hpp"
#include "grid_test_cost.hpp"
#include "sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>

namespace mrta::allocation {
namespace {

using test::GridTestCost;

struct Outcome {
  RoundOutcome outcome;
  RoundLog log;
  std::vector<SsiAward> awards;
};

AgentState at_cell(AgentId id, Cell c) {
  AgentState s;
  s.id = id;
  s.start = c;
  s.position = centre_of(c);
  return s;
}

/// One round of ssi on `map` for agents in those states and those tasks.
Outcome run_round(const GridMap& map, const std::vector<AgentState>& agents, const std::vector<TaskInfo>& tasks,
                  SsiOptions options) {
  std::vector<std::unique_ptr<TravelCost>> costs;
  for (std::size_t i = 0; i < agents.size(); ++i) costs.push_back(std::make_unique<GridTestCost>(map));
  SsiAuction auction(std::move(costs), options, nullptr);
  Outcome out;
  out.log.agents.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    out.log.agents[i].state = agents[i];
    auction.agent(static_cast<AgentId>(i)).observe(agents[i]);
  }
  out.outcome = auction.run_round(Announcement{0, tasks}, out.log);
  out.awards = auction.awards();
  return out;
}

/// A line: a free 16 x 1 grid, agents and tasks given by their x cell.
struct Line {
  GridMap map{16, 1};
  std::vector<AgentState> agents;
  std::vector<TaskInfo> tasks;
  Line(const std::vector<int>& agent_x, const std::vector<int>& task_x) {
    for (std::size_t i = 0; i < agent_x.size(); ++i) agents.push_back(at_cell(AgentId(i), Cell{agent_x[i], 0}));
    for (std::size_t k = 0; k < task_x.size(); ++k) {
      const Cell c{task_x[k], 0};
      tasks.push_back(TaskInfo{TaskId(k + 1), c, centre_of(c)});  // ids 1, 2, 3 ...
    }
  }
  Outcome run(SsiOptions options) const { return run_round(map, agents, tasks, options); }
};

std::vector<std::tuple<AgentId, TaskId, double>> order_of(const std::vector<SsiAward>& awards) {
  std::vector<std::tuple<AgentId, TaskId, double>> out;
  for (const SsiAward& a : awards) out.emplace_back(a.agent, a.task, a.bid);
  return out;
}

using Order = std::vector<std::tuple<AgentId, TaskId, double>>;
using Paths = std::vector<std::vector<TaskId>>;

Paths paths_of(const RoundOutcome& o) {
  Paths out;
  for (const Assignment& a : o.assignments) out.push_back(a.tasks);
  return out;
}

const SsiOptions kMiniSum{SsiObjective::MiniSum, 0};
const SsiOptions kMiniMax{SsiObjective::MiniMax, 0};

// Agents at x = 0 and 10; tasks 1 at x = 2, 2 at x = 3, 3 at x = 9.
// Sub-round 1: agent 0 bids (1, 2) (tasks 2, 3 cost 3, 9); agent 1 bids (3, 1) (8, 7 for the
//   others): task 3 goes to agent 1 at 1.
// Sub-round 2: agent 0 keeps (1, 2); agent 1's path is [3]: task 1 costs 8 + 7 - 1 = 14 in
//   front, 7 appended; task 2 12 / 6, so it bids (2, 6): task 1 goes to agent 0 at 2.
// Sub-round 3: agent 0's path is [1]: task 2 costs 3 + 1 - 2 = 2 in front, 1 appended; agent
//   1 bids 6: task 2 goes to agent 0 at 1. Paths [1, 2] (cost 3) and [3] (cost 1): 4.
// Minimax bids the path cost after the insertion: 1, 2, then 2 + 1 = 3 (against 1 + 6 = 7);
//   the same order, objective minus the makespan 3.
TEST(Ssi, HandComputedOrderOnALine) {
  const Line line({0, 10}, {2, 3, 9});
  const Outcome sum = line.run(kMiniSum);
  EXPECT_EQ(order_of(sum.awards), (Order{{1, 3, 1.0}, {0, 1, 2.0}, {0, 2, 1.0}}));
  EXPECT_EQ(paths_of(sum.outcome), (Paths{{1, 2}, {3}}));
  EXPECT_EQ(sum.outcome.objective, -4.0);
  EXPECT_EQ(sum.outcome.status, SolveStatus::Feasible);
  EXPECT_EQ(sum.outcome.solver, "ssi");
  EXPECT_EQ(sum.log.figures.get("sub_rounds"), 3.0);
  ASSERT_EQ(sum.log.agents[0].bids.size(), 1u);
  EXPECT_EQ(sum.log.agents[0].bids[0].tasks, (std::vector<TaskId>{1, 2}));
  EXPECT_EQ(sum.log.agents[0].bids[0].cost, 3.0);
  EXPECT_EQ(sum.log.agents[1].bids[0].cost, 1.0);

  const Outcome max = line.run(kMiniMax);
  EXPECT_EQ(order_of(max.awards), (Order{{1, 3, 1.0}, {0, 1, 2.0}, {0, 2, 3.0}}));
  EXPECT_EQ(paths_of(max.outcome), (Paths{{1, 2}, {3}}));
  EXPECT_EQ(max.outcome.objective, -3.0);
}

// Agents at x = 0 and 10; tasks 1..4 at x = 1..4, task 5 at x = 6.
// Minisum: agent 0 bids 1 for each next task in turn, agent 1 bids 4 for task 5 throughout;
//   last, agent 0 appends task 5 at 2 < 4. Paths [1..5] (cost 6) and []: objective -6.
// Minimax: agent 0 bids its path cost 1, 2, 3, then 4 for task 4 against agent 1's 4 for
//   task 5: the tie goes to agent 0 (lower id). Then task 5 costs agent 0 4 + 2 = 6 and
//   agent 1 4: agent 1. Paths [1..4] and [5], both cost 4: objective -4.
// Received bids: 2 at the start, then the winner's new bid after each award while it has
// one (4 in both), the last bids being none.
TEST(Ssi, MiniSumAndMiniMaxDiffer) {
  const Line line({0, 10}, {1, 2, 3, 4, 6});
  const Outcome sum = line.run(kMiniSum);
  EXPECT_EQ(order_of(sum.awards), (Order{{0, 1, 1.0}, {0, 2, 1.0}, {0, 3, 1.0}, {0, 4, 1.0}, {0, 5, 2.0}}));
  EXPECT_EQ(paths_of(sum.outcome), (Paths{{1, 2, 3, 4, 5}, {}}));
  EXPECT_EQ(sum.outcome.objective, -6.0);
  EXPECT_EQ(sum.outcome.columns, 6);
  EXPECT_EQ(sum.outcome.assignments[1].bid, -1);
  EXPECT_TRUE(sum.log.agents[1].bids.empty());

  const Outcome max = line.run(kMiniMax);
  EXPECT_EQ(order_of(max.awards), (Order{{0, 1, 1.0}, {0, 2, 2.0}, {0, 3, 3.0}, {0, 4, 4.0}, {1, 5, 4.0}}));
  EXPECT_EQ(paths_of(max.outcome), (Paths{{1, 2, 3, 4}, {5}}));
  EXPECT_EQ(max.outcome.objective, -4.0);
  EXPECT_EQ(max.outcome.columns, 6);
}

// One agent at x = 5; tasks 1 at x = 4, 2 at x = 7, 3 at x = 2. It wins task 1 (1), then
// task 3 appended (2, against 3 for task 2), then task 2 costs 2 + 3 - 1 = 4 in front of the
// path, 3 + 5 - 2 = 6 between tasks 1 and 3 and 5 appended: it goes first. Path [2, 1, 3],
// cost 2 + 3 + 2 = 7.
TEST(Ssi, InsertsAtTheCheapestPosition) {
  const Outcome o = Line({5}, {4, 7, 2}).run(kMiniSum);
  EXPECT_EQ(order_of(o.awards), (Order{{0, 1, 1.0}, {0, 3, 2.0}, {0, 2, 4.0}}));
  EXPECT_EQ(paths_of(o.outcome), (Paths{{2, 1, 3}}));
  EXPECT_EQ(o.outcome.objective, -7.0);
}

// Agents at x = 0 and 9; task 1 at x = 4, task 2 at x = 6. Agent 1 wins task 2 (3 against
// agent 0's 4 for task 1). Then task 1 is 4 from agent 0 and 5 from agent 1, so a
// distance bid gives it to agent 0; agent 1's insertion appends it after task 2 for 2 < 4.
TEST(Ssi, BidsTheInsertionCostNotTheDistance) {
  const Line line({0, 9}, {4, 6});
  GridTestCost cost(line.map);
  ASSERT_LT(cost.cost(Cell{0, 0}, Cell{4, 0}).cost, cost.cost(Cell{9, 0}, Cell{4, 0}).cost);
  const Outcome o = line.run(kMiniSum);
  EXPECT_EQ(order_of(o.awards), (Order{{1, 2, 3.0}, {1, 1, 2.0}}));
  EXPECT_EQ(paths_of(o.outcome), (Paths{{}, {2, 1}}));
  EXPECT_EQ(o.outcome.objective, -5.0);
}

// The line of MiniSumAndMiniMaxDiffer. With 1 task each: agent 0 wins task 1, agent 1 task
// 5, nothing else. With 2: agent 0 wins tasks 1, 2 and is full; agent 1 wins task 5 (4),
// then task 4 appended (2, against 6 + 2 - 4 = 4 in front); task 3 stays unallocated.
TEST(Ssi, MaxTasksLimitsEveryPath) {
  const Line line({0, 10}, {1, 2, 3, 4, 6});
  const Outcome one = line.run(SsiOptions{SsiObjective::MiniSum, 1});
  EXPECT_EQ(order_of(one.awards), (Order{{0, 1, 1.0}, {1, 5, 4.0}}));
  EXPECT_EQ(paths_of(one.outcome), (Paths{{1}, {5}}));
  EXPECT_EQ(one.log.figures.get("sub_rounds"), 2.0);
  const Outcome two = line.run(SsiOptions{SsiObjective::MiniSum, 2});
  EXPECT_EQ(order_of(two.awards), (Order{{0, 1, 1.0}, {0, 2, 1.0}, {1, 5, 4.0}, {1, 4, 2.0}}));
  EXPECT_EQ(paths_of(two.outcome), (Paths{{1, 2}, {5, 4}}));
  EXPECT_EQ(two.outcome.objective, -(2.0 + 6.0));
}

// The line of HandComputedOrderOnALine, agent 0 heading to task 3 (x = 9). Kept, task 3
// starts agent 0's path (cost 9) and no task may go before it. Sub-round 1: agent 0 bids 6
// for task 2 appended (7 for task 1), agent 1 bids 7 for task 2 (8 for task 1): agent 0.
// Sub-round 2: task 1 costs agent 0 7 + 1 - 6 = 2 between tasks 3 and 2, 1 appended;
// agent 1 bids 8: agent 0. Path [3, 2, 1], cost 9 + 6 + 1 = 16. Not kept (or not announced,
// or claimed by a lower agent id first), the round is the one from scratch.
TEST(Ssi, KeepsTheTargetFirst) {
  Line line({0, 10}, {2, 3, 9});
  line.agents[0].current_target = 3;
  const Outcome kept = line.run(kMiniSum);
  EXPECT_EQ(order_of(kept.awards), (Order{{0, 2, 6.0}, {0, 1, 1.0}}));
  EXPECT_EQ(paths_of(kept.outcome), (Paths{{3, 2, 1}, {}}));
  EXPECT_EQ(kept.outcome.objective, -16.0);
  EXPECT_EQ(kept.log.figures.get("sub_rounds"), 2.0);

  const Paths scratch{{1, 2}, {3}};
  EXPECT_EQ(paths_of(line.run(SsiOptions{SsiObjective::MiniSum, 0, false}).outcome), scratch);
  line.agents[0].current_target = 7;  // not announced
  EXPECT_EQ(paths_of(line.run(kMiniSum).outcome), scratch);
  line.agents[0].current_target = 3;
  line.agents[1].current_target = 3;  // both claim it: agent 0 keeps it, agent 1 bids freely
  const Outcome both = line.run(kMiniSum);
  EXPECT_EQ(paths_of(both.outcome), (Paths{{3, 2, 1}, {}}));
  line.agents[0].current_target.reset();
  EXPECT_EQ(paths_of(line.run(kMiniSum).outcome), (Paths{{1, 2}, {3}}));  // agent 1 keeps its own
}

// An independent oracle: every sub-round recomputed from scratch by the definition (every
// agent, every open task, every position), no cached bids and no incremental offers. The
// arithmetic is the method's (in + out - leg, path cost summed in path order) so the bids
// compare exactly.
struct Oracle {
  GridTestCost cost;
  std::map<std::tuple<int, int, int, int>, CostResult> memo;
  explicit Oracle(const GridMap& map) : cost(map) {}

  CostResult segment(Cell a, Cell b) {
    const auto key = std::make_tuple(a.x, a.y, b.x, b.y);
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    return memo[key] = cost.cost(a, b);
  }
  CostResult from_agent(const AgentState& s, const TaskInfo& t) {
    CostResult r = segment(s.start, t.cell);
    if (r.ok()) r.cost += s.start_offset;
    return r;
  }

  Order run(const std::vector<AgentState>& agents, const std::vector<TaskInfo>& tasks, SsiOptions o, Paths& paths) {
    std::vector<std::vector<std::size_t>> path(agents.size());
    std::vector<char> open(tasks.size(), 1);
    Order order;
    for (;;) {
      std::optional<std::tuple<double, std::size_t, std::size_t, std::size_t>> win;  // bid, agent, task, position
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto& p = path[i];
        if (o.max_tasks > 0 && p.size() >= std::size_t(o.max_tasks)) continue;
        std::vector<double> legs;
        for (std::size_t j = 0; j < p.size(); ++j)
          legs.push_back(j == 0 ? from_agent(agents[i], tasks[p[0]]).cost
                                : segment(tasks[p[j - 1]].cell, tasks[p[j]].cell).cost);
        const double cost_now = std::accumulate(legs.begin(), legs.end(), 0.0);
        std::optional<std::tuple<double, std::size_t, std::size_t>> mine;  // bid, task, position
        for (std::size_t k = 0; k < tasks.size(); ++k) {
          if (!open[k]) continue;
          std::optional<std::pair<double, std::size_t>> best;
          for (std::size_t at = 0; at <= p.size(); ++at) {
            const CostResult in =
                at == 0 ? from_agent(agents[i], tasks[k]) : segment(tasks[p[at - 1]].cell, tasks[k].cell);
            if (!in.ok()) continue;
            double m = in.cost;
            if (at < p.size()) {
              const CostResult out = segment(tasks[k].cell, tasks[p[at]].cell);
              if (!out.ok()) continue;
              m = in.cost + out.cost - legs[at];
            }
            if (!best || m < best->first) best = std::make_pair(m, at);
          }
          if (!best) continue;
          const double bid = o.objective == SsiObjective::MiniMax ? cost_now + best->first : best->first;
          if (!mine || bid < std::get<0>(*mine) ||
              (bid == std::get<0>(*mine) && tasks[k].id < tasks[std::get<1>(*mine)].id))
            mine = std::make_tuple(bid, k, best->second);
        }
        if (mine && (!win || std::get<0>(*mine) < std::get<0>(*win)))
          win = std::make_tuple(std::get<0>(*mine), i, std::get<1>(*mine), std::get<2>(*mine));
      }
      if (!win) break;
      const auto [bid, i, k, at] = *win;
      path[i].insert(path[i].begin() + std::ptrdiff_t(at), k);
      open[k] = 0;
      order.emplace_back(AgentId(i), tasks[k].id, bid);
    }
    paths.clear();
    for (const auto& p : path) {
      paths.emplace_back();
      for (std::size_t k : p) paths.back().push_back(tasks[k].id);
    }
    return order;
  }
};

/// A random map with obstacles and a walled pocket (2 unreachable tasks), `agents` agents
/// between cells.
struct RandomWorld {
  test::Instance in;
  std::vector<AgentState> agents;
  RandomWorld(std::uint64_t seed, int n_agents, int tasks) : in(test::random_instance(seed, 30, 6, tasks, 2)) {
    Rng rng(seed * 7 + 1);
    std::vector<Cell> taken;
    for (const TaskInfo& t : in.announcement.tasks) taken.push_back(t.cell);
    for (int i = 0; i < n_agents; ++i) {
      const Cell c = test::random_free_cell(in.map, rng, taken);
      AgentState s = at_cell(AgentId(i), c);
      s.position = centre_of(c) + Vec2(0.25, 0.1 * i);
      s.start_offset = distance(s.position, centre_of(c));
      agents.push_back(s);
    }
  }
};

TEST(Ssi, MatchesTheFromScratchOracle) {
  int reordered = 0;  // paths whose order is not the award order: front and middle insertions ran
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(mrta::testing::sweep(8, 3)); ++seed) {
    for (const SsiOptions& o :
         {kMiniSum, kMiniMax, SsiOptions{SsiObjective::MiniSum, 4}, SsiOptions{SsiObjective::MiniMax, 3}}) {
      const RandomWorld w(seed, 3, 24);
      Oracle oracle(w.in.map);
      Paths expected_paths;
      const Order expected = oracle.run(w.agents, w.in.announcement.tasks, o, expected_paths);
      const Outcome got = run_round(w.in.map, w.agents, w.in.announcement.tasks, o);
      ASSERT_EQ(order_of(got.awards), expected) << "seed " << seed;
      ASSERT_EQ(paths_of(got.outcome), expected_paths) << "seed " << seed;
      for (std::size_t i = 0; i < w.agents.size(); ++i) {
        std::vector<TaskId> won;
        for (const SsiAward& a : got.awards)
          if (a.agent == AgentId(i)) won.push_back(a.task);
        reordered += won != expected_paths[i] ? 1 : 0;
      }
    }
  }
  EXPECT_GT(reordered, 0);
}

// Small free grids (one row and 4 rows) tie often: equal insertion costs at different
// positions and equal bids; the oracle settles every tie the same way.
TEST(Ssi, MatchesTheOracleOnTies) {
  int ties = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Rng rng(seed);
    const GridMap map(24, seed % 2 == 0 ? 1 : 4);
    std::vector<Cell> cells;
    for (int x = 0; x < map.width(); ++x)
      for (int y = 0; y < map.height(); ++y) cells.push_back(Cell{x, y});
    const auto draw = [&] {
      const std::size_t i = rng.below(cells.size());
      const Cell c = cells[i];
      cells.erase(cells.begin() + std::ptrdiff_t(i));
      return c;
    };
    std::vector<AgentState> agents;
    for (int i = 0; i < 1 + int(seed % 3); ++i) agents.push_back(at_cell(AgentId(i), draw()));
    std::vector<TaskInfo> tasks;
    for (int k = 0; k < 10; ++k) {
      const Cell c = draw();
      tasks.push_back(TaskInfo{TaskId(50 - 3 * k), c, centre_of(c)});  // ids not in announced order
    }
    for (const SsiOptions& o : {kMiniSum, kMiniMax}) {
      Oracle oracle(map);
      Paths expected_paths;
      const Order expected = oracle.run(agents, tasks, o, expected_paths);
      const Outcome got = run_round(map, agents, tasks, o);
      ASSERT_EQ(order_of(got.awards), expected) << "seed " << seed;
      ASSERT_EQ(paths_of(got.outcome), expected_paths) << "seed " << seed;
      for (std::size_t a = 1; a < expected.size(); ++a)
        ties += std::get<2>(expected[a]) == std::get<2>(expected[a - 1]);
    }
  }
  EXPECT_GT(ties, 0);
}

// Unreachable tasks (the pocket's 2) are never allocated; no task is in two paths; without a
// cap every reachable task is; each path's logged cost is the sum of its true legs.
TEST(Ssi, AllocatesEachReachableTaskOnce) {
  for (std::uint64_t seed = 11; seed <= 16; ++seed) {
    const RandomWorld w(seed, 4, 30);
    for (const SsiOptions& o : {kMiniSum, kMiniMax}) {
      const Outcome got = run_round(w.in.map, w.agents, w.in.announcement.tasks, o);
      std::multiset<TaskId> seen;
      for (const Assignment& a : got.outcome.assignments) seen.insert(a.tasks.begin(), a.tasks.end());
      GridTestCost cost(w.in.map);
      std::set<TaskId> expected;  // reachable from some agent: never the pocket's first 2
      for (const TaskInfo& t : w.in.announcement.tasks)
        for (const AgentState& a : w.agents)
          if (cost.cost(a.start, t.cell).ok()) expected.insert(t.id);
      EXPECT_FALSE(expected.contains(w.in.announcement.tasks[0].id));
      EXPECT_FALSE(expected.contains(w.in.announcement.tasks[1].id));
      EXPECT_GE(expected.size(), 20u);
      EXPECT_EQ(std::set<TaskId>(seen.begin(), seen.end()), expected) << "seed " << seed;
      EXPECT_EQ(seen.size(), expected.size()) << "seed " << seed;
      double total = 0.0, makespan = 0.0;
      for (std::size_t i = 0; i < w.agents.size(); ++i) {
        const auto& tasks = got.outcome.assignments[i].tasks;
        if (tasks.empty()) continue;
        double c = 0.0;
        Cell at = w.agents[i].start;
        for (TaskId id : tasks) {
          const Cell next = w.in.announcement.tasks[std::size_t(id - 100) / 3].cell;
          c += cost.cost(at, next).cost;
          at = next;
        }
        c += w.agents[i].start_offset;
        EXPECT_NEAR(got.log.agents[i].bids.at(0).cost, c, 1e-9);
        total += c;
        makespan = std::max(makespan, c);
      }
      EXPECT_NEAR(got.outcome.objective, o.objective == SsiObjective::MiniSum ? -total : -makespan, 1e-9);
    }
  }
}

TEST(Ssi, SameInputsSameOutputs) {
  const RandomWorld w(21, 4, 30);
  const Outcome a = run_round(w.in.map, w.agents, w.in.announcement.tasks, kMiniSum);
  const Outcome b = run_round(w.in.map, w.agents, w.in.announcement.tasks, kMiniSum);
  EXPECT_EQ(order_of(a.awards), order_of(b.awards));
  EXPECT_EQ(paths_of(a.outcome), paths_of(b.outcome));
  EXPECT_EQ(a.outcome.objective, b.outcome.objective);
  EXPECT_EQ(a.outcome.columns, b.outcome.columns);
  for (std::size_t i = 0; i < w.agents.size(); ++i) {
    EXPECT_EQ(a.log.agents[i].planner_calls, b.log.agents[i].planner_calls);
    EXPECT_EQ(a.log.agents[i].figures.get("insertions"), b.log.agents[i].figures.get("insertions"));
  }
}

// A second round from the same states gives the same allocation from the warm segment
// caches: fewer searches, as many segments served in all, and the per-round counters
// restart.
TEST(Ssi, SecondRoundReusesSegments) {
  const RandomWorld w(5, 3, 20);
  std::vector<std::unique_ptr<TravelCost>> costs;
  for (std::size_t i = 0; i < w.agents.size(); ++i) costs.push_back(std::make_unique<GridTestCost>(w.in.map));
  SsiAuction auction(std::move(costs), kMiniSum, nullptr);
  RoundLog first, second;
  first.agents.resize(3);
  second.agents.resize(3);
  for (std::size_t i = 0; i < 3; ++i) auction.agent(AgentId(i)).observe(w.agents[i]);
  const RoundOutcome r1 = auction.run_round(w.in.announcement, first);
  for (std::size_t i = 0; i < 3; ++i) auction.agent(AgentId(i)).observe(w.agents[i]);
  const RoundOutcome r2 = auction.run_round(w.in.announcement, second);
  EXPECT_EQ(paths_of(r1), paths_of(r2));
  for (std::size_t i = 0; i < 3; ++i) {
    const AgentRoundLog &a = first.agents[i], &b = second.agents[i];
    EXPECT_GT(a.planner_calls, 0);
    EXPECT_GT(a.expanded_cells, 0);
    EXPECT_GT(a.figures.get("insertions").value_or(0), 0);
    EXPECT_EQ(a.figures.get("insertions"), b.figures.get("insertions"));
    EXPECT_LT(b.planner_calls, a.planner_calls);  // only the agent-to-task costs are planned again
    EXPECT_EQ(b.planner_calls, std::int64_t(w.in.announcement.tasks.size()));
    EXPECT_EQ(a.planner_calls + a.cache_hits, b.planner_calls + b.cache_hits);
  }
}

TEST(Ssi, PollsTheStopToken) {
  const Line line({0, 10}, {2, 3, 9});
  std::atomic<bool> stop{true};
  std::vector<std::unique_ptr<TravelCost>> costs;
  costs.push_back(std::make_unique<GridTestCost>(line.map));
  SsiAuction auction(std::move(costs), kMiniSum, nullptr, StopToken(&stop));
  auction.agent(0).observe(line.agents[0]);
  RoundLog log;
  EXPECT_THROW(auction.run_round(Announcement{0, line.tasks}, log), Interrupted);
}

// The registry builds it from an auction section, one cost model per agent.
TEST(Ssi, RegisteredFactoryReadsItsKeys) {
  const MethodEntry& entry = methods().at("ssi");
  EXPECT_EQ(entry.params.size(), 3u);
  AuctionDef def;
  EXPECT_EQ(ssi_options(def).objective, SsiObjective::MiniSum);
  EXPECT_EQ(ssi_options(def).max_tasks, 0);
  EXPECT_TRUE(ssi_options(def).keep_target);
  def.params["auction.ssi.objective"] = "minimax";
  def.params["auction.ssi.max_tasks"] = "1";
  const Line line({0, 10}, {1, 2, 3, 4, 6});
  MethodContext context;
  context.auction = &def;
  context.agents = 2;
  context.cost_model = [&] { return std::make_unique<GridTestCost>(line.map); };
  const std::unique_ptr<AllocationMethod> method = entry.make(context);
  RoundLog log;
  log.agents.resize(2);
  for (std::size_t i = 0; i < 2; ++i) method->agent(AgentId(i)).observe(line.agents[i]);
  const RoundOutcome o = method->run_round(Announcement{0, line.tasks}, log);
  EXPECT_EQ(paths_of(o), (Paths{{1}, {5}}));
  EXPECT_EQ(o.objective, -4.0);  // minimax: the longer path, agent 1's 4
}

// Scenario text: the keys are read and checked by the loader from the method's schema.
class SsiScenario : public ::testing::Test {
 protected:
  SsiScenario() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mrta_ssi_XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
    io::save_map_png((dir_ / "open.png").string(), GridMap(20, 10));
  }
  ~SsiScenario() override { std::filesystem::remove_all(dir_); }

  std::string source() const { return (dir_ / "s.yaml").string(); }
  std::string error_of(const std::string& auction_line) const {
    try {
      io::load_scenario_text(kBase + auction_line + "\n", source());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  const std::string kBase = "map: {image: open.png}\nagents: [[1.5, 1.5]]\n";
  std::filesystem::path dir_;
};

TEST_F(SsiScenario, ReadsItsKeys) {
  const io::Scenario s =
      io::load_scenario_text(kBase + "auction: {method: ssi, ssi: {objective: minimax, max_tasks: 3}}\n", source());
  EXPECT_EQ(s.def.auction.method, "ssi");
  EXPECT_EQ(ssi_options(s.def.auction).objective, SsiObjective::MiniMax);
  EXPECT_EQ(ssi_options(s.def.auction).max_tasks, 3);
  EXPECT_TRUE(ssi_options(s.def.auction).keep_target);
  const io::Scenario f = io::load_scenario_text(kBase + "auction: {method: ssi, keep_target: false}\n", source());
  EXPECT_FALSE(ssi_options(f.def.auction).keep_target);
  EXPECT_EQ(ssi_options(f.def.auction).objective, SsiObjective::MiniSum);
}

TEST_F(SsiScenario, BadValuesPointAtTheirPlace) {
  EXPECT_EQ(error_of("auction: {method: ssi, ssi: {objective: minmax}}"),
            source() +
                ":3:41: auction.ssi.objective must be one of minisum | minimax, got 'minmax'; did you mean "
                "'minimax'?");
  EXPECT_EQ(error_of("auction: {method: ssi, ssi: {max_tasks: -1}}"),
            source() + ":3:41: auction.ssi.max_tasks must be in 0..100000, got -1");
  EXPECT_EQ(error_of("auction: {method: ssi, keep_target: maybe}"),
            source() + ":3:37: auction.keep_target must be true or false, got 'maybe'");
  EXPECT_THAT(error_of("auction: {method: ssi, ssi: {objectiv: minimax}}"),
              ::testing::StartsWith(source() + ":3:30: unknown key 'auction.ssi.objectiv'; did you mean "
                                               "'auction.ssi.objective'?"));
}

}  // namespace
}  // namespace mrta::allocation
