// The central coordinator (paper, "Problem Formulation" stages i and iii; "Centralized
// Optimization" for R_tot): announce, check bids, solve the set packing, map back.
#include "mrta/allocation/coordinator.hpp"

#include "set_packing.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mrta::allocation {

namespace {

/// A bid that passed the checks, with where it came from.
struct ValidBid {
  std::size_t entry = 0;  // index into the AgentBids vector
  int bid = 0;            // index into that entry's bids
  AgentId agent_id = 0;
  int agent = 0;          // dense agent index
  double utility = 0.0;   // R_tot - cost
  std::size_t first = 0;  // its dense task indices: ValidBids::tasks[first, first + size)
  std::size_t size = 0;
};

/// The valid bids of a round, their dense task indices in one array.
struct ValidBids {
  std::vector<ValidBid> bids;
  std::vector<int> tasks;
  const int* begin(const ValidBid& b) const { return tasks.data() + b.first; }
  const int* end(const ValidBid& b) const { return tasks.data() + b.first + b.size; }
};

/// Appends the dense task indices of a bid to `out`; false (and `out` as it was) when the bid
/// must be dropped: no task, a cost that is not finite, a task not announced or repeated.
bool append_dense_tasks(const Bid& bid, const Coordinator& coordinator, std::vector<int>& out) {
  if (bid.tasks.empty() || !std::isfinite(bid.cost)) return false;
  const std::size_t first = out.size();
  const auto drop = [&] {
    out.resize(first);
    return false;
  };
  for (TaskId id : bid.tasks) {
    const int index = coordinator.dense_index(id);
    if (index < 0) return drop();
    out.push_back(index);
  }
  const auto dense = out.begin() + static_cast<std::ptrdiff_t>(first);
  // A repeated task: pairwise for the short bundles bidders send (no allocation), sorted beyond.
  constexpr std::ptrdiff_t kPairwise = 16;
  const std::ptrdiff_t n = out.end() - dense;
  if (n <= kPairwise) {
    for (std::ptrdiff_t i = 1; i < n; ++i)
      if (std::find(dense, dense + i, dense[i]) != dense + i) return drop();
    return true;
  }
  std::vector<int> sorted(dense, out.end());
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return drop();
  return true;
}

/// The valid bids of a round; agents get dense indices by increasing id.
ValidBids collect_bids(const std::vector<AgentBids>& bids, const Coordinator& coordinator, int& agents) {
  std::map<AgentId, int> dense_agent;
  for (const AgentBids& entry : bids) dense_agent.emplace(entry.agent, 0);
  agents = 0;
  for (auto& [id, index] : dense_agent) index = agents++;
  ValidBids valid;
  std::size_t count = 0;
  for (const AgentBids& entry : bids) count += entry.bids.size();
  valid.bids.reserve(count);
  for (std::size_t e = 0; e < bids.size(); ++e) {
    const int agent = dense_agent[bids[e].agent];
    for (std::size_t b = 0; b < bids[e].bids.size(); ++b) {
      const Bid& bid = bids[e].bids[b];
      const std::size_t first = valid.tasks.size();
      if (!append_dense_tasks(bid, coordinator, valid.tasks)) continue;
      const double utility = coordinator.bundle_reward(bid.tasks.size()) - bid.cost;
      valid.bids.push_back(
          ValidBid{e, static_cast<int>(b), bids[e].agent, agent, utility, first, valid.tasks.size() - first});
    }
  }
  return valid;
}

/// The liveness rule's picks for agents without a winner: best utility first (ties: lowest
/// agent id, then lowest bid index), one bid per agent, on tasks no winner or earlier pick
/// holds: every idle agent that can work does.
std::vector<std::size_t> liveness_picks(const ValidBids& valid, const std::vector<std::size_t>& winners, int agents,
                                        int tasks) {
  std::vector<std::size_t> order(valid.bids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const ValidBid& a = valid.bids[x];
    const ValidBid& b = valid.bids[y];
    if (a.utility != b.utility) return a.utility > b.utility;
    return a.agent_id != b.agent_id ? a.agent_id < b.agent_id : a.bid < b.bid;
  });
  std::vector<char> agent_busy(static_cast<std::size_t>(agents), 0), task_taken(static_cast<std::size_t>(tasks), 0);
  const auto take = [&](const ValidBid& v) {
    agent_busy[static_cast<std::size_t>(v.agent)] = 1;
    for (const int* t = valid.begin(v); t != valid.end(v); ++t) task_taken[static_cast<std::size_t>(*t)] = 1;
  };
  for (std::size_t w : winners) take(valid.bids[w]);
  std::vector<std::size_t> picks;
  for (std::size_t i : order) {
    const ValidBid& v = valid.bids[i];
    if (agent_busy[static_cast<std::size_t>(v.agent)]) continue;
    if (std::any_of(valid.begin(v), valid.end(v), [&](int t) { return task_taken[static_cast<std::size_t>(t)]; }))
      continue;
    take(v);
    picks.push_back(i);
  }
  return picks;
}

}  // namespace

SolverDef solver_def(const AuctionDef& def, StopToken stop) {
  return SolverDef{.budget = def.solve_budget, .time_limit_ms = def.solve_time_ms, .gap = def.solve_gap, .stop = stop};
}

Coordinator::Coordinator(const AuctionDef& def, std::unique_ptr<WinnerSolver> solver, StopToken stop)
    : def_(def),
      solver_(solver ? std::move(solver) : make_solver(def.solver, solver_def(def, stop))),
      fallback_(make_solver(fallback_solver(), solver_def(def, stop))) {
  for (std::size_t size = 0; size < kRewardTable; ++size)
    rewards_.push_back(allocation::bundle_reward(def_.reward, def_.alpha, size));
}

Announcement Coordinator::announce(std::int64_t time, const std::vector<TaskInfo>& open) {
  std::vector<TaskInfo> tasks = open;
  auto by_id = [](const TaskInfo& a, const TaskInfo& b) { return a.id < b.id; };
  std::stable_sort(tasks.begin(), tasks.end(), by_id);
  auto same_id = [](const TaskInfo& a, const TaskInfo& b) { return a.id == b.id; };
  tasks.erase(std::unique(tasks.begin(), tasks.end(), same_id), tasks.end());
  const bool changed = !std::equal(tasks.begin(), tasks.end(), last_.tasks.begin(), last_.tasks.end(), same_id);
  if (changed || time < last_.time) unchanged_since_ = time;
  last_.time = time;
  last_.tasks = std::move(tasks);
  // A look-up table when the ids are dense enough (they are numbered as tasks appear).
  dense_of_.clear();
  if (!last_.tasks.empty()) {
    const std::int64_t span = std::int64_t(last_.tasks.back().id) - last_.tasks.front().id + 1;
    if (span <= 8 * std::ssize(last_.tasks) + 4096) {
      dense_of_.assign(static_cast<std::size_t>(span), -1);
      for (std::size_t i = 0; i < last_.tasks.size(); ++i)
        dense_of_[static_cast<std::size_t>(last_.tasks[i].id - last_.tasks.front().id)] = static_cast<std::int32_t>(i);
    }
  }
  return last_;
}

int Coordinator::dense_index(TaskId id) const {
  if (last_.tasks.empty()) return -1;
  if (!dense_of_.empty()) {
    const std::int64_t k = std::int64_t(id) - last_.tasks.front().id;
    return k < 0 || k >= std::ssize(dense_of_) ? -1 : dense_of_[static_cast<std::size_t>(k)];
  }
  const auto it = std::lower_bound(last_.tasks.begin(), last_.tasks.end(), id,
                                   [](const TaskInfo& t, TaskId key) { return t.id < key; });
  return it == last_.tasks.end() || it->id != id ? -1 : static_cast<int>(it - last_.tasks.begin());
}

double Coordinator::bundle_reward(std::size_t size) const {
  if (size < rewards_.size()) return rewards_[size];
  return allocation::bundle_reward(def_.reward, def_.alpha, size);
}

RoundOutcome Coordinator::allocate(const std::vector<AgentBids>& bids) {
  RoundOutcome outcome;
  for (const AgentBids& entry : bids) outcome.assignments.push_back(Assignment{entry.agent, {}, -1});
  WdpProblem problem;
  problem.tasks = static_cast<int>(last_.tasks.size());
  const ValidBids valid = collect_bids(bids, *this, problem.agents);
  std::vector<std::size_t> column_bid;  // column -> index into valid
  for (std::size_t i = 0; i < valid.bids.size(); ++i) {
    const ValidBid& v = valid.bids[i];
    if (v.utility <= 0.0) continue;
    problem.columns.push_back(WdpColumn{v.agent, std::vector<int>(valid.begin(v), valid.end(v)), v.utility});
    column_bid.push_back(i);
  }
  outcome.columns = static_cast<std::int64_t>(problem.columns.size());
  const SolveResult result = solve(problem, outcome);
  std::vector<std::size_t> winners;
  for (int j : result.chosen) winners.push_back(column_bid[static_cast<std::size_t>(j)]);
  // Stalled: the open tasks have not changed for kStallSteps steps, so waiting agents would
  // wait for ever (winners can keep turning between targets when the target is not kept).
  const bool stalled = last_.time - unchanged_since_ >= kStallSteps;
  if (winners.empty() || def_.idle == "work" || stalled) {
    const std::vector<std::size_t> picks = liveness_picks(valid, winners, problem.agents, problem.tasks);
    winners.insert(winners.end(), picks.begin(), picks.end());
    outcome.liveness_rule = !picks.empty();
  }
  for (std::size_t i : winners) {
    const ValidBid& v = valid.bids[i];
    Assignment& a = outcome.assignments[v.entry];
    a.bid = v.bid;
    a.tasks = bids[v.entry].bids[static_cast<std::size_t>(a.bid)].tasks;
    outcome.objective += v.utility;
  }
  return outcome;
}

SolveResult Coordinator::solve(const WdpProblem& problem, RoundOutcome& outcome) {
  SolveResult result = solver_->solve(problem);
  outcome.solver = solver_->name();
  // An answer that is not a packing counts as a failure too: the fallback is exact.
  if (result.status == SolveStatus::Failed || !is_packing(problem, result.chosen)) {
    result = fallback_->solve(problem);
    outcome.solver = fallback_->name();
    outcome.fallback = true;
  }
  outcome.status = result.status;
  outcome.program = RoundOutcome::Program{result.objective, result.bound, relative_gap(result), result.nodes};
  return result;
}

}  // namespace mrta::allocation
