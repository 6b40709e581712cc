#pragma once
// One run of a scenario: the discrete-event loop that moves agents, raises auction rounds
// every `auction.period` steps, adds tasks, completes them and hands snapshots to observers.
// The engine sees allocation only through the core's AllocationMethod interface and rendering
// only through FrameSink: the app injects both.
#include "mrta/core/allocation_method.hpp"
#include "mrta/core/grid_map.hpp"
#include "mrta/core/rng.hpp"
#include "mrta/core/scenario_def.hpp"
#include "mrta/core/travel_cost.hpp"
#include "mrta/core/world_snapshot.hpp"
#include "mrta/sim/agent.hpp"
#include "mrta/sim/event_queue.hpp"
#include "mrta/sim/map_knowledge.hpp"
#include "mrta/sim/task_pool.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace mrta::physics {
class PhysicsWorld;
}

namespace mrta::sim {

/// Builds the engine's own path planner on a map (the app passes planning::make_travel_cost).
using TravelCostFactory = std::function<std::unique_ptr<TravelCost>(std::shared_ptr<const GridMap>)>;

/// What the app plugs into a Simulation.
struct SimulationParts {
  std::shared_ptr<const GridMap> map;        ///< obstacles as loaded
  std::shared_ptr<const GridMap> inflated;   ///< obstacles grown by the agent radius
  std::unique_ptr<AllocationMethod> method;  ///< an onboard half per agent, in agent order
  TravelCostFactory planner_factory;         ///< for executing assigned bundles
  std::vector<MapChange> map_changes;        ///< resolved map events in time order; none: a static map
};

/// Everything that happened in one allocation round.
struct RoundRecord {
  std::int64_t time = 0;
  Announcement announcement;  ///< the open tasks, by id
  RoundLog log;               ///< per agent (state included) and per round
  RoundOutcome outcome;
};

/// The open tasks at `time` as announced: sorted by id, each once.
Announcement make_announcement(std::int64_t time, std::vector<TaskInfo> open);

/// The outcome of a run.
struct RunResult {
  std::uint64_t seed = 0;
  int agents = 0;
  int tasks_total = 0;
  int tasks_completed = 0;
  int tasks_unreachable = 0;             ///< open at the end and reachable by no agent
  std::optional<std::int64_t> makespan;  ///< step of the last completion when all were done
  std::int64_t steps_simulated = 0;
  bool aborted = false;             ///< stopped by max_steps or the safety cap
  double distance_travelled = 0.0;  ///< all agents, map units
  int rounds = 0;
  double bid_ms = 0.0;    ///< mean time of an agent's onboard half per agent per round
  double solve_ms = 0.0;  ///< mean time of the coordinator side per round
  std::int64_t planner_calls = 0;
  std::int64_t cache_hits = 0;
  int solver_fallbacks = 0;
  int liveness_rounds = 0;
  int replans = 0;                ///< stuck-agent replans (agent collisions on)
  int side_steps = 0;             ///< stuck agents that stepped aside to a free neighbouring cell
  int tasks_missed = 0;           ///< tasks that expired: their deadline passed before completion
  int agents_budget_stopped = 0;  ///< agents that used up their travel budget and stopped
  int agents_budget_blocked = 0;  ///< agents idle at the end with open tasks they can reach but not afford
  double budget_left = 0.0;       ///< travel budget left at the end, summed over the agents that have one
  int map_events = 0;             ///< map events applied
  int agents_pushed = 0;          ///< agents moved out of a cell a map event blocked
  int path_replans = 0;           ///< paths replanned because they crossed a cell known blocked
  int tasks_cut_off = 0;          ///< open tasks a map event made unreachable (each counted once)
  std::uint64_t state_hash = 0;   ///< hash of the final state, for determinism checks
};

/// Which steps a frame sink wants.
struct FrameRequest {
  FrameSink* sink = nullptr;
  std::vector<std::int64_t> times;  ///< explicit steps
  int every = 0;                    ///< also every this many steps and the last one; 0 = off
};

/// A single run. Owns its RNG and its event queue; two can run at once in one process.
class Simulation {
 public:
  Simulation(const ScenarioDef& def, std::uint64_t seed, SimulationParts parts);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds an observer of frames (before the first event is processed).
  void attach(const FrameRequest& request);
  /// Called after every auction round.
  void on_round(std::function<void(const RoundRecord&)> observer) { round_observer_ = std::move(observer); }
  /// Called as an auction round starts, with its step (before the agents bid).
  void on_round_start(std::function<void(std::int64_t)> observer) { round_start_observer_ = std::move(observer); }

  /// Runs until the mission ends; returns the result.
  RunResult run();
  /// Processes one event; false when the mission has ended.
  bool process_next();

  /// Current time (step).
  std::int64_t time() const { return time_; }
  /// The task pool.
  const TaskPool& tasks() const { return pool_; }
  /// The agents' motion states.
  const std::vector<AgentMotion>& agents() const { return agents_; }
  /// The world as observers see it.
  WorldSnapshot snapshot() const;
  /// The result so far.
  RunResult result() const;

 private:
  void schedule_step_events(std::int64_t t);
  void handle(const Event& e);
  void on_arrival();
  void on_auction();
  void on_snapshot();
  void on_physics_step();
  void on_completion(TaskId task, AgentId agent);
  void on_end(bool aborted);
  bool mission_done() const;
  bool wants_frame(std::int64_t t) const;
  void deliver_frame();
  void assign(AgentMotion& agent, const std::vector<TaskId>& bundle);
  std::vector<Waypoint> route(const AgentMotion& agent, const std::vector<TaskId>& bundle, TravelCost& planner) const;
  std::vector<Waypoint> route_from(Cell from, const std::vector<TaskId>& bundle, TravelCost& planner) const;
  std::shared_ptr<GridMap> map_around_bodies(const AgentMotion& agent, Cell own) const;
  double clearance_along(const AgentMotion& agent, const Vec2& to) const;
  std::shared_ptr<const GridMap> known_map(const AgentMotion& agent) const;
  void move_agents();
  void resolve_stuck(AgentMotion& agent);
  // Task deadlines and travel budgets (docs/method.md, "Task deadlines and travel budgets").
  void give_deadline(TaskId task, std::optional<std::int64_t> own);
  void on_expiry();
  void drop_from_bundles(TaskId task);
  void stop_if_spent(AgentMotion& agent);
  int count_budget_blocked();
  bool out_of_budget() const;
  // Map events (map_events.cpp).
  void schedule_map_events(std::int64_t t);
  void on_map_event(std::size_t change);
  std::vector<AgentId> push_buried_agents();
  void learn(const std::vector<AgentId>& reroute_anyway);
  void adopt(const MapKnowledge::Learnt& learnt);
  void inform_stranded_agents();
  bool crosses_known_block(const AgentMotion& agent) const;
  void reroute(AgentMotion& agent);
  bool reopening_event_after(std::int64_t t) const;
  TravelCost& planner_for(AgentId agent);
  void mark_changes(const MapChange& change);

  ScenarioDef def_;
  std::uint64_t seed_;
  SimulationParts parts_;
  Rng rng_;
  Rng deadline_rng_;  ///< deadlines draw from a stream of their own: rng_'s draws stay as they were
  EventQueue queue_;
  MapKnowledge knowledge_;  ///< before pool_: the pool plans on its true planning map
  TaskPool pool_;
  std::vector<AgentMotion> agents_;
  std::unique_ptr<physics::PhysicsWorld> physics_;
  std::vector<std::unique_ptr<TravelCost>> planners_;  ///< the engine's planner per knowledge slot
  std::size_t next_change_ = 0;                        ///< first map change not yet scheduled
  std::vector<char> cut_off_;                          ///< per task: made unreachable by an event
  std::vector<ChangedCell> marks_;                     ///< cells changed by events, for observers
  std::vector<FrameRequest> frames_;
  std::function<void(const RoundRecord&)> round_observer_;
  std::function<void(std::int64_t)> round_start_observer_;
  std::int64_t time_ = 0;
  std::int64_t end_cap_ = 0;
  std::int64_t last_frame_ = -1;
  bool started_ = false;
  bool ended_ = false;
  RunResult result_;
  double bid_ms_sum_ = 0.0;
  double solve_ms_sum_ = 0.0;
  std::int64_t bid_calls_ = 0;
};

}  // namespace mrta::sim
