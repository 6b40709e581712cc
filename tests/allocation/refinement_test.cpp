// Best-first refinement (paper, "Bundle Cost Estimation"): the emitted bundles are exactly
// the K_b best of the tree by true utility, found with few planner calls.
#include "mrta/allocation/refinement.hpp"
#include "mrta/allocation/bundle_reward.hpp"

#include "bidder_fixtures.hpp"
#include "mrta/allocation/bidding_rules.hpp"

#include "mrta/io/map_loader.hpp"
#include "mrta/planning/planners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace mrta::allocation {
namespace {

/// True travel and utility of every node, by brute force from one Dijkstra field per task.
struct Oracle {
  std::vector<double> travel;   ///< per node; infinity when a segment is unreachable
  std::vector<double> utility;  ///< per node; -infinity when unreachable
};

Oracle price_every_node(const test::Instance& in, const CandidateTree& tree, const AuctionDef& def) {
  test::GridTestCost fields(in.map);
  const auto& tasks = in.announcement.tasks;
  std::vector<std::vector<double>> from_task;
  for (const TaskInfo& t : tasks) from_task.push_back(fields.field(t.cell));
  const std::vector<double> from_agent = fields.field(in.agent.start);
  Oracle o;
  for (std::int32_t v = 0; v < std::ssize(tree.nodes()); ++v) {
    const auto b = tree.bundle(v);
    double travel = b.empty() ? 0.0 : in.agent.start_offset + from_agent[in.map.index(tasks[b[0]].cell)];
    for (std::size_t k = 1; k < b.size(); ++k) travel += from_task[b[k - 1]][in.map.index(tasks[b[k]].cell)];
    o.travel.push_back(travel);
    const double penalty = b.empty() ? 0.0 : switching_penalty(def, in.agent, tasks[b[0]].id);
    const double u = bundle_reward(def.reward, def.alpha, b.size()) - travel - penalty;
    o.utility.push_back(std::isinf(travel) ? -std::numeric_limits<double>::infinity() : u);
  }
  return o;
}

/// Distinct segments (agent or task -> task) over all nodes of the tree.
std::size_t distinct_segments(const CandidateTree& tree) {
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (const TreeNode& n : tree.nodes()) {
    if (n.parent >= 0) seen.emplace(n.parent == 0 ? -1 : tree.nodes()[n.parent].task, n.task);
  }
  return seen.size();
}

struct OracleCase {
  std::uint64_t seed;
  int tasks;
  int depth;
  int bundles;
  bool target;  ///< give the agent a current target (switching penalty on)
};

// With `warm`, the same refinement and cache first price a round with the agent elsewhere and
// one where it is: the segments of the best bundles are then known before the checked round
// starts, so those nodes start with their true utility (and the queue keeps only the entries
// that can come up).
void check_against_oracle(const test::Instance& in, const OracleCase& c, TravelCost& model, bool warm = false) {
  AuctionDef def;
  def.depth = c.depth;
  def.bundles = c.bundles;
  CandidateTree tree;
  SegmentCache cache(model);
  Refinement refinement;
  if (warm) {  // a round from the last task's cell, then one from where the agent is now
    AgentState elsewhere = in.agent;
    elsewhere.position = in.announcement.tasks.back().position;
    elsewhere.start = in.announcement.tasks.back().cell;
    elsewhere.start_offset = 0.0;
    for (const AgentState* a : {static_cast<const AgentState*>(&elsewhere), &in.agent}) {
      tree.build(in.announcement.tasks, a->position, def.widths, def.depth);
      cache.begin_round(*a);
      refinement.run(tree, in.announcement.tasks, *a, def, cache);
    }
  }
  tree.build(in.announcement.tasks, in.agent.position, def.widths, def.depth);
  cache.begin_round(in.agent);
  const std::int64_t calls_before = cache.planner_calls();
  const auto out = refinement.run(tree, in.announcement.tasks, in.agent, def, cache);

  const Oracle oracle = price_every_node(in, tree, def);
  std::vector<std::pair<double, std::int32_t>> ranked;  // (utility, node) of reachable nodes
  for (std::int32_t v = 1; v < std::ssize(tree.nodes()); ++v) {
    if (!std::isinf(oracle.utility[v])) ranked.emplace_back(oracle.utility[v], v);
  }
  std::sort(ranked.begin(), ranked.end(), [](auto a, auto b) { return a.first > b.first; });
  const std::size_t k = std::min<std::size_t>(ranked.size(), std::size_t(c.bundles));
  ASSERT_EQ(out.size(), k);
  std::set<std::int32_t> emitted;
  for (std::size_t i = 0; i < k; ++i) {
    EXPECT_NEAR(out[i].utility, ranked[i].first, 1e-9) << "rank " << i;  // same sorted utilities
    EXPECT_NEAR(out[i].travel_cost, oracle.travel[out[i].node], 1e-9);
    if (i > 0) {
      EXPECT_LE(out[i].utility, out[i - 1].utility);  // best first
    }
    emitted.insert(out[i].node);
  }
  // Bundles whose utility is clear of the cut-off (no tie with the K-th) must all be emitted.
  const double cut = ranked[k - 1].first;
  for (std::size_t i = 0; i < k; ++i) {
    if (ranked[i].first > cut + 1e-9) {
      EXPECT_TRUE(emitted.count(ranked[i].second)) << "node " << ranked[i].second;
    }
  }
  std::set<std::pair<std::int32_t, std::int32_t>> needed;
  for (const RefinedBundle& r : out) {  // segments of the emitted bundles
    for (std::int32_t v = r.node; v > 0; v = tree.nodes()[v].parent) {
      needed.emplace(tree.nodes()[v].parent == 0 ? -1 : tree.nodes()[tree.nodes()[v].parent].task,
                     tree.nodes()[v].task);
    }
  }
  // Each segment is planned at most once, only a little more than the emitted bundles need
  // (their union of segments is a lower bound for any method), and far less than all of them.
  // (A warm round plans the agent's K_1 first segments up front whatever K_b is.)
  const std::int64_t calls = cache.planner_calls() - calls_before;
  if (!warm) {
    EXPECT_LE(calls * 2, std::int64_t(needed.size()) * 3);
  }
  EXPECT_LT(calls * 4, std::int64_t(distinct_segments(tree)) * 3);
}

// Random 60x60 maps with 14 obstacle blocks and two tasks walled off; the refined bids must
// equal the top-K_b of a brute-force pricing of every tree node.
TEST(Refinement, OracleTopBundlesOnRandomInstances) {
  for (const OracleCase& c :
       {OracleCase{1, 30, 4, 60, false}, OracleCase{2, 30, 5, 200, true}, OracleCase{3, 40, 6, 150, true},
        OracleCase{4, 50, 9, 1500, false}, OracleCase{5, 50, 9, 1500, true}}) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    test::Instance in = test::random_instance(c.seed, 60, 14, c.tasks, 2);
    if (c.target) {
      in.agent.current_target = in.announcement.tasks[5].id;
      in.agent.distance_to_target = 40.0;
    }
    test::GridTestCost model(in.map);
    check_against_oracle(in, c, model);
  }
}

// The same, in a second round with a warm cache (the usual case after the first round), down
// to K_b = 1 and with equal utilities at the cut (a free grid has many equal path costs).
TEST(Refinement, OracleTopBundlesWithAWarmCache) {
  for (const OracleCase& c :
       {OracleCase{6, 30, 4, 1, false}, OracleCase{7, 30, 5, 40, true}, OracleCase{8, 40, 6, 150, true},
        OracleCase{9, 50, 9, 1500, false}, OracleCase{10, 50, 9, 700, true}}) {
    SCOPED_TRACE("seed " + std::to_string(c.seed));
    for (const int blocks : {14, 0}) {
      test::Instance in = test::random_instance(c.seed, 60, blocks, c.tasks, blocks > 0 ? 2 : 0);
      if (c.target) {
        in.agent.current_target = in.announcement.tasks[5].id;
        in.agent.distance_to_target = 40.0;
      }
      test::GridTestCost model(in.map);
      check_against_oracle(in, c, model, true);
    }
  }
}

// The same property with the real "field" backend on map_a (inflated by 0.4): 50 tasks on
// free cells, depth 6, K_b 300, the agent heading elsewhere.
TEST(Refinement, OracleWithFieldBackendOnMapA) {
  test::Instance in =
      test::on_map(inflate(io::load_map_png(std::string(MRTA_SOURCE_DIR) + "/assets/maps/map_a.png"), 0.4), 8, 50);
  in.agent.position += Vec2(0.0, 0.4);
  in.agent.start_offset = 0.4;
  in.agent.current_target = 17;
  in.agent.distance_to_target = 25.0;
  auto field = planning::make_travel_cost("field", std::make_shared<const GridMap>(in.map));
  check_against_oracle(in, OracleCase{0, 50, 6, 300, true}, *field);
}

// Free 10x10 grid, agent at cell (0,0), tasks a = (3,0), b = (0,4); R_t 300, alpha 0.5:
// [a] 300-3 = 297, [b] 300-4 = 296, [a,b] 450-3-(1+3*sqrt2) = 441.757, [b,a] 440.757.
// With K_b = 2 the bids are [a,b] then [b,a].
TEST(Refinement, TinyTwoTaskProblem) {
  test::GridTestCost model(GridMap(10, 10));
  const std::vector<TaskInfo> tasks = {{7, {3, 0}, centre_of({3, 0})}, {9, {0, 4}, centre_of({0, 4})}};
  AgentState self;
  self.start = Cell{0, 0};
  self.position = centre_of(self.start);
  AuctionDef def;
  def.alpha = 0.5;
  def.depth = 2;
  def.bundles = 2;
  CandidateTree tree;
  tree.build(tasks, self.position, {2, 1}, 2);
  SegmentCache cache(model);
  cache.begin_round(self);
  Refinement refinement;
  const auto out = refinement.run(tree, tasks, self, def, cache);
  ASSERT_EQ(out.size(), 2u);
  const double ab = 1.0 + 3.0 * kDiagonalCost;
  EXPECT_EQ(tree.bundle(out[0].node), (std::vector<std::int32_t>{0, 1}));
  EXPECT_NEAR(out[0].utility, 450.0 - 3.0 - ab, 1e-12);
  EXPECT_EQ(tree.bundle(out[1].node), (std::vector<std::int32_t>{1, 0}));
  EXPECT_NEAR(out[1].travel_cost, 4.0 + ab, 1e-12);
}

// A queue larger than the tree: every reachable node comes out; bundles through the walled
// pocket never do.
TEST(Refinement, ExhaustsTreeAndDropsUnreachable) {
  test::Instance in = test::random_instance(11, 40, 6, 12, 3);
  AuctionDef def;
  def.depth = 3;
  def.bundles = 100000;
  CandidateTree tree;
  tree.build(in.announcement.tasks, in.agent.position, def.widths, def.depth);
  test::GridTestCost model(in.map);
  SegmentCache cache(model);
  cache.begin_round(in.agent);
  Refinement refinement;
  const auto out = refinement.run(tree, in.announcement.tasks, in.agent, def, cache);
  std::size_t reachable = 0;
  for (std::int32_t v = 1; v < std::ssize(tree.nodes()); ++v) {
    const auto b = tree.bundle(v);
    reachable += std::none_of(b.begin(), b.end(), [](std::int32_t t) { return t < 3; });
  }
  EXPECT_EQ(out.size(), reachable);
  EXPECT_LT(reachable, tree.candidates());
  for (const RefinedBundle& r : out) {
    for (std::int32_t t : tree.bundle(r.node)) EXPECT_GE(t, 3) << "pocket task in a bid";
  }
}

// R_tot = R_t (1 - alpha^n) / (1 - alpha): 300, 510, 657 for n = 1, 2, 3 at alpha 0.7.
TEST(Refinement, TotalReward) {
  EXPECT_DOUBLE_EQ(bundle_reward(300.0, 0.7, 0), 0.0);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 1), 300.0, 1e-12);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 2), 510.0, 1e-12);
  EXPECT_NEAR(bundle_reward(300.0, 0.7, 3), 657.0, 1e-12);
}

}  // namespace
}  // namespace mrta::allocation
