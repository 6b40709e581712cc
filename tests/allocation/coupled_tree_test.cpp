// The coupled candidate tree (docs/method.md, "Coupled tree"): every node's children are the
// K_D tasks outside its bundle that are nearest by true path cost, checked against a
// brute-force oracle that prices every task from every node; and it prices lazily.
#include "mrta/allocation/candidate_tree.hpp"
#include "mrta/allocation/cost_neighbours.hpp"
#include "mrta/allocation/selective_bidder.hpp"

#include "bidder_fixtures.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"
#include "mrta/io/scenario_loader.hpp"
#include "mrta/planning/planners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

namespace mrta::allocation {
namespace {

/// Exact path cost from every task (row i) and from the agent (last row) to every task.
std::vector<std::vector<double>> all_costs(const test::Instance& in) {
  test::GridTestCost fields(in.map);
  std::vector<std::vector<double>> rows;
  const auto& tasks = in.announcement.tasks;
  for (std::size_t r = 0; r <= tasks.size(); ++r) {
    const std::vector<double> f = fields.field(r < tasks.size() ? tasks[r].cell : in.agent.start);
    const double offset = r < tasks.size() ? 0.0 : in.agent.start_offset;
    std::vector<double>& row = rows.emplace_back();
    for (const TaskInfo& t : tasks) row.push_back(offset + f[in.map.index(t.cell)]);
  }
  return rows;
}

/// Checks every node of `tree` against the oracle: its children, in order, are the
/// min(width, reachable) tasks outside its bundle of least (cost, id); `exact_ties` asks for
/// the order itself, else costs may differ from the oracle's by rounding (1e-9).
void check_children(const test::Instance& in, const CandidateTree& tree, const std::vector<int>& widths,
                    std::int32_t keep_first, bool exact_ties) {
  const auto& tasks = in.announcement.tasks;
  const auto costs = all_costs(in);
  const auto& nodes = tree.nodes();
  std::vector<std::vector<std::int32_t>> children(nodes.size());
  for (std::int32_t v = 1; v < std::ssize(nodes); ++v) children[nodes[v].parent].push_back(nodes[v].task);
  std::size_t checked = 0;
  for (std::int32_t v = 0; v < std::ssize(nodes); ++v) {
    if (nodes[v].depth == tree.depth()) continue;
    const std::vector<std::int32_t> bundle = tree.bundle(v);
    const std::vector<double>& row = costs[v == 0 ? tasks.size() : std::size_t(nodes[v].task)];
    std::vector<std::int32_t> open;
    for (std::int32_t j = 0; j < std::ssize(tasks); ++j)
      if (std::find(bundle.begin(), bundle.end(), j) == bundle.end() && std::isfinite(row[j])) open.push_back(j);
    std::sort(open.begin(), open.end(), [&](std::int32_t a, std::int32_t b) {
      return row[a] != row[b] ? row[a] < row[b] : tasks[a].id < tasks[b].id;
    });
    open.resize(std::min(open.size(), std::size_t(widths[std::size_t(nodes[v].depth)])));
    std::vector<std::int32_t> got = children[v];
    if (v == 0 && keep_first >= 0 && std::find(open.begin(), open.end(), keep_first) == open.end()) {
      ASSERT_FALSE(got.empty());
      EXPECT_EQ(got.back(), keep_first);  // the kept target, an extra root child
      got.pop_back();
    }
    ASSERT_EQ(got.size(), open.size()) << "node " << v;
    if (exact_ties) {
      EXPECT_EQ(got, open) << "node " << v;
    } else {
      for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(row[got[k]], row[open[k]], 1e-9) << "node " << v;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

// The coupled tree of `in` to `depth`, priced on the exact grid test costs.
CandidateTree coupled_tree(const test::Instance& in, const std::vector<int>& widths, int depth,
                           std::int32_t keep_first) {
  test::GridTestCost model(in.map);
  SegmentCache cache(model);
  cache.begin_round(in.agent);
  CostNeighbours order;
  order.reset(in.announcement.tasks, in.agent.position, cache);
  CandidateTree tree;
  tree.build_by_cost(in.announcement.tasks, in.agent.position, widths, depth, order, keep_first);
  return tree;
}

// Random grids with obstacles and a walled pocket (unreachable tasks): every node of the
// coupled tree, against the brute-force oracle, with and without a kept target.
TEST(CoupledTree, ChildrenAreTheTrueNearestOnRandomInstances) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    test::Instance in = test::random_instance(seed, 40, 10, 24, 2);
    Rng rng(seed * 31);
    std::vector<int> widths;
    for (int d = 0; d < 4; ++d) widths.push_back(1 + int(rng.below(4)));
    const std::int32_t keep_first = seed % 2 == 0 ? std::int32_t(rng.below(24)) : -1;
    const CandidateTree tree = coupled_tree(in, widths, 4, keep_first);
    SCOPED_TRACE("seed " + std::to_string(seed));
    check_children(in, tree, widths, keep_first, true);
    for (const TreeNode& n : tree.nodes()) {  // pocket tasks are unreachable: never children
      if (n.task >= 0 && n.task != keep_first) {
        EXPECT_GE(n.task, 2);
      }
    }
  }
}

// Above 256 tasks a row's queue is fed ring by ring from a grid of the tasks instead of
// holding every task: the children are still the true nearest, ties and order included.
TEST(CoupledTree, ChildrenAreTheTrueNearestWithManyTasks) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    test::Instance in = test::random_instance(seed, 70, 25, 300 + int(seed) * 20, 3);
    const std::vector<int> widths = {4, 3, 2};
    const std::int32_t keep_first = seed == 2 ? 17 : -1;
    SCOPED_TRACE("seed " + std::to_string(seed));
    check_children(in, coupled_tree(in, widths, 3, keep_first), widths, keep_first, true);
  }
}

// The maze-like tunnel map C with the real "field" backend: 50 tasks, the paper's widths at
// depth 4; the children are the true nearest, while far fewer segments are priced than the
// oracle's (every task from every expanded node).
TEST(CoupledTree, ChildrenAreTheTrueNearestOnMapC) {
  test::Instance in =
      test::on_map(inflate(io::load_map_png(std::string(MRTA_SOURCE_DIR) + "/assets/maps/map_c.png"), 0.4), 5, 50);
  in.agent.position += Vec2(0.4, 0.0);
  in.agent.start_offset = 0.4;
  const std::vector<int> widths = {6, 5, 4, 3};
  auto field = planning::make_travel_cost("field", std::make_shared<const GridMap>(in.map));
  SegmentCache cache(*field);
  cache.begin_round(in.agent);
  CostNeighbours order;
  order.reset(in.announcement.tasks, in.agent.position, cache);
  CandidateTree tree;
  tree.build_by_cost(in.announcement.tasks, in.agent.position, widths, 4, order, 9);
  check_children(in, tree, widths, 9, false);
  std::set<std::int32_t> rows;
  for (const TreeNode& n : tree.nodes())
    if (n.depth < tree.depth()) rows.insert(n.task);
  const std::int64_t brute_force = std::int64_t(rows.size()) * 50;
  EXPECT_LT(cache.planner_calls() + cache.cache_hits(), brute_force / 2);
}

// The same bids whichever is asked first; in a second round at the same place every
// task-to-task segment of the coupled tree is a cache hit: only the agent's own segments
// (one round long) are planned again.
TEST(CoupledTree, BidderIsWarmInTheSecondRound) {
  const test::Instance in = test::random_instance(21, 60, 14, 50, 2);
  AuctionDef def;
  def.tree = "coupled";
  def.depth = 6;
  SelectiveBidder bidder(def, std::make_unique<test::GridTestCost>(in.map), nullptr);
  const BidSet first = bidder.bid(in.announcement, in.agent);
  const BidSet second = bidder.bid(in.announcement, in.agent);
  ASSERT_FALSE(first.bids.empty());
  ASSERT_EQ(first.bids.size(), second.bids.size());
  for (std::size_t i = 0; i < first.bids.size(); ++i) {
    EXPECT_EQ(first.bids[i].tasks, second.bids[i].tasks);
    EXPECT_EQ(first.bids[i].cost, second.bids[i].cost);
  }
  EXPECT_GT(first.stats.planner_calls, 100);
  EXPECT_GT(second.stats.cache_hits, first.stats.cache_hits);
  // Only from_agent segments are planned again: at most one per announced task.
  EXPECT_LE(second.stats.planner_calls, std::ssize(in.announcement.tasks));
  EXPECT_EQ(second.stats.tree_nodes, first.stats.tree_nodes);
}

// A bid's cost is its true travel: the coupled bundles are priced exactly as the Euclidean
// tree's (the same refinement), so a bundle both trees hold costs the same in both.
TEST(CoupledTree, SharedBundlesCostTheSameInBothTrees) {
  const test::Instance in = test::random_instance(4, 60, 14, 30, 0);
  AuctionDef def;
  def.depth = 3;
  def.bundles = 100000;
  SelectiveBidder euclidean(def, std::make_unique<test::GridTestCost>(in.map), nullptr);
  def.tree = "coupled";
  SelectiveBidder coupled(def, std::make_unique<test::GridTestCost>(in.map), nullptr);
  const BidSet a = euclidean.bid(in.announcement, in.agent);
  const BidSet b = coupled.bid(in.announcement, in.agent);
  std::map<std::vector<TaskId>, double> cost_of;
  for (const Bid& bid : a.bids) cost_of[bid.tasks] = bid.cost;
  std::size_t shared = 0;
  for (const Bid& bid : b.bids) {
    if (const auto it = cost_of.find(bid.tasks); it != cost_of.end()) {
      EXPECT_DOUBLE_EQ(it->second, bid.cost);
      ++shared;
    }
  }
  EXPECT_GT(shared, 0u);
}

// The loader reads auction.tree and auction.keep_target and rejects bad values at their place.
TEST(CoupledTree, ScenarioKeys) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrta_coupled_keys";
  std::filesystem::create_directories(dir);
  io::save_map_png((dir / "open.png").string(), GridMap(20, 10));
  const std::string source = (dir / "s.yaml").string();
  const std::string base = "map: {image: open.png}\nagents: [[1.5, 1.5]]\n";
  const io::Scenario d = io::load_scenario_text(base, source);
  EXPECT_EQ(d.def.auction.tree, "euclidean");
  EXPECT_TRUE(d.def.auction.keep_target);
  const io::Scenario s = io::load_scenario_text(base + "auction: {tree: coupled, keep_target: false}\n", source);
  EXPECT_EQ(s.def.auction.tree, "coupled");
  EXPECT_FALSE(s.def.auction.keep_target);
  const auto error_of = [&](const std::string& line) -> std::string {
    try {
      io::load_scenario_text(base + line + "\n", source);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("auction: {tree: coupld}"),
            source + ":3:17: auction.tree must be one of euclidean | coupled, got 'coupld'; did you mean 'coupled'?");
  EXPECT_EQ(error_of("auction: {keep_target: maybe}"),
            source + ":3:24: auction.keep_target must be true or false, got 'maybe'");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrta::allocation
