#pragma once
// The offline reference problem of a static mission (docs/method.md, "The best plan possible"):
// every task is known at t = 0 and each agent drives one open path from its start through its
// own tasks; a plan's makespan is its longest path. This is the min-max multi-vehicle TSP with
// open paths, on exact path costs. Plain data and the evaluation of plans.
#include "mrta/core/geometry.hpp"
#include "mrta/core/stop_token.hpp"
#include "mrta/core/travel_cost.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace mrta::allocation {

/// Cost of a leg no path joins.
inline constexpr double kNoPath = std::numeric_limits<double>::infinity();

/// Where an agent starts: the cell planning starts from and its distance to that cell's centre.
struct ReferenceStart {
  Cell cell;
  double offset = 0.0;  ///< map units from the agent's position to centre_of(cell)
};

/// Costs of one reference problem: agent-to-task and task-to-task legs, map units
/// (kNoPath where no path joins them). Costs may be asymmetric.
class ReferenceInstance {
 public:
  /// `start_cost[a * tasks + j]` from agent a to task j; `task_cost[i * tasks + j]` from task
  /// i to task j. Throws std::invalid_argument for sizes that do not match, a negative or NaN
  /// cost, or a task that no agent reaches.
  ReferenceInstance(int agents, int tasks, std::vector<double> start_cost, std::vector<double> task_cost);

  /// Number of agents.
  int agents() const { return agents_; }
  /// Number of tasks.
  int tasks() const { return tasks_; }
  /// Cost from agent a's start to task j.
  double start(int a, int j) const {
    return start_cost_[static_cast<std::size_t>(a) * static_cast<std::size_t>(tasks_) + static_cast<std::size_t>(j)];
  }
  /// Cost from task i to task j.
  double between(int i, int j) const {
    return task_cost_[static_cast<std::size_t>(i) * static_cast<std::size_t>(tasks_) + static_cast<std::size_t>(j)];
  }

 private:
  int agents_;
  int tasks_;
  std::vector<double> start_cost_;
  std::vector<double> task_cost_;
};

/// A plan: each agent's tasks in visiting order (routes[a] for agent a).
struct ReferencePlan {
  std::vector<std::vector<int>> routes;
};

/// Path length of agent a driving `route` from its start (0 for an empty route).
double route_length(const ReferenceInstance& instance, int agent, const std::vector<int>& route);
/// The longest route of a plan, map units.
double plan_makespan(const ReferenceInstance& instance, const ReferencePlan& plan);
/// True when the plan visits every task exactly once with one route per agent.
bool plan_is_complete(const ReferenceInstance& instance, const ReferencePlan& plan);

/// A path length as the simulator's step count: an agent moving 1 map unit per step from
/// step 0 completes a task that lies `length` along its path at step ceil(length), and never
/// before step 1 (docs/method.md). A length within 1e-6 of an integer counts as that integer.
std::int64_t length_to_steps(double length);

/// A priced reference problem: the instance over the tasks some agent reaches, and the
/// indices (into the priced cells) of those it kept.
struct PricedReference {
  ReferenceInstance instance;
  std::vector<int> kept;  ///< kept[j]: the input task of instance task j
};

/// Prices every leg with `cost` (the simulator's own planner): agent a to task j costs
/// starts[a].offset + cost(starts[a].cell, tasks[j]); task i to task j costs cost(tasks[i],
/// tasks[j]). Tasks that no agent reaches are left out, as the simulator leaves them out of
/// its makespan. Polls `stop` between tasks.
PricedReference price_reference(const std::vector<ReferenceStart>& starts, const std::vector<Cell>& tasks,
                                TravelCost& cost, StopToken stop = {});

}  // namespace mrta::allocation
