// Candidate tree generation (paper, "Bid Generation" / "Candidate Tree Generation", eq. 3):
// the children of a node are the K_D open tasks nearest to it, by Euclidean distance (or, in
// the coupled tree, by true path cost), that are not yet in its partial bundle.
#include "mrta/allocation/candidate_tree.hpp"

#include <algorithm>

namespace mrta::allocation {

void CandidateTree::start(const std::vector<TaskInfo>& tasks, const std::vector<int>& widths, int depth) {
  widths_.assign(widths.begin(), widths.begin() + std::min<std::ptrdiff_t>(depth, std::ssize(widths)));
  depth_ = static_cast<int>(widths_.size());
  tasks_ = &tasks;
  nodes_.clear();
  nodes_.push_back(TreeNode{});
  root_list_.clear();
}

// The current target joins the root's children when it is not among them.
void CandidateTree::keep_at_root(const std::vector<TaskInfo>& tasks, const Vec2& root, std::int32_t keep_first) {
  const bool listed =
      std::any_of(root_list_.begin(), root_list_.end(), [&](const Neighbour& n) { return n.first == keep_first; });
  if (keep_first >= 0 && static_cast<std::size_t>(keep_first) < tasks.size() && !listed)
    root_list_.emplace_back(keep_first, distance(root, tasks[static_cast<std::size_t>(keep_first)].position));
}

void CandidateTree::build(const std::vector<TaskInfo>& tasks, const Vec2& root, const std::vector<int>& widths,
                          int depth, std::int32_t keep_first) {
  // The last build's nodes, for copying subtrees from.
  std::swap(last_nodes_, nodes_);
  std::swap(last_blocks_, blocks_);
  start(tasks, widths, depth);
  by_cost_ = nullptr;
  if (tasks.empty() || depth_ == 0) {
    last_valid_ = false;
    return;
  }

  const bool reuse = same_as_last(tasks);
  if (!reuse) {
    // A node at depth D skips at most its D - 1 other bundle members in its own list, so the
    // first K_{D+1} + D - 1 neighbours always hold its children.
    std::size_t keep = 0;
    for (int d = 1; d < depth_; ++d) keep = std::max<std::size_t>(keep, std::size_t(widths_[d]) + d - 1);
    neighbours_.build(tasks, keep);
  }
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    root_list_.emplace_back(static_cast<std::int32_t>(j), distance(root, tasks[j].position));
  }
  sort_nearest_prefix(root_list_, std::size_t(widths_[0]), tasks);
  keep_at_root(tasks, root, keep_first);
  in_bundle_.assign(tasks.size(), 0);
  blocks_.assign(tasks.size(), {-1, -1});
  // The root's children in expand()'s order, each with its subtree.
  for (const Neighbour& child : root_list_) add_root_child(child.first, child.second, reuse);
  last_valid_ = true;
}

bool CandidateTree::same_as_last(const std::vector<TaskInfo>& tasks) {
  const bool same =
      last_valid_ && last_widths_ == widths_ && last_tasks_.size() == tasks.size() &&
      std::equal(tasks.begin(), tasks.end(), last_tasks_.begin(),
                 [](const TaskInfo& a, const TaskInfo& b) { return a.id == b.id && a.position == b.position; });
  if (!same) {
    last_tasks_ = tasks;
    last_widths_ = widths_;
  }
  return same;
}

void CandidateTree::add_root_child(std::int32_t task, double length, bool reuse) {
  const auto head = static_cast<std::int32_t>(nodes_.size());
  const auto t = static_cast<std::size_t>(task);
  if (reuse && t < last_blocks_.size() && last_blocks_[t].first >= 0) {
    const auto [begin, end] = last_blocks_[t];
    const std::int32_t shift = head - begin;
    for (std::int32_t k = begin; k < end; ++k) {
      TreeNode n = last_nodes_[static_cast<std::size_t>(k)];
      if (k == begin) {
        n.parent = 0;
        n.edge_euclid = length;
        n.euclid = length;  // the root's 0 plus the segment, as expand() sums it
      } else {
        n.parent += shift;
        n.euclid = nodes_[static_cast<std::size_t>(n.parent)].euclid + n.edge_euclid;
      }
      nodes_.push_back(n);
    }
  } else {
    nodes_.push_back(TreeNode{0, task, task, 1, length, length});
    in_bundle_[t] = 1;
    expand(head);
    in_bundle_[t] = 0;
  }
  blocks_[t] = {head, static_cast<std::int32_t>(nodes_.size())};
}

void CandidateTree::build_by_cost(const std::vector<TaskInfo>& tasks, const Vec2& root, const std::vector<int>& widths,
                                  int depth, CostNeighbours& order, std::int32_t keep_first) {
  start(tasks, widths, depth);
  by_cost_ = &order;
  last_valid_ = false;
  if (tasks.empty() || depth_ == 0) return;
  // Row `tasks.size()` of the order is the agent's; the root list keeps Euclidean lengths,
  // like every node's edge_euclid.
  for (std::size_t k = 0; k < std::size_t(widths_[0]); ++k) {
    const Neighbour* n = order.at(tasks.size(), k);
    if (n == nullptr) break;
    root_list_.emplace_back(n->first, distance(root, tasks[static_cast<std::size_t>(n->first)].position));
  }
  keep_at_root(tasks, root, keep_first);
  in_bundle_.assign(tasks.size(), 0);
  expand(0);
}

const Neighbour* CandidateTree::neighbour(std::int32_t task, std::size_t k) {
  if (by_cost_ != nullptr) return by_cost_->at(static_cast<std::size_t>(task), k);
  return k < neighbours_.kept() ? neighbours_.row(static_cast<std::size_t>(task), *tasks_) + k : nullptr;
}

void CandidateTree::expand(std::int32_t node) {
  const TreeNode parent = nodes_[node];
  if (parent.depth == depth_) return;
  // The root's list is already cut to its children (K_1, plus the kept current target).
  const int width = node == 0 ? static_cast<int>(root_list_.size()) : widths_[parent.depth];
  int children = 0;
  for (std::size_t k = 0; children < width; ++k) {
    const Neighbour* next = node == 0 ? (k < root_list_.size() ? &root_list_[k] : nullptr) : neighbour(parent.task, k);
    if (next == nullptr) break;
    const std::int32_t task = next->first;
    if (in_bundle_[task]) continue;
    // The coupled order lists path costs; a node keeps the Euclidean length of its segment.
    const double length = node == 0 || by_cost_ == nullptr
                              ? next->second
                              : distance((*tasks_)[parent.task].position, (*tasks_)[task].position);
    const auto child = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(
        TreeNode{node, task, node == 0 ? task : parent.first, parent.depth + 1, length, parent.euclid + length});
    in_bundle_[task] = 1;
    expand(child);
    in_bundle_[task] = 0;
    ++children;
  }
}

std::vector<std::int32_t> CandidateTree::bundle(std::int32_t node) const {
  std::vector<std::int32_t> tasks;
  for (std::int32_t v = node; v > 0; v = nodes_[v].parent) tasks.push_back(nodes_[v].task);
  std::reverse(tasks.begin(), tasks.end());
  return tasks;
}

}  // namespace mrta::allocation
