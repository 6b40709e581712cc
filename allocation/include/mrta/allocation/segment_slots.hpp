#pragma once
// Where the refinement keeps one round's segment costs: one slot per distinct segment of the
// candidate tree, so that its memory follows the tree's size, not the square of the task count.
#include "mrta/allocation/candidate_tree.hpp"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mrta::allocation {

/// Numbers the segments of a candidate tree: a node's segment runs from its parent's task (or
/// from the agent, for a first task) to its own task, and two nodes share a slot exactly when
/// they share a segment. The slots are a table over the tasks the tree uses (agent and parent
/// tasks by node tasks) while that table stays within `dense_limit` entries, else a hash of the
/// distinct segments: storage O(tree nodes) either way, whatever the number of tasks.
class SegmentSlots {
 public:
  /// Entries of the table form allowed by default: 16 per tree node plus 65 536.
  static std::size_t default_limit(std::size_t nodes) { return 16 * nodes + 65536; }

  /// Numbers the segments of `nodes` (node 0 is the root) over `task_count` announced tasks.
  void assign(const std::vector<TreeNode>& nodes, std::size_t task_count, std::size_t dense_limit);
  void assign(const std::vector<TreeNode>& nodes, std::size_t task_count) {
    assign(nodes, task_count, default_limit(nodes.size()));
  }
  /// The slot of node `v`'s segment (v >= 1), in [0, count()).
  std::int32_t operator[](std::int32_t v) const { return slot_[static_cast<std::size_t>(v)]; }
  /// Slots to allocate: at least the number of distinct segments.
  std::size_t count() const { return count_; }
  /// True when the table form is in use (false: the hash).
  bool dense() const { return dense_; }

 private:
  std::vector<std::int32_t> slot_;
  std::vector<std::int32_t> row_;  ///< by task index: 1 + its row, 0 when not a parent
  std::vector<std::int32_t> col_;  ///< by task index: its column, -1 when not in the tree
  std::unordered_map<std::uint64_t, std::int32_t> distinct_;
  std::size_t count_ = 0;
  bool dense_ = true;
};

}  // namespace mrta::allocation
