#pragma once
// Scenario configuration as plain structs with defaults; units in the comments.
// engine/io fills these from YAML (docs/scenarios.md documents every key).
#include "mrta/core/geometry.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mrta {

/// `map.events[i]`: at step `at` the obstacle map changes (docs/scenarios.md, "Map events").
struct MapEventDef {
  enum class Kind { Image, Block, Clear };
  std::int64_t at = 0;      ///< step of the change, before the end of the mission
  Kind kind = Kind::Block;  ///< a whole new map, or a rectangle of cells turned rock / free
  std::string image;        ///< Image: the map file (same size), resolved against the scenario file
  int x0 = 0, y0 = 0;       ///< Block / Clear: first corner cell, included
  int x1 = 0, y1 = 0;       ///< Block / Clear: opposite corner cell, included
};

/// `map:` the occupancy image and the agents' body.
struct MapDef {
  std::string image;                ///< the map file (PNG or Moving AI .map), resolved against the scenario file
  double agent_radius = 0.4;        ///< agent body radius, map units (px); inflates obstacles
  bool agent_collisions = false;    ///< agent-agent contacts (the paper: point masses, off)
  std::vector<MapEventDef> events;  ///< changes of the map during the mission, any order
  /// `map.sensing`: empty = "global" (every agent learns a change at once); else the range,
  /// map units, within which an agent sees a changed cell's centre.
  std::optional<double> sensing_range;
};

/// One agent: its start position and travel budget.
struct AgentDef {
  Vec2 start = Vec2::Zero();  ///< map units (px)
  /// Travel allowed over the mission, map units; none: unlimited.
  std::optional<double> budget{};
};

/// `tasks.arrival:` a stream of new tasks.
struct ArrivalDef {
  double probability = 0.0;  ///< chance of one new task per step, in [0, 1]
  int max_open = 50;         ///< no arrival while this many tasks are open
};

/// `tasks.deadline:` each task's deadline, in steps after its arrival, drawn uniformly from
/// min..max (both included) on a random stream of its own.
struct DeadlineDef {
  std::int64_t min = 1;  ///< steps, >= 1
  std::int64_t max = 1;  ///< steps, >= min
};

/// `tasks:` where tasks come from.
struct TasksDef {
  int initial = 0;                    ///< tasks drawn at t = 0, uniform on reachable free cells
  std::vector<Vec2> points;           ///< explicit tasks at t = 0, map units
  std::optional<ArrivalDef> arrival;  ///< optional stream of new tasks
  /// How random tasks are placed: "uniform" on reachable free cells, or "wall": free cells
  /// next to an obstacle (inspection points).
  std::string placement = "uniform";
  bool allow_unreachable = false;  ///< keep explicit tasks no agent can reach (never assigned)
  /// Deadlines of the tasks that do not give their own; none: no deadlines.
  std::optional<DeadlineDef> deadline;
  /// Per explicit point, its own deadline in steps after arrival (may be shorter than `points`:
  /// a point past its end has none of its own).
  std::vector<std::optional<std::int64_t>> point_deadlines;
  /// True when some task may have a deadline.
  bool has_deadlines() const {
    if (deadline) return true;
    for (const auto& d : point_deadlines)
      if (d) return true;
    return false;
  }
};

/// `mission:` when a run ends.
struct MissionDef {
  /// Abort at this step; empty = run until all tasks are done (capped at kSafetyCapSteps).
  std::optional<std::int64_t> max_steps;
  /// Steps a run-to-completion mission may take at most before it is marked aborted.
  static constexpr std::int64_t kSafetyCapSteps = 100000;
};

/// Default of `auction.solve_budget` (docs/performance.md: how it was chosen).
inline constexpr std::int64_t kDefaultSolveBudget = 500000;
/// Largest `auction.solve_budget` a scenario may set.
inline constexpr std::int64_t kMaxSolveBudget = 1000000000000;
/// Largest `auction.solve_time_ms` a scenario may set.
inline constexpr double kMaxSolveTimeMs = 1e9;

/// `auction:` the coordinator and the bidders. The plug-ins (method, solver, planner) are
/// named by their registries; an empty name is the registry's default, which the scenario
/// loader writes in, so a loaded scenario always names its plug-ins.
/// The largest R_t a scenario may set: a bundle's value stays far below what the LP solvers
/// of winner determination accept.
inline constexpr double kMaxReward = 1e12;

struct AuctionDef {
  int period = 5;                                         ///< steps between auction rounds
  std::string method;                                     ///< a registered method (`mrtasim methods`)
  double reward = 300.0;                                  ///< R_t, reward per task (cost units = px)
  double alpha = 0.7;                                     ///< diminishing reward factor, in (0, 1)
  std::vector<int> widths = {6, 5, 4, 3, 3, 3, 2, 1, 1};  ///< K_D, candidate tree width per depth
  /// Candidate tree children: "euclidean" = the K_D Euclidean-nearest tasks (the paper's);
  /// "coupled" = the K_D nearest by true path cost, priced lazily (docs/method.md).
  std::string tree = "euclidean";
  int depth = 9;         ///< D_T, candidate tree depth
  int bundles = 1500;    ///< K_b, bundles priced per agent per round
  double beta = 0.5;     ///< switching penalty factor
  double gamma = 0.005;  ///< switching penalty scaling, 1/px
  std::string solver;    ///< a registered winner solver
  /// Work units (search nodes) a winner solver may spend per round before it returns its
  /// incumbent and gap (docs/performance.md: the default and how it was chosen).
  std::int64_t solve_budget = kDefaultSolveBudget;
  /// > 0: also end a round's winner determination after this many ms of wall time. Off by
  /// default: an answer that depends on the machine's speed is not reproducible.
  double solve_time_ms = 0.0;
  /// > 0: a round's winner determination may stop once its relative gap is at most this
  /// (0.01: within 1% of the optimum, proved); 0: prove the optimum within the budget.
  double solve_gap = 0.0;
  std::string planner;  ///< agents' TravelCost: a registered planner
  /// Agents the optimum leaves idle: "work" = take their best leftover bid on free tasks even
  /// at utility <= 0; "wait" = stay idle unless every agent is idle (docs/method.md).
  std::string idle = "work";
  /// The agent's current target is always one of its biddable first tasks, even when it left
  /// the nearest set (docs/method.md); false = only what the nearest set holds.
  bool keep_target = true;
  /// Parameters a method or planner reads under its own keys (`auction.<name>.<key>`, or a
  /// key of its own directly under `auction:`) as normalised text by key path, validated
  /// against its registered schema; absent keys take the schema's default.
  std::map<std::string, std::string> params;
};

/// `render:` what the renderer observes.
struct RenderDef {
  std::vector<std::int64_t> snapshots;  ///< steps at which to write a PNG
  bool video = false;                   ///< write an MP4 of the mission
  int scale = 2;                        ///< output pixels per map pixel
  int every = 1;                        ///< video: one frame every this many steps
  int fps = 30;                         ///< video frame rate
  bool step_counter = true;             ///< draw the step number in a band above the map
  bool legend = false;                  ///< draw a key of the symbols in that band
  int highlight = 150;                  ///< steps a cell changed by a map event stays marked
};

/// True when some agent has a travel budget.
inline bool has_budgets(const std::vector<AgentDef>& agents) {
  for (const AgentDef& a : agents)
    if (a.budget) return true;
  return false;
}

/// A whole scenario.
struct ScenarioDef {
  std::string name;        ///< used for output folders
  std::string source;      ///< the file it was loaded from (for messages)
  std::string paper;       ///< which of the paper's scenarios this file is (s1, s2, s3); empty: none
  std::uint64_t seed = 1;  ///< base seed; run k uses run_seed(seed, k)
  int runs = 1;            ///< runs per invocation
  MapDef map;
  std::vector<AgentDef> agents;
  TasksDef tasks;
  MissionDef mission;
  AuctionDef auction;
  RenderDef render;
};

}  // namespace mrta
