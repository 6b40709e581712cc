#pragma once
// The candidate tree of one agent for one round (paper, "Candidate Tree Generation"): a
// depth-limited, variable-width beam search over task orders by Euclidean distance, or, in
// the coupled tree, by true path cost (docs/method.md).
#include "mrta/allocation/cost_neighbours.hpp"
#include "mrta/allocation/neighbour_table.hpp"
#include "mrta/core/geometry.hpp"
#include "mrta/core/task.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace mrta::allocation {

/// One node of the tree; the candidate bundle is the tasks on the way from the root to it.
struct TreeNode {
  std::int32_t parent = -1;  ///< index of the parent node, -1 for the root
  std::int32_t task = -1;    ///< index into the announced tasks, -1 for the root
  std::int32_t first = -1;   ///< task index of the bundle's first task, -1 for the root
  std::int32_t depth = 0;    ///< bundle size; 0 for the root
  double edge_euclid = 0.0;  ///< Euclidean length of the segment into this node, map units
  double euclid = 0.0;       ///< Euclidean estimate of the whole bundle, map units
};

/// The rooted tree of candidate bundles, nodes in a flat array (node 0 is the root, parents
/// come before their children, depth-first order).
class CandidateTree {
 public:
  /// Builds the tree from the agent at `root` over the open `tasks`: a node at depth D
  /// (1-based) gets the widths[D-1] tasks nearest to its own task (the root: to `root`) that
  /// are not yet in its bundle; expansion stops at `depth`. Needs widths.size() >= depth.
  /// `keep_first` (a task index, or -1) is made a child of the root even when it is not
  /// among the K_1 nearest: the agent's current target stays biddable (docs/method.md).
  void build(const std::vector<TaskInfo>& tasks, const Vec2& root, const std::vector<int>& widths, int depth,
             std::int32_t keep_first = -1);
  /// Consecutive builds over the same tasks (ids and positions) with the same widths reuse the
  /// last build's neighbour table and copy the subtree below every root child that was a root
  /// child then: a subtree depends on its first task and the task set only, so the nodes come
  /// out exactly as a fresh expansion would give them (same order, same values).
  ///
  /// The coupled tree: as build(), but a node's children are the widths[D-1] tasks not yet in
  /// its bundle that are nearest by true path cost from its task's cell (the root: from the
  /// agent), in the order of `order`, which must have been reset() for this round over
  /// `tasks` and `root`. Unreachable tasks are never children.
  void build_by_cost(const std::vector<TaskInfo>& tasks, const Vec2& root, const std::vector<int>& widths, int depth,
                     CostNeighbours& order, std::int32_t keep_first = -1);
  /// All nodes, the root first.
  const std::vector<TreeNode>& nodes() const { return nodes_; }
  /// Number of candidate bundles (every node but the root).
  std::size_t candidates() const { return nodes_.empty() ? 0 : nodes_.size() - 1; }
  /// Depth the tree was built to (the deepest bundle size).
  int depth() const { return depth_; }
  /// Task indices of a node's bundle, in execution order.
  std::vector<std::int32_t> bundle(std::int32_t node) const;

 private:
  void start(const std::vector<TaskInfo>& tasks, const std::vector<int>& widths, int depth);
  void keep_at_root(const std::vector<TaskInfo>& tasks, const Vec2& root, std::int32_t keep_first);
  /// The k-th entry of task index `task`'s neighbour list (null past its end).
  const std::pair<std::int32_t, double>* neighbour(std::int32_t task, std::size_t k);
  void expand(std::int32_t node);
  /// Whether this build's tasks and widths are the last Euclidean build's; remembers them.
  bool same_as_last(const std::vector<TaskInfo>& tasks);
  /// Appends root child `task` (Euclidean segment `length`) and the subtree below it, copied
  /// from the last build's nodes when it had that root child.
  void add_root_child(std::int32_t task, double length, bool reuse);

  std::vector<TreeNode> nodes_;
  const std::vector<TaskInfo>* tasks_ = nullptr;
  NeighbourTable neighbours_;
  CostNeighbours* by_cost_ = nullptr;                       ///< the coupled tree's order; null: Euclidean
  std::vector<std::pair<std::int32_t, double>> root_list_;  ///< the root's children, nearest first
  std::vector<std::uint8_t> in_bundle_;                     ///< membership of the current path
  std::vector<int> widths_;
  int depth_ = 0;
  // The last Euclidean build, for the next one.
  std::vector<TaskInfo> last_tasks_;
  std::vector<int> last_widths_;
  bool last_valid_ = false;
  std::vector<TreeNode> last_nodes_;
  /// Per task index: [begin, end) of its root child's subtree in the nodes, or {-1, -1}.
  std::vector<std::pair<std::int32_t, std::int32_t>> blocks_, last_blocks_;
};

}  // namespace mrta::allocation
