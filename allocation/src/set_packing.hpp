#pragma once
// Helpers shared by the winner solvers (paper, eq. 1): input checks, task sets as 64-bit
// words so that any number of tasks fits, and a greedy packing used as the first incumbent.
#include "mrta/allocation/winner_solver.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mrta::allocation {

/// Throws std::invalid_argument if a column names an agent or task out of range, repeats a
/// task, or has a non-finite value.
void check_problem(const WdpProblem& problem);

/// Indices of the columns with value > 0, increasing; the others never improve a packing.
std::vector<int> positive_columns(const WdpProblem& problem);

/// Number of 64-bit words that hold a set of `tasks` tasks.
inline int task_words(int tasks) { return (tasks + 63) / 64; }

/// Tasks and agents already used by a partial packing.
class PackingState {
 public:
  /// An empty packing for the instance.
  explicit PackingState(const WdpProblem& problem) : PackingState(problem.agents, problem.tasks) {}
  /// An empty packing for `agents` agents and `tasks` tasks.
  PackingState(int agents, int tasks);
  /// True when the column shares no task and no agent with the packing.
  bool fits(const WdpColumn& column) const { return fits(column.agent, column.tasks); }
  /// Adds the column (which must fit).
  void take(const WdpColumn& column) { take(column.agent, column.tasks); }
  /// True when a bid of `agent` on `tasks` shares no task and no agent with the packing.
  bool fits(int agent, std::span<const int> tasks) const;
  /// Adds a bid of `agent` on `tasks` (which must fit).
  void take(int agent, std::span<const int> tasks);

 private:
  std::vector<std::uint64_t> tasks_;
  std::vector<char> agents_;
};

/// Greedy packing over `candidates`: highest value first (ties: lowest index), taking each
/// column that fits. Returns the chosen column indices, increasing.
std::vector<int> greedy_packing(const WdpProblem& problem, std::vector<int> candidates);

/// True when the chosen columns are distinct, in range, and task- and agent-disjoint.
bool is_packing(const WdpProblem& problem, const std::vector<int>& chosen);

/// Sum of the chosen columns' values, in the order given.
double packing_value(const WdpProblem& problem, const std::vector<int>& chosen);

/// The solvers' tolerances (and Clp's and CBC's) are absolute, fit for values of a unit and
/// more: a round whose values all lie below 1 is solved with them multiplied by the power of
/// two that brings the largest into [1, 2), which is exact in floating point. This factor, 1
/// when the largest value is at least 1 (or none is positive).
double unit_scale(const WdpProblem& problem);

/// `problem` with every value multiplied by `scale`.
WdpProblem scaled_values(const WdpProblem& problem, double scale);

/// The answer to `problem` from an answer to `scaled_values(problem, scale)`.
SolveResult unscaled(const WdpProblem& problem, SolveResult result, double scale);

}  // namespace mrta::allocation
