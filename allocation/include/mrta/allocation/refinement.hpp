#pragma once
// Best-first refinement of candidate bundles (paper, "Bundle Cost Estimation"): rank every
// tree node by an upper bound on its utility and plan only the segments of the bundles that
// reach the top of the queue.
#include "mrta/allocation/bid_limits.hpp"
#include "mrta/allocation/candidate_tree.hpp"
#include "mrta/allocation/segment_cache.hpp"
#include "mrta/allocation/segment_slots.hpp"
#include "mrta/core/scenario_def.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrta::allocation {

/// A bundle whose every segment has a true cost.
struct RefinedBundle {
  std::int32_t node = 0;     ///< tree node of the bundle
  double travel_cost = 0.0;  ///< true path cost from the agent through the tasks in order
  double penalty = 0.0;      ///< switching penalty of its first task
  double utility = 0.0;      ///< R_tot - travel_cost - penalty
};

/// Reusable refinement state of one agent (buffers are kept between rounds).
class Refinement {
 public:
  /// The def.bundles tree bundles of highest true utility, best first (ties by node index).
  /// Bundles with an unreachable segment, or that miss a deadline or the budget of `limits`,
  /// are dropped. Segments come from `cache`, which must have begun the round for `self`.
  const std::vector<RefinedBundle>& run(const CandidateTree& tree, const std::vector<TaskInfo>& tasks,
                                        const AgentState& self, const AuctionDef& def, SegmentCache& cache,
                                        const BidLimits& limits = BidLimits{});

 private:
  /// Current score of a node and the segment to price next, if any.
  struct Score {
    double value = 0.0;         ///< estimated utility (an upper bound on the true one)
    double travel = 0.0;        ///< estimated travel cost
    std::int32_t unknown = -1;  ///< node whose incoming segment is unknown, -1 when all known
    bool unreachable = false;   ///< a segment is unreachable, or a deadline or the budget is missed
  };
  /// One queue entry: a node with the score it was pushed with.
  struct Entry {
    double score = 0.0;
    std::int32_t node = 0;
  };

  void prepare(const CandidateTree& tree, const std::vector<TaskInfo>& tasks, const AgentState& self,
               const AuctionDef& def, SegmentCache& cache);
  void load_known(const std::vector<TreeNode>& nodes, std::int32_t node, const std::vector<TaskInfo>& tasks,
                  SegmentCache& cache);
  static bool lower(const Entry& a, const Entry& b);
  void first_scores(const std::vector<TreeNode>& nodes);
  void drop_never_popped(int bundles);
  Score score(const std::vector<TreeNode>& nodes, std::int32_t node);
  void price(const std::vector<TreeNode>& nodes, std::int32_t node, const std::vector<TaskInfo>& tasks,
             SegmentCache& cache);
  /// The cost of node's incoming segment, as this round knows it.
  double& segment(std::int32_t node);

  /// The round's tasks (for their deadlines) and limits, while run() runs.
  const std::vector<TaskInfo>* tasks_ = nullptr;
  const BidLimits* limits_ = nullptr;
  SegmentSlots slots_;            ///< where each node's segment is kept in segments_
  std::vector<double> segments_;  ///< by slot; < 0 or NaN unknown
  std::vector<double> reward_;    ///< R_tot by bundle size
  std::vector<double> penalty_;   ///< switching penalty by first task index
  /// Per tree node: kKnown when every segment from the root to it is known (prefix_ holds
  /// their sum), kDead when such a path is unreachable or misses a deadline, else kOpen.
  enum Memo : std::uint8_t { kOpen, kKnown, kDead };
  std::vector<std::uint8_t> memo_;
  std::vector<double> prefix_;
  /// first_scores()'s pass: per node, its estimated travel and what its path from the root holds.
  enum PathState : std::uint8_t { kAllKnown, kSomeUnknown, kDeadPath };
  std::vector<double> travel_;
  std::vector<PathState> path_state_;
  std::vector<double> exact_;  ///< first_scores()'s scores of the nodes with every segment known
  static constexpr std::size_t kCutBuckets = 256;
  std::array<std::ptrdiff_t, kCutBuckets + 1> cut_count_{};
  std::array<double, kCutBuckets + 1> cut_least_{};
  std::vector<std::int32_t> path_;
  std::vector<Entry> queue_;
  std::vector<RefinedBundle> out_;
};

}  // namespace mrta::allocation
