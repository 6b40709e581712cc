#include "set_packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrta::allocation {

namespace {

// `seen[t] == stamp` marks the tasks of the column being checked: no allocation per column.
void check_column(const WdpProblem& problem, const WdpColumn& column, std::size_t index,
                  std::vector<std::size_t>& seen) {
  auto where = [&] { return "winner determination: column " + std::to_string(index); };
  if (column.agent < 0 || column.agent >= problem.agents) {
    throw std::invalid_argument(where() + " names agent " + std::to_string(column.agent) + " of " +
                                std::to_string(problem.agents));
  }
  if (!std::isfinite(column.value)) throw std::invalid_argument(where() + " has a non-finite value");
  for (int t : column.tasks) {
    if (t < 0 || t >= problem.tasks) {
      throw std::invalid_argument(where() + " names a task outside 0.." + std::to_string(problem.tasks - 1));
    }
    if (seen[static_cast<std::size_t>(t)] == index + 1) throw std::invalid_argument(where() + " repeats a task");
    seen[static_cast<std::size_t>(t)] = index + 1;
  }
}

}  // namespace

void check_problem(const WdpProblem& problem) {
  if (problem.agents < 0 || problem.tasks < 0) {
    throw std::invalid_argument("winner determination: negative agent or task count");
  }
  std::vector<std::size_t> seen(static_cast<std::size_t>(problem.tasks), 0);
  for (std::size_t j = 0; j < problem.columns.size(); ++j) check_column(problem, problem.columns[j], j, seen);
}

std::vector<int> positive_columns(const WdpProblem& problem) {
  std::vector<int> out;
  for (std::size_t j = 0; j < problem.columns.size(); ++j) {
    if (problem.columns[j].value > 0.0) out.push_back(static_cast<int>(j));
  }
  return out;
}

PackingState::PackingState(int agents, int tasks)
    : tasks_(static_cast<std::size_t>(task_words(tasks)), 0), agents_(static_cast<std::size_t>(agents), 0) {}

bool PackingState::fits(int agent, std::span<const int> tasks) const {
  if (agents_[static_cast<std::size_t>(agent)]) return false;
  for (int t : tasks) {
    if (tasks_[static_cast<std::size_t>(t / 64)] & (std::uint64_t{1} << (t % 64))) return false;
  }
  return true;
}

void PackingState::take(int agent, std::span<const int> tasks) {
  agents_[static_cast<std::size_t>(agent)] = 1;
  for (int t : tasks) tasks_[static_cast<std::size_t>(t / 64)] |= std::uint64_t{1} << (t % 64);
}

std::vector<int> greedy_packing(const WdpProblem& problem, std::vector<int> candidates) {
  std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) {
    return problem.columns[static_cast<std::size_t>(a)].value > problem.columns[static_cast<std::size_t>(b)].value;
  });
  PackingState state(problem);
  std::vector<int> chosen;
  for (int j : candidates) {
    const WdpColumn& column = problem.columns[static_cast<std::size_t>(j)];
    if (!state.fits(column)) continue;
    state.take(column);
    chosen.push_back(j);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

bool is_packing(const WdpProblem& problem, const std::vector<int>& chosen) {
  PackingState state(problem);
  for (int j : chosen) {
    if (j < 0 || j >= static_cast<int>(problem.columns.size())) return false;
    const WdpColumn& column = problem.columns[static_cast<std::size_t>(j)];
    if (!state.fits(column)) return false;
    state.take(column);
  }
  // A repeated column index with no tasks would pass the task test; the agent test catches it.
  return true;
}

double relative_gap(const SolveResult& result) {
  if (result.status == SolveStatus::Optimal) return 0.0;  // proved, whatever the rounding of the two sums
  if (!std::isfinite(result.bound)) return 1.0;
  if (result.bound <= 0.0) return 0.0;
  return std::clamp((result.bound - result.objective) / result.bound, 0.0, 1.0);
}

bool within_gap(double bound, double objective, double gap) {
  return gap > 0.0 && std::isfinite(bound) && bound - objective <= gap * bound;
}

double packing_value(const WdpProblem& problem, const std::vector<int>& chosen) {
  double sum = 0.0;
  for (int j : chosen) sum += problem.columns[static_cast<std::size_t>(j)].value;
  return sum;
}

double unit_scale(const WdpProblem& problem) {
  double largest = 0.0;
  for (const WdpColumn& c : problem.columns) largest = std::max(largest, c.value);
  if (!(largest > 0.0) || largest >= 1.0) return 1.0;
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest = m 2^exponent, m in [0.5, 1)
  return std::ldexp(1.0, std::min(1 - exponent, 1000));
}

WdpProblem scaled_values(const WdpProblem& problem, double scale) {
  WdpProblem out = problem;
  for (WdpColumn& c : out.columns) c.value *= scale;
  return out;
}

SolveResult unscaled(const WdpProblem& problem, SolveResult result, double scale) {
  result.objective = packing_value(problem, result.chosen);
  result.bound /= scale;
  return result;
}

}  // namespace mrta::allocation
