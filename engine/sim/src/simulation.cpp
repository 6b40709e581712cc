#include "mrta/sim/simulation.hpp"

#include "mrta/core/travel_time.hpp"
#include "mrta/physics/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace mrta::sim {

namespace {

constexpr double kArrivedTolerance = 1e-3;  // physics vs planned position, map units (float)
constexpr int kStuckSteps = 3;              // blocked steps before a stuck agent replans
// Seed offset of the deadline stream ("deadline" in ASCII).
constexpr std::uint64_t kDeadlineStream = 0x646561646c696e65ULL;

std::vector<Cell> start_cells(const ScenarioDef& def) {
  std::vector<Cell> cells;
  for (const AgentDef& a : def.agents) cells.push_back(cell_of(a.start));
  return cells;
}

void hash_bytes(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
}

}  // namespace

Announcement make_announcement(std::int64_t time, std::vector<TaskInfo> open) {
  auto by_id = [](const TaskInfo& a, const TaskInfo& b) { return a.id < b.id; };
  std::stable_sort(open.begin(), open.end(), by_id);
  auto same_id = [](const TaskInfo& a, const TaskInfo& b) { return a.id == b.id; };
  open.erase(std::unique(open.begin(), open.end(), same_id), open.end());
  return Announcement{time, std::move(open)};
}

Simulation::Simulation(const ScenarioDef& def, std::uint64_t seed, SimulationParts parts)
    : def_(def),
      seed_(seed),
      parts_(std::move(parts)),
      rng_(seed),
      deadline_rng_(seed ^ kDeadlineStream),
      knowledge_(*parts_.map, parts_.inflated, def.map.agent_radius, def.map.sensing_range, def.agents.size()),
      pool_(knowledge_.world_inflated(), start_cells(def), def.tasks) {
  if (!parts_.method || !parts_.planner_factory)
    throw std::invalid_argument("Simulation: an allocation method and a planner factory are required");
  for (std::size_t i = 0; i < def_.agents.size(); ++i) {
    try {
      parts_.method->agent(static_cast<AgentId>(i));
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("Simulation: the allocation method has no onboard half for agent " +
                                  std::to_string(i));
    }
  }
  // A radius of 0 is a point agent; Box2D needs a disc, so its body is one of a hundredth of a
  // map unit, which meets nothing the point would not.
  constexpr double kPointBody = 0.01;
  physics_ = std::make_unique<physics::PhysicsWorld>(
      *parts_.map, physics::PhysicsDef{std::max(def_.map.agent_radius, kPointBody), def_.map.agent_collisions});
  for (std::size_t i = 0; i < def_.agents.size(); ++i) {
    agents_.emplace_back(static_cast<AgentId>(i), def_.agents[i].start);
    if (def_.agents[i].budget) agents_.back().set_budget(*def_.agents[i].budget);
    physics_->add_agent(def_.agents[i].start);
  }
  for (std::size_t s = 0; s < knowledge_.slots(); ++s) planners_.push_back(parts_.planner_factory(knowledge_.known(s)));
  end_cap_ = def_.mission.max_steps.value_or(MissionDef::kSafetyCapSteps);
  const auto& own = def_.tasks.point_deadlines;
  for (std::size_t i = 0; i < def_.tasks.points.size(); ++i)
    give_deadline(pool_.add(cell_of(def_.tasks.points[i]), 0), i < own.size() ? own[i] : std::nullopt);
  for (int i = 0; i < def_.tasks.initial; ++i)
    if (const auto id = pool_.add_random(rng_, 0)) give_deadline(*id, std::nullopt);
  result_.seed = seed_;
  result_.agents = static_cast<int>(agents_.size());
}

Simulation::~Simulation() = default;

void Simulation::attach(const FrameRequest& request) {
  if (started_) throw std::logic_error("Simulation::attach: attach observers before the first event");
  frames_.push_back(request);
}

RunResult Simulation::run() {
  while (process_next()) {}
  return result();
}

bool Simulation::process_next() {
  if (!started_) {
    started_ = true;
    schedule_step_events(0);
  }
  if (ended_ || queue_.empty()) return false;
  handle(queue_.pop());
  return !ended_;
}

// Phases of one step t, in scheduling order: completions (queued by step t-1), arrival,
// auction round (every `period` steps from t = 0), snapshot, physics step t -> t+1.
void Simulation::schedule_step_events(std::int64_t t) {
  if (t >= end_cap_) {
    if (wants_frame(t)) queue_.schedule(t, EventKind::Snapshot);
    queue_.schedule(t, EventKind::MissionAbort);
    return;
  }
  if (def_.tasks.has_deadlines()) queue_.schedule(t, EventKind::TaskExpiry);
  schedule_map_events(t);
  if (def_.tasks.arrival) queue_.schedule(t, EventKind::TaskArrival);
  if (t % def_.auction.period == 0) queue_.schedule(t, EventKind::AuctionRound);
  if (wants_frame(t)) queue_.schedule(t, EventKind::Snapshot);
  queue_.schedule(t, EventKind::PhysicsStep);
}

void Simulation::handle(const Event& e) {
  time_ = e.time;
  switch (e.kind) {
    case EventKind::TaskArrival:
      on_arrival();
      break;
    case EventKind::AuctionRound:
      on_auction();
      break;
    case EventKind::Snapshot:
      on_snapshot();
      break;
    case EventKind::PhysicsStep:
      on_physics_step();
      break;
    case EventKind::TaskCompletion:
      on_completion(static_cast<TaskId>(e.subject), static_cast<AgentId>(e.actor));
      break;
    case EventKind::MissionAbort:
      on_end(true);
      break;
    case EventKind::TaskExpiry:
      on_expiry();
      break;
    case EventKind::MapEvent:
      on_map_event(static_cast<std::size_t>(e.subject));
      break;
  }
}

void Simulation::on_arrival() {
  const ArrivalDef& a = *def_.tasks.arrival;
  const double draw = rng_.uniform();  // drawn every step so the stream does not depend on the pool
  if (draw < a.probability && pool_.open_count() < a.max_open)
    if (const auto id = pool_.add_random(rng_, time_)) give_deadline(*id, std::nullopt);
}

void Simulation::on_auction() {
  if (mission_done() || pool_.open_count() == 0) return;
  inform_stranded_agents();
  if (round_start_observer_) round_start_observer_(time_);
  RoundRecord record;
  record.time = time_;
  record.announcement = make_announcement(time_, pool_.open_tasks());
  record.log.agents.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    record.log.agents[i].state = agents_[i].private_state();
    parts_.method->agent(static_cast<AgentId>(i)).observe(record.log.agents[i].state);
  }
  record.outcome = parts_.method->run_round(record.announcement, record.log);
  for (const AgentRoundLog& a : record.log.agents) {
    bid_ms_sum_ += a.agent_ms;
    ++bid_calls_;
    result_.planner_calls += a.planner_calls;
    result_.cache_hits += a.cache_hits;
  }
  solve_ms_sum_ += record.log.coordinator_ms;
  for (const Assignment& a : record.outcome.assignments) assign(agents_.at(static_cast<std::size_t>(a.agent)), a.tasks);
  ++result_.rounds;
  result_.solver_fallbacks += record.outcome.fallback ? 1 : 0;
  result_.liveness_rounds += record.outcome.liveness_rule ? 1 : 0;
  if (round_observer_) round_observer_(record);
  if (out_of_budget()) on_end(false);
}

void Simulation::on_snapshot() {
  if (last_frame_ == time_) return;  // two requests for one step draw once
  deliver_frame();
}

void Simulation::on_physics_step() {
  if (mission_done()) {
    on_end(false);
    return;
  }
  move_agents();
  if (knowledge_.pending()) learn({});
  schedule_step_events(time_ + 1);
}

void Simulation::on_completion(TaskId task, AgentId agent) {
  if (!pool_.complete(task, agent, time_)) return;
  agents_.at(static_cast<std::size_t>(agent)).finish_task(task);
  const TaskInfo& info = pool_.record(task).info;
  for (std::size_t i = 0; i < agents_.size(); ++i) parts_.method->agent(static_cast<AgentId>(i)).forget(info);
  for (const auto& planner : planners_) planner->release(info.cell);
}

void Simulation::on_end(bool aborted) {
  ended_ = true;
  result_.aborted = aborted;
  if (has_budgets(def_.agents)) result_.agents_budget_blocked = count_budget_blocked();
  for (const FrameRequest& f : frames_)
    if (f.every > 0 && last_frame_ != time_) {
      deliver_frame();
      break;
    }
  queue_.clear();
}

bool Simulation::mission_done() const {
  if (def_.tasks.arrival) return false;  // a stream never runs dry: only the step limit ends it
  if (pool_.open_count() != pool_.open_unreachable()) return false;
  return pool_.open_count() == 0 || !reopening_event_after(time_);  // a later event may reopen a path
}

bool Simulation::wants_frame(std::int64_t t) const {
  for (const FrameRequest& f : frames_) {
    if (f.every > 0 && t % f.every == 0) return true;
    if (std::find(f.times.begin(), f.times.end(), t) != f.times.end()) return true;
  }
  return false;
}

void Simulation::deliver_frame() {
  const WorldSnapshot snap = snapshot();
  for (const FrameRequest& f : frames_) {
    const bool listed = std::find(f.times.begin(), f.times.end(), time_) != f.times.end();
    const bool periodic = f.every > 0 && (time_ % f.every == 0 || ended_);
    if (f.sink && (listed || periodic)) f.sink->on_frame(snap);
  }
  last_frame_ = time_;
}

void Simulation::assign(AgentMotion& agent, const std::vector<TaskId>& bundle) {
  if (bundle == agent.bundle()) return;  // same bundle: keep the path being followed
  if (bundle.empty()) {
    agent.clear_plan();
    return;
  }
  std::vector<Waypoint> path = route(agent, bundle, planner_for(agent.id()));
  if (path.empty()) {
    agent.clear_plan();
    return;
  }
  agent.set_plan(bundle, std::move(path));
}

// The executed path: the straight step to the start cell's centre, then the grid path
// through the bundle's task cells in order; each task's cell centre is a marked waypoint.
std::vector<Waypoint> Simulation::route(const AgentMotion& agent, const std::vector<TaskId>& bundle,
                                        TravelCost& planner) const {
  const Cell from = agent.start_cell();
  std::vector<Waypoint> path = route_from(from, bundle, planner);
  if (path.empty() || agent.start_offset() <= 0.0) return path;
  path.insert(path.begin(), Waypoint{centre_of(from), -1});
  return path;
}

// The grid path from the centre of `from` through the bundle's task cells in order.
std::vector<Waypoint> Simulation::route_from(Cell from, const std::vector<TaskId>& bundle, TravelCost& planner) const {
  std::vector<Waypoint> path;
  for (TaskId id : bundle) {
    const Cell goal = pool_.record(id).info.cell;
    const PlanResult r = planner.plan(from, goal);
    if (!r.ok()) return {};
    for (std::size_t k = 1; k < r.path.size(); ++k) path.push_back({centre_of(r.path[k]), -1});
    if (r.path.size() <= 1) path.push_back({centre_of(goal), id});
    path.back().task = id;
    from = goal;
  }
  return path;
}

void Simulation::move_agents() {
  std::vector<std::optional<StepPlan>> steps(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentMotion& a = agents_[i];
    if (a.hold_steps() > 0 || a.idle()) {
      a.tick_hold();
      physics_->set_velocity(static_cast<int>(i), Vec2::Zero());
      continue;
    }
    steps[i] = a.plan_step(std::min(kAgentSpeed, a.budget_left().value_or(kAgentSpeed)));
    physics_->set_velocity(static_cast<int>(i), steps[i]->target - a.position());
  }
  physics_->step();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentMotion& a = agents_[i];
    const Vec2 actual = physics_->position(static_cast<int>(i));
    if (!steps[i]) {
      if (distance(actual, a.position()) > kArrivedTolerance)
        a.blocked_at(actual);
      else
        physics_->set_position(static_cast<int>(i), a.position());
      continue;
    }
    if (distance(actual, steps[i]->target) <= kArrivedTolerance) {
      a.commit(*steps[i]);
      physics_->set_position(static_cast<int>(i), steps[i]->target);  // drop float drift
      for (TaskId t : steps[i]->tasks) queue_.schedule(time_ + 1, EventKind::TaskCompletion, t, a.id());
    } else {
      a.blocked_at(actual);
      if (a.stuck_steps() >= kStuckSteps) resolve_stuck(a);
    }
    stop_if_spent(a);
  }
}

// The planning map with every other agent's body on it: the cells whose centres lie closer to
// another agent than two radii plus a cell, so a path through the free cells passes clear of
// them. The cell `own` (where the agent stands) stays free.
std::shared_ptr<GridMap> Simulation::map_around_bodies(const AgentMotion& agent, Cell own) const {
  // The agent's own knowledge of the map (map events it has not learnt of stay unknown).
  auto blocked = std::make_shared<GridMap>(*known_map(agent));
  const double clearance = 2.0 * def_.map.agent_radius + 1.0;
  const int reach = static_cast<int>(std::ceil(clearance));
  for (const AgentMotion& other : agents_) {
    if (other.id() == agent.id()) continue;
    const Cell c = cell_of(other.position());
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (blocked->in_bounds(n) && distance(centre_of(n), other.position()) < clearance)
          blocked->set_blocked(n, true);
      }
  }
  blocked->set_blocked(own, false);
  return blocked;
}

// The planning map as the agent knows it.
std::shared_ptr<const GridMap> Simulation::known_map(const AgentMotion& agent) const {
  return knowledge_.known(knowledge_.slot(static_cast<std::size_t>(agent.id())));
}

// The distance from the agent to the nearest other agent's body centre along the straight
// move from its position to `to` (the smallest over the segment).
double Simulation::clearance_along(const AgentMotion& agent, const Vec2& to) const {
  const Vec2& from = agent.position();
  const Vec2 d = to - from;
  const double len2 = d.squaredNorm();
  double best = std::numeric_limits<double>::infinity();
  for (const AgentMotion& other : agents_) {
    if (other.id() == agent.id()) continue;
    const Vec2& p = other.position();
    const double t = len2 > 0.0 ? std::clamp((p - from).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(from + t * d, p));
  }
  return best;
}

// A blocked agent (agent collisions on) replans its bundle from the cell it stands in, around
// the other agents' bodies. If no such path exists, or its first move runs into a body, the
// agent steps aside instead: to the neighbouring cell, free of bodies and rock (no corner
// cutting), whose centre is farthest from the nearest other body (ties: seeded-random), and
// resumes its bundle from there; with no such cell it holds still for a few seeded-random
// steps. Stepping aside is what breaks the standoff of two agents that each block the
// other's only way: the one that cannot pass makes room.
void Simulation::resolve_stuck(AgentMotion& agent) {
  const double contact = 2.0 * def_.map.agent_radius;
  const Cell at = cell_of(agent.position());
  const std::shared_ptr<GridMap> blocked = map_around_bodies(agent, at);
  const GridMap& known = *known_map(agent);
  auto detour_planner = parts_.planner_factory(blocked);
  ++result_.replans;
  std::vector<Waypoint> path = route_from(at, agent.bundle(), *detour_planner);
  if (!path.empty()) {
    path.insert(path.begin(), Waypoint{centre_of(at), -1});
    if (clearance_along(agent, path[0].point) >= contact && clearance_along(agent, path[1].point) >= contact) {
      agent.set_plan(agent.bundle(), std::move(path));
      return;
    }
  }
  std::vector<Cell> aside;
  double widest = contact;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell n{at.x + dx, at.y + dy};
      if ((dx == 0 && dy == 0) || !blocked->in_bounds(n) || known.blocked(n)) continue;
      if (dx != 0 && dy != 0 && (known.blocked({at.x + dx, at.y}) || known.blocked({at.x, at.y + dy}))) continue;
      const double room = clearance_along(agent, centre_of(n));
      if (room < widest - 1e-9) continue;
      if (room > widest + 1e-9) aside.clear(), widest = room;
      aside.push_back(n);
    }
  if (!aside.empty()) {
    const Cell step = aside[rng_.below(aside.size())];
    std::vector<Waypoint> resumed{{centre_of(step), -1}};
    const std::vector<Waypoint> rest = route_from(step, agent.bundle(), planner_for(agent.id()));
    if (!rest.empty()) {
      resumed.insert(resumed.end(), rest.begin(), rest.end());
      agent.set_plan(agent.bundle(), std::move(resumed));
      ++result_.side_steps;
      return;
    }
  }
  agent.hold(1 + static_cast<int>(rng_.below(4)));
}

// A task's deadline: its own (an explicit point's), else one drawn from tasks.deadline on
// the deadline stream, one draw per task in creation order; steps after its arrival.
void Simulation::give_deadline(TaskId task, std::optional<std::int64_t> own) {
  const std::optional<DeadlineDef>& range = def_.tasks.deadline;
  if (!own && range) {
    const auto span = static_cast<std::uint64_t>(range->max - range->min + 1);
    own = range->min + static_cast<std::int64_t>(deadline_rng_.below(span));
  }
  if (own) pool_.set_deadline(task, pool_.record(task).created + *own);
}

// After this step's completions: an open task whose deadline is this step (or earlier) can
// no longer be completed in time; it leaves the open set, the agents' caches and bundles.
void Simulation::on_expiry() {
  for (TaskId id : pool_.expire_due(time_)) {
    const TaskInfo& info = pool_.record(id).info;
    for (std::size_t i = 0; i < agents_.size(); ++i) parts_.method->agent(static_cast<AgentId>(i)).forget(info);
    for (const auto& planner : planners_) planner->release(info.cell);
    drop_from_bundles(id);
  }
}

// An agent heading through an expired task replans the rest of its bundle without it.
void Simulation::drop_from_bundles(TaskId task) {
  for (AgentMotion& a : agents_) {
    const std::vector<TaskId>& bundle = a.bundle();
    if (std::find(bundle.begin(), bundle.end(), task) == bundle.end()) continue;
    std::vector<TaskId> rest;
    for (TaskId t : bundle)
      if (t != task) rest.push_back(t);
    assign(a, rest);
  }
}

// An agent whose budget is used up stops for good: it bids on nothing that needs travel.
void Simulation::stop_if_spent(AgentMotion& agent) {
  if (agent.spent()) agent.clear_plan();
}

// At the end of a run with budgets: the agents with a budget that are idle while open tasks
// remain that they know a path to, and each of those costs more travel than the agent has
// left (the travel its bidder prices: to the centre of its start cell, then the grid path on
// its map; within the bidders' tolerance). Straight-line distance bounds that travel from
// below, so only the tasks within reach of it are priced until one is affordable; a path to
// any other open task then shows that the agent has reachable work at all.
int Simulation::count_budget_blocked() {
  const std::vector<TaskInfo> open = pool_.open_tasks();
  int blocked = 0;
  for (const AgentMotion& a : agents_) {
    const std::optional<double> left = a.budget_left();
    if (!left || !a.idle() || open.empty()) continue;
    TravelCost& planner = planner_for(a.id());
    bool reachable = false;
    bool affordable = false;
    std::vector<Cell> far;
    for (const TaskInfo& t : open) {
      if (distance(a.position(), centre_of(t.cell)) > *left + kTravelTolerance) {
        far.push_back(t.cell);
        continue;
      }
      const CostResult c = planner.cost(a.start_cell(), t.cell);
      if (!c.ok()) continue;
      reachable = true;
      if (a.start_offset() + c.cost <= *left + kTravelTolerance) {
        affordable = true;
        break;
      }
    }
    for (std::size_t i = 0; !reachable && !affordable && i < far.size(); ++i)
      reachable = planner.cost(a.start_cell(), far[i]).ok();
    if (reachable && !affordable) ++blocked;
  }
  return blocked;
}

// With budgets, a round that leaves every agent idle means no agent can afford (or reach in
// time) any open task, and none ever will: the mission ends. Without an arrival stream only.
bool Simulation::out_of_budget() const {
  if (!has_budgets(def_.agents) || def_.tasks.arrival || ended_) return false;
  return std::all_of(agents_.begin(), agents_.end(), [](const AgentMotion& a) { return a.idle(); });
}

WorldSnapshot Simulation::snapshot() const {
  WorldSnapshot s;
  s.time = time_;
  s.map = &knowledge_.world();
  for (const ChangedCell& c : marks_)
    if (time_ - c.at < def_.render.highlight) s.changed.push_back(c);
  s.open_tasks = pool_.open_tasks();
  s.completed_tasks = pool_.completed_tasks();
  s.expired_tasks = pool_.expired_tasks();
  for (const AgentMotion& a : agents_)
    s.agents.push_back(AgentView{a.id(), a.position(), def_.map.agent_radius, a.remaining_path()});
  return s;
}

RunResult Simulation::result() const {
  RunResult r = result_;
  r.tasks_total = static_cast<int>(pool_.records().size());
  r.tasks_completed = pool_.completed_count();
  r.tasks_unreachable = pool_.open_unreachable();
  r.tasks_missed = pool_.expired_count();
  r.agents_budget_stopped =
      static_cast<int>(std::count_if(agents_.begin(), agents_.end(), [](const AgentMotion& a) { return a.spent(); }));
  r.budget_left = 0.0;
  for (const AgentMotion& a : agents_) r.budget_left += a.budget_left().value_or(0.0);
  r.steps_simulated = time_;
  r.distance_travelled = 0.0;
  for (const AgentMotion& a : agents_) r.distance_travelled += a.travelled();
  r.bid_ms = bid_calls_ > 0 ? bid_ms_sum_ / static_cast<double>(bid_calls_) : 0.0;
  r.solve_ms = r.rounds > 0 ? solve_ms_sum_ / r.rounds : 0.0;
  r.makespan.reset();
  if (pool_.open_count() == pool_.open_unreachable() && !pool_.records().empty()) {
    std::int64_t last = 0;
    for (const TaskRecord& t : pool_.records())
      if (t.completed) last = std::max(last, *t.completed);
    r.makespan = last;
  }
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const AgentMotion& a : agents_) {
    const double xy[2] = {a.position().x(), a.position().y()};
    hash_bytes(h, xy, sizeof xy);
  }
  for (const TaskRecord& t : pool_.records()) {
    const std::int64_t c = t.completed.value_or(-1);
    hash_bytes(h, &c, sizeof c);
    hash_bytes(h, &t.info.cell, sizeof t.info.cell);
    if (t.expired) hash_bytes(h, &*t.expired, sizeof *t.expired);  // absent without deadlines
  }
  r.state_hash = h;
  return r;
}

}  // namespace mrta::sim
