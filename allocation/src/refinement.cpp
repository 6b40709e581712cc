// Best-first bundle cost estimation (paper, "Bundle Cost Estimation").
//
// Every tree node enters a max-priority queue with an estimated utility
//   R_tot(|b|) - sum over segments (true cost if known, else Euclidean length) - penalty.
// A Euclidean length never exceeds the true path cost, so an estimate bounds the true utility
// from above, and it only falls as segments become known. A popped node whose score is fresh
// and whose segments are all known therefore beats every node still queued: it is emitted.
// A stale node is re-scored and pushed back; a node with an unknown segment gets that one
// segment planned (the one nearest the root, the most shared), then goes back in.
//
// "Known" includes what the segment cache already holds from earlier rounds, loaded before
// the first pop. The K_1 agent-to-task segments are planned up front: each is shared by a
// whole subtree of ~|tree|/K_1 nodes (every bundle needs one), and learning one late would
// re-queue that whole subtree node by node.
#include "mrta/allocation/refinement.hpp"

#include "mrta/allocation/bundle_reward.hpp"

#include "mrta/allocation/bidding_rules.hpp"
#include "quaternary_heap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrta::allocation {
namespace {

constexpr double kUnchecked = std::numeric_limits<double>::quiet_NaN();  ///< cache not asked yet
constexpr double kUnknown = -1.0;  ///< not in the cache: plan it when a bundle needs it
constexpr double kUnreachable = std::numeric_limits<double>::infinity();

}  // namespace

// The queue's order: by score, equal scores pop the smaller node index first (determinism).
// A strict total order on the queued entries (a node is queued at most once at a time), so
// the pops come in one sequence whatever the heap's layout.
bool Refinement::lower(const Entry& a, const Entry& b) {
  return a.score < b.score || (a.score == b.score && a.node > b.node);
}

const std::vector<RefinedBundle>& Refinement::run(const CandidateTree& tree, const std::vector<TaskInfo>& tasks,
                                                  const AgentState& self, const AuctionDef& def, SegmentCache& cache,
                                                  const BidLimits& limits) {
  const auto& nodes = tree.nodes();
  tasks_ = &tasks;
  limits_ = &limits;
  prepare(tree, tasks, self, def, cache);
  const auto order = [](const Entry& a, const Entry& b) { return lower(a, b); };
  heap4::make(queue_, order);
  const auto push = [&](double s, std::int32_t node) { heap4::push(queue_, Entry{s, node}, order); };
  while (!queue_.empty() && std::ssize(out_) < def.bundles) {
    const Entry top = heap4::pop(queue_, order);
    Score s = score(nodes, top.node);
    if (s.unreachable) continue;
    if (s.value < top.score) {
      push(s.value, top.node);
    } else if (s.unknown >= 0) {
      price(nodes, s.unknown, tasks, cache);
      s = score(nodes, top.node);
      if (!s.unreachable) push(s.value, top.node);
    } else {
      out_.push_back(RefinedBundle{top.node, s.travel, penalty_[nodes[top.node].first], s.value});
    }
  }
  return out_;
}

void Refinement::prepare(const CandidateTree& tree, const std::vector<TaskInfo>& tasks, const AgentState& self,
                         const AuctionDef& def, SegmentCache& cache) {
  const auto& nodes = tree.nodes();
  slots_.assign(nodes, tasks.size());
  segments_.assign(slots_.count(), kUnchecked);
  memo_.assign(nodes.size(), kOpen);
  prefix_.resize(nodes.size());
  for (std::int32_t v = 1; v < std::ssize(nodes); ++v) load_known(nodes, v, tasks, cache);
  reward_.clear();
  for (int size = 0; size <= tree.depth(); ++size) reward_.push_back(bundle_reward(def.reward, def.alpha, size));
  penalty_.clear();
  for (const TaskInfo& t : tasks) penalty_.push_back(switching_penalty(def, self, t.id));
  out_.clear();
  queue_.clear();
  queue_.reserve(2 * nodes.size());
  first_scores(nodes);
  drop_never_popped(def.bundles);
}

// A node whose every segment is known keeps its score all round and is emitted when popped.
// With at least K = def.bundles such nodes scoring `cut` or more, they are all popped before
// any entry scoring less than `cut`, and by then the round is over: an entry that starts below
// `cut` is never popped, and leaving it out of the queue changes nothing but the queue's size
// (about a tenth of the tree is left once the cache is warm). `cut` need not be the K-th best
// score, only one that at least K such nodes reach: a histogram of their scores finds it in
// two passes, taking the lowest score in the bucket where the count from the top reaches K.
void Refinement::drop_never_popped(int bundles) {
  if (bundles <= 0 || std::ssize(exact_) < bundles) return;
  const auto [lo_it, hi_it] = std::minmax_element(exact_.begin(), exact_.end());
  const double lo = *lo_it;
  const double width = (*hi_it - lo) / kCutBuckets;
  double cut = lo;
  if (width > 0.0) {
    cut_count_.fill(0);
    cut_least_.fill(std::numeric_limits<double>::infinity());
    for (const double v : exact_) {
      const auto b = std::min<std::size_t>(static_cast<std::size_t>((v - lo) / width), kCutBuckets);
      ++cut_count_[b];
      cut_least_[b] = std::min(cut_least_[b], v);
    }
    std::ptrdiff_t above = 0;
    for (std::size_t b = kCutBuckets + 1; b-- > 0;) {
      above += cut_count_[b];
      if (above >= bundles) {
        cut = cut_least_[b];
        break;
      }
    }
  }
  std::erase_if(queue_, [cut](const Entry& e) { return e.score < cut; });
}

// Every node's first score in one pass from the root outwards (a parent comes before its
// children): a node's travel is its parent's plus its own segment, the very sum score() takes
// from the agent outwards, so each value is bit for bit the one score() gives, and the pass
// leaves the memo score() would leave. A node on a dead path, or past the budget already on
// its lower-bound travel, is not queued: run() would drop it unpriced when it came up.
void Refinement::first_scores(const std::vector<TreeNode>& nodes) {
  travel_.resize(nodes.size());
  path_state_.resize(nodes.size());
  exact_.clear();
  const bool limited = limits_->active();  // no deadline and no budget: every check passes
  travel_[0] = 0.0;
  path_state_[0] = kAllKnown;
  for (std::int32_t v = 1; v < std::ssize(nodes); ++v) {
    const TreeNode& n = nodes[v];
    const PathState above = path_state_[n.parent];
    if (above == kDeadPath) {
      path_state_[v] = kDeadPath;
      continue;
    }
    bool known = above == kAllKnown;
    double travel = travel_[n.parent];
    bool dead = false;
    const double c = segment(v);
    if (!(c >= 0.0)) {  // unchecked (NaN) or unknown
      travel += n.edge_euclid * kLowerBoundScale;
      known = false;
    } else if (std::isinf(c)) {
      dead = true;
    } else {
      travel += c;
    }
    if (!dead && limited && !limits_->in_time((*tasks_)[n.task], travel)) dead = true;
    if (dead) {
      if (known) memo_[v] = kDead;
      path_state_[v] = kDeadPath;
      continue;
    }
    if (known) {
      memo_[v] = kKnown;
      prefix_[v] = travel;
    }
    travel_[v] = travel;
    path_state_[v] = known ? kAllKnown : kSomeUnknown;
    if (limited && !limits_->affordable(travel)) continue;  // the true travel is longer still
    const double value = reward_[n.depth] - travel - penalty_[n.first];
    queue_.push_back(Entry{value, v});
    if (known) exact_.push_back(value);
  }
}

// A node whose path from the root has only known segments keeps its summed travel (or that it
// is dead: a segment unreachable or a deadline missed on the way): known costs never change
// within a round, so a later score starts from the nearest such ancestor. The sum is still
// taken from the agent outwards, one segment at a time, so every bit is as a full walk's.
Refinement::Score Refinement::score(const std::vector<TreeNode>& nodes, std::int32_t node) {
  path_.clear();
  std::int32_t v = node;
  for (; v > 0 && memo_[v] == kOpen; v = nodes[v].parent) path_.push_back(v);
  Score s;
  if (v > 0) {
    if (memo_[v] == kDead) {
      s.unreachable = true;
      return s;
    }
    s.travel = prefix_[v];
  }
  bool known = true;  // every segment from the root to *it is known
  // Summed from the agent outwards, the order in which a bundle is travelled.
  for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
    const double c = segment(*it);
    if (!(c >= 0.0)) {  // unchecked (NaN) or unknown
      s.travel += nodes[*it].edge_euclid * kLowerBoundScale;
      if (s.unknown < 0) s.unknown = *it;
      known = false;
    } else if (std::isinf(c)) {
      if (known) memo_[*it] = kDead;
      s.unreachable = true;
      return s;
    } else {
      s.travel += c;
    }
    // A lower bound that already misses the deadline means the true cost misses it too.
    if (limits_->active() && !limits_->in_time((*tasks_)[nodes[*it].task], s.travel)) {
      if (known) memo_[*it] = kDead;
      s.unreachable = true;
      return s;
    }
    if (known) {
      memo_[*it] = kKnown;
      prefix_[*it] = s.travel;
    }
  }
  if (!limits_->affordable(s.travel)) {
    s.unreachable = true;
    return s;
  }
  const TreeNode& n = nodes[node];
  s.value = reward_[n.depth] - s.travel - penalty_[n.first];
  return s;
}

void Refinement::load_known(const std::vector<TreeNode>& nodes, std::int32_t node, const std::vector<TaskInfo>& tasks,
                            SegmentCache& cache) {
  double& c = segment(node);
  if (!std::isnan(c)) return;
  const TreeNode& n = nodes[node];
  if (n.parent == 0) {
    price(nodes, node, tasks, cache);
    return;
  }
  const auto hit = cache.find_between(tasks[nodes[n.parent].task], tasks[n.task]);
  c = !hit ? kUnknown : hit->ok() ? hit->cost : kUnreachable;
}

void Refinement::price(const std::vector<TreeNode>& nodes, std::int32_t node, const std::vector<TaskInfo>& tasks,
                       SegmentCache& cache) {
  const TreeNode& n = nodes[node];
  const CostResult r =
      n.parent == 0 ? cache.from_agent(tasks[n.task]) : cache.between(tasks[nodes[n.parent].task], tasks[n.task]);
  segment(node) = r.ok() ? r.cost : kUnreachable;
}

double& Refinement::segment(std::int32_t node) { return segments_[static_cast<std::size_t>(slots_[node])]; }

}  // namespace mrta::allocation
