// Rows are the agent (row 0) and the tasks that have children in the tree, columns the tasks
// that appear in it, both numbered in order of first appearance; a node's slot is
// row * columns + column. With over `dense_limit` cells (a tree spread over many tasks) the
// distinct segments are numbered through a hash instead, in order of first appearance.
#include "mrta/allocation/segment_slots.hpp"

namespace mrta::allocation {

void SegmentSlots::assign(const std::vector<TreeNode>& nodes, std::size_t task_count, std::size_t dense_limit) {
  row_.assign(task_count, 0);
  col_.assign(task_count, -1);
  slot_.assign(nodes.size(), -1);
  std::int32_t rows = 1, cols = 0;
  for (std::size_t v = 1; v < nodes.size(); ++v) {
    const TreeNode& n = nodes[v];
    if (col_[static_cast<std::size_t>(n.task)] < 0) col_[static_cast<std::size_t>(n.task)] = cols++;
    if (n.parent > 0) {
      std::int32_t& r = row_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(n.parent)].task)];
      if (r == 0) r = rows++;
    }
  }
  const auto row_of = [&](const TreeNode& n) {
    return n.parent > 0 ? row_[static_cast<std::size_t>(nodes[static_cast<std::size_t>(n.parent)].task)] : 0;
  };
  dense_ = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) <= dense_limit;
  if (dense_) {
    for (std::size_t v = 1; v < nodes.size(); ++v)
      slot_[v] = row_of(nodes[v]) * cols + col_[static_cast<std::size_t>(nodes[v].task)];
    count_ = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    return;
  }
  distinct_.clear();
  distinct_.reserve(nodes.size());
  for (std::size_t v = 1; v < nodes.size(); ++v) {
    const std::uint64_t key = (static_cast<std::uint64_t>(row_of(nodes[v])) << 32) |
                              static_cast<std::uint32_t>(col_[static_cast<std::size_t>(nodes[v].task)]);
    slot_[v] = distinct_.try_emplace(key, static_cast<std::int32_t>(distinct_.size())).first->second;
  }
  count_ = distinct_.size();
}

}  // namespace mrta::allocation
