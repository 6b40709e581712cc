// Candidate tree generation (paper, "Candidate Tree Generation"): shape, node counts, and
// that every node's children are the K_D nearest tasks not yet in its bundle.
#include "mrta/allocation/candidate_tree.hpp"
#include "mrta/allocation/segment_cache.hpp"

#include "bidder_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace mrta::allocation {
namespace {

const std::vector<int> kPaperWidths = {6, 5, 4, 3, 3, 3, 2, 1, 1};

std::vector<TaskInfo> tasks_at(const std::vector<Cell>& cells) {
  std::vector<TaskInfo> tasks;
  for (std::size_t i = 0; i < cells.size(); ++i) tasks.push_back(TaskInfo{TaskId(i), cells[i], centre_of(cells[i])});
  return tasks;
}

std::vector<TaskInfo> fifty_random_tasks() { return test::random_instance(7, 100, 0, 50, 0).announcement.tasks; }

std::vector<std::size_t> nodes_per_depth(const CandidateTree& tree) {
  std::vector<std::size_t> count(std::size_t(tree.depth()) + 1, 0);
  for (const TreeNode& n : tree.nodes()) ++count[std::size_t(n.depth)];
  return count;
}

// 50 open tasks, widths 6,5,4,3,3,3,2,1,1: 6+30+120 = 156 nodes at depth 3,
// +360+1080+3240 = 4836 at depth 6, +3*6480 = 24276 at depth 9.
TEST(CandidateTree, PaperNodeCounts) {
  const auto tasks = fifty_random_tasks();
  CandidateTree tree;
  tree.build(tasks, Vec2(50.0, 50.0), kPaperWidths, 3);
  EXPECT_EQ(tree.candidates(), 156u);
  tree.build(tasks, Vec2(50.0, 50.0), kPaperWidths, 6);
  EXPECT_EQ(tree.candidates(), 4836u);
  tree.build(tasks, Vec2(50.0, 50.0), kPaperWidths, 9);
  EXPECT_EQ(tree.candidates(), 24276u);
  EXPECT_EQ(nodes_per_depth(tree), (std::vector<std::size_t>{1, 6, 30, 120, 360, 1080, 3240, 6480, 6480, 6480}));
}

// Every bundle of the depth-9 tree has distinct tasks, and every node's parent is its
// bundle minus the last task; its Euclidean estimate is the polyline from the root.
TEST(CandidateTree, BundlesHaveNoRepeatedTaskAndEuclideanLength) {
  const auto tasks = fifty_random_tasks();
  const Vec2 root(20.3, 70.8);
  CandidateTree tree;
  tree.build(tasks, root, kPaperWidths, 9);
  const auto& nodes = tree.nodes();
  for (std::int32_t v = 1; v < std::ssize(nodes); ++v) {
    const auto bundle = tree.bundle(v);
    ASSERT_EQ(std::ssize(bundle), nodes[v].depth);
    EXPECT_EQ(std::set<std::int32_t>(bundle.begin(), bundle.end()).size(), bundle.size());
    EXPECT_EQ(nodes[v].first, bundle.front());
    EXPECT_LT(nodes[v].parent, v);
    double length = distance(root, tasks[bundle[0]].position);
    for (std::size_t k = 1; k < bundle.size(); ++k)
      length += distance(tasks[bundle[k - 1]].position, tasks[bundle[k]].position);
    EXPECT_NEAR(nodes[v].euclid, length, 1e-9);
  }
}

// Brute force: the children of each node are the K_D tasks outside its bundle with the
// smallest (distance, id) from the node's task (or from the root), in that order.
TEST(CandidateTree, ChildrenAreTheKNearestOutsideTheBundle) {
  const auto tasks = fifty_random_tasks();
  const Vec2 root(61.0, 12.5);
  CandidateTree tree;
  tree.build(tasks, root, kPaperWidths, 6);
  const auto& nodes = tree.nodes();
  std::vector<std::vector<std::int32_t>> children(nodes.size());
  for (std::int32_t v = 1; v < std::ssize(nodes); ++v) children[std::size_t(nodes[v].parent)].push_back(nodes[v].task);
  for (std::int32_t v = 0; v < std::ssize(nodes); ++v) {
    if (nodes[v].depth == tree.depth()) continue;
    const auto bundle = tree.bundle(v);
    const Vec2 from = v == 0 ? root : tasks[nodes[v].task].position;
    std::vector<std::pair<double, std::int32_t>> rest;
    for (std::int32_t j = 0; j < std::ssize(tasks); ++j) {
      if (std::find(bundle.begin(), bundle.end(), j) == bundle.end())
        rest.emplace_back(distance(from, tasks[j].position), j);
    }
    std::sort(rest.begin(), rest.end());
    std::vector<std::int32_t> expected;
    for (std::size_t k = 0; k < std::min<std::size_t>(rest.size(), std::size_t(kPaperWidths[nodes[v].depth])); ++k) {
      expected.push_back(rest[k].second);
    }
    EXPECT_EQ(children[std::size_t(v)], expected) << "node " << v;
  }
}

// Tasks on a line at x = 1.5, 2.5, 3.5, 10.5 (ids 0..3), root at x = 0.5, widths 2,1, depth 2:
// root -> ids 0, 1; id 0 -> id 1 (distance 1); id 1 -> ids 0 and 2 tie at distance 1, the
// smaller id wins: id 0. Bundles: [0], [0,1], [1], [1,0].
TEST(CandidateTree, TinyLineWithTieBrokenById) {
  const auto tasks = tasks_at({{1, 0}, {2, 0}, {3, 0}, {10, 0}});
  CandidateTree tree;
  tree.build(tasks, Vec2(0.5, 0.5), {2, 1}, 2);
  ASSERT_EQ(tree.candidates(), 4u);
  std::vector<std::vector<std::int32_t>> bundles;
  for (std::int32_t v = 1; v <= 4; ++v) bundles.push_back(tree.bundle(v));
  EXPECT_EQ(bundles, (std::vector<std::vector<std::int32_t>>{{0}, {0, 1}, {1}, {1, 0}}));
  EXPECT_DOUBLE_EQ(tree.nodes()[2].euclid, 2.0);  // 1 to task 0, then 1 to task 1
}

// The same line, widths 2,1, depth 2, keeping the far task id 3 as the current target: the
// root gets a third child [3] with child [3, 2] (nearest to x = 10.5); a kept task already
// among the root's nearest (id 1) changes nothing.
TEST(CandidateTree, KeptTargetBecomesAnExtraRootChild) {
  const auto tasks = tasks_at({{1, 0}, {2, 0}, {3, 0}, {10, 0}});
  CandidateTree tree;
  tree.build(tasks, Vec2(0.5, 0.5), {2, 1}, 2, 3);
  ASSERT_EQ(tree.candidates(), 6u);
  EXPECT_EQ(tree.bundle(5), (std::vector<std::int32_t>{3}));
  EXPECT_EQ(tree.bundle(6), (std::vector<std::int32_t>{3, 2}));
  EXPECT_DOUBLE_EQ(tree.nodes()[5].euclid, 10.0);
  tree.build(tasks, Vec2(0.5, 0.5), {2, 1}, 2, 1);
  EXPECT_EQ(tree.candidates(), 4u);
}

// Three tasks, widths 6,5,4: take what there is, 3 + 3*2 + 6*1 = 15 nodes (all orders).
TEST(CandidateTree, FewerTasksThanWidth) {
  const auto tasks = tasks_at({{1, 1}, {5, 2}, {3, 8}});
  CandidateTree tree;
  tree.build(tasks, Vec2(0.0, 0.0), {6, 5, 4}, 3);
  EXPECT_EQ(tree.candidates(), 15u);
  EXPECT_EQ(nodes_per_depth(tree), (std::vector<std::size_t>{1, 3, 6, 6}));
}

// Widths longer than the depth are truncated; no tasks gives no candidates.
TEST(CandidateTree, DepthTruncatesWidthsAndEmptyPool) {
  const auto tasks = fifty_random_tasks();
  CandidateTree tree;
  tree.build(tasks, Vec2(1.0, 1.0), kPaperWidths, 1);
  EXPECT_EQ(tree.candidates(), 6u);
  EXPECT_EQ(tree.depth(), 1);
  tree.build({}, Vec2(1.0, 1.0), kPaperWidths, 9);
  EXPECT_EQ(tree.candidates(), 0u);
}

// A tree built right after one over the same tasks copies the subtrees of the root children
// the two share: node for node it equals a fresh tree, through roots that move, a kept target
// that comes and goes, widths that change, task sets that change (a task done, one moved) and
// a coupled build in between.
TEST(CandidateTree, ReusedSubtreesEqualAFreshBuild) {
  auto tasks = fifty_random_tasks();
  CandidateTree reused;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  int copied_rounds = 0;
  for (int round = 0; round < 60; ++round) {
    if (round % 9 == 8) tasks.erase(tasks.begin() + static_cast<std::ptrdiff_t>(rng() % tasks.size()));
    if (round % 13 == 12) tasks[rng() % tasks.size()].position += Vec2(0.5, 0.0);
    const std::vector<int> widths = round % 17 == 16 ? std::vector<int>{4, 3, 2, 2} : kPaperWidths;
    const int depth = round % 11 == 10 ? 4 : 6;
    const Vec2 root(coord(rng), coord(rng));
    const std::int32_t keep = round % 3 == 0 ? static_cast<std::int32_t>(rng() % tasks.size()) : -1;
    if (round == 30) {
      test::Instance in = test::random_instance(7, 40, 5, 10, 0);
      test::GridTestCost model(in.map);
      SegmentCache cache(model);
      cache.begin_round(in.agent);
      CostNeighbours order;
      order.reset(in.announcement.tasks, in.agent.position, cache);
      reused.build_by_cost(in.announcement.tasks, in.agent.position, widths, 3, order);
    }
    reused.build(tasks, root, widths, depth, keep);
    CandidateTree fresh;
    fresh.build(tasks, root, widths, depth, keep);
    const auto& a = reused.nodes();
    const auto& b = fresh.nodes();
    ASSERT_EQ(a.size(), b.size()) << "round " << round;
    for (std::size_t v = 0; v < a.size(); ++v) {
      SCOPED_TRACE("round " + std::to_string(round) + ", node " + std::to_string(v));
      ASSERT_EQ(a[v].parent, b[v].parent);
      ASSERT_EQ(a[v].task, b[v].task);
      ASSERT_EQ(a[v].first, b[v].first);
      ASSERT_EQ(a[v].depth, b[v].depth);
      ASSERT_EQ(a[v].edge_euclid, b[v].edge_euclid);  // bit for bit
      ASSERT_EQ(a[v].euclid, b[v].euclid);
    }
    copied_rounds += round % 9 != 8 && round % 13 != 12 && round != 31 ? 1 : 0;
  }
  EXPECT_GT(copied_rounds, 30);
}

}  // namespace
}  // namespace mrta::allocation
