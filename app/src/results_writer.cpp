#include "mrta/app/results_writer.hpp"

#include "mrta/allocation/methods.hpp"
#include "mrta/io/json_writer.hpp"
#include "mrta/io/text_format.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

namespace mrta::app {

namespace {

std::string ms(double v, bool timing) { return timing ? io::format_number(v) : "0"; }

}  // namespace

std::string map_stem(const ScenarioDef& def) { return std::filesystem::path(def.map.image).stem().string(); }

RunsExtras runs_extras(const ScenarioDef& def) {
  return {.limits = def.tasks.has_deadlines() || has_budgets(def.agents),
          .budgets = has_budgets(def.agents),
          .map_events = !def.map.events.empty()};
}

std::string runs_csv_header(RunsExtras extras) {
  return std::string(
             "scenario,map,method,depth,run,seed,agents,tasks_total,tasks_completed,makespan_steps,"
             "steps_simulated,aborted,distance_travelled,rounds,bid_ms,solve_ms,tasks_unreachable,"
             "planner_calls,cache_hits,solver_fallbacks,liveness_rounds,replans,state_hash") +
         (extras.limits ? ",tasks_missed,agents_budget_stopped" : "") +
         (extras.budgets ? ",agents_budget_blocked,budget_left" : "") +
         (extras.map_events ? ",map_events,agents_pushed,path_replans,tasks_cut_off" : "") + "\n";
}

std::string runs_csv_row(const ScenarioDef& def, int run, const sim::RunResult& r, bool timing, RunsExtras extras) {
  // The depth column holds D_T for methods that have a candidate-tree depth.
  const bool has_depth = allocation::methods().at(def.auction.method).has_param("auction.depth");
  std::ostringstream hash;
  hash << std::hex << r.state_hash;
  std::vector<std::string> fields = {
      io::csv_field(def.name),
      io::csv_field(map_stem(def)),
      def.auction.method,
      has_depth ? std::to_string(def.auction.depth) : std::string(),
      std::to_string(run),
      std::to_string(r.seed),
      std::to_string(r.agents),
      std::to_string(r.tasks_total),
      std::to_string(r.tasks_completed),
      r.makespan ? std::to_string(*r.makespan) : std::string(),
      std::to_string(r.steps_simulated),
      r.aborted ? "true" : "false",
      io::format_number(r.distance_travelled),
      std::to_string(r.rounds),
      ms(r.bid_ms, timing),
      ms(r.solve_ms, timing),
      std::to_string(r.tasks_unreachable),
      std::to_string(r.planner_calls),
      std::to_string(r.cache_hits),
      std::to_string(r.solver_fallbacks),
      std::to_string(r.liveness_rounds),
      std::to_string(r.replans),
      hash.str(),
  };
  if (extras.limits) {
    fields.push_back(std::to_string(r.tasks_missed));
    fields.push_back(std::to_string(r.agents_budget_stopped));
  }
  if (extras.budgets) {
    fields.push_back(std::to_string(r.agents_budget_blocked));
    fields.push_back(io::format_number(r.budget_left));
  }
  if (extras.map_events)
    for (int v : {r.map_events, r.agents_pushed, r.path_replans, r.tasks_cut_off}) fields.push_back(std::to_string(v));
  return io::csv_row(fields);
}

std::string tasks_csv_header() {
  return "run,task,x,y,arrival_step,deadline_step,completed_step,agent,expired,unreachable\n";
}

std::string tasks_csv_rows(int run, const sim::TaskPool& pool) {
  auto step = [](const std::optional<std::int64_t>& s) { return s ? std::to_string(*s) : std::string(); };
  std::string out;
  for (const sim::TaskRecord& t : pool.records()) {
    out += io::csv_row({
        std::to_string(run), std::to_string(t.info.id), io::format_number(t.info.position.x()),
        io::format_number(t.info.position.y()), std::to_string(t.created), step(t.info.deadline), step(t.completed),
        t.completed_by ? std::to_string(*t.completed_by) : std::string(), t.expired ? "true" : "false",
        t.reachable ? "false" : "true",  // in no agent's free component of the map
    });
  }
  return out;
}

namespace {

// The method columns of rounds.csv: every column any registered method declares, once, in
// registration order (a column a round's method does not report is left empty).
const std::vector<ColumnSpec>& method_columns() {
  static const std::vector<ColumnSpec> columns = [] {
    std::vector<ColumnSpec> out;
    for (const auto& entry : allocation::methods().entries())
      for (const ColumnSpec& c : entry.columns)
        if (std::none_of(out.begin(), out.end(), [&](const ColumnSpec& o) { return o.name == c.name; }))
          out.push_back(c);
    return out;
  }();
  return columns;
}

std::string figure(const ColumnSpec& c, const Figures& agent, const Figures& round, bool timing) {
  const std::optional<double> v = (c.scope == FigureScope::Agent ? agent : round).get(c.name);
  if (!v) return "";
  if (c.kind == FigureKind::Milliseconds) return ms(*v, timing);
  return std::to_string(static_cast<std::int64_t>(*v));
}

}  // namespace

std::string rounds_csv_header() {
  std::string h =
      "run,time,agent,bids,bid_ms,solve_ms,planner_calls,cache_hits,expanded_cells,assigned_tasks,objective,status,"
      "solver,fallback,liveness,bound,gap,solve_work";
  for (const ColumnSpec& c : method_columns()) h += "," + c.name;
  return h + "\n";
}

std::string rounds_csv_rows(int run, const sim::RoundRecord& round, bool timing) {
  std::string out;
  const std::optional<RoundOutcome::Program>& program = round.outcome.program;
  for (const AgentRoundLog& a : round.log.agents) {
    std::size_t assigned = 0;
    for (const Assignment& as : round.outcome.assignments)
      if (as.agent == a.state.id) assigned = as.tasks.size();
    std::vector<std::string> fields = {
        std::to_string(run),
        std::to_string(round.time),
        std::to_string(a.state.id),
        std::to_string(a.bids.size()),
        ms(a.agent_ms, timing),
        ms(round.log.coordinator_ms, timing),
        std::to_string(a.planner_calls),
        std::to_string(a.cache_hits),
        std::to_string(a.expanded_cells),
        std::to_string(assigned),
        io::format_number(round.outcome.objective),
        to_string(round.outcome.status),
        io::csv_field(round.outcome.solver),
        round.outcome.fallback ? "true" : "false",
        round.outcome.liveness_rule ? "true" : "false",
        program ? io::format_number(program->bound) : std::string(),
        program ? io::format_number(program->gap) : std::string(),
        program ? std::to_string(program->work) : std::string(),
    };
    for (const ColumnSpec& c : method_columns()) fields.push_back(figure(c, a.figures, round.log.figures, timing));
    out += io::csv_row(fields);
  }
  return out;
}

std::string round_json(const ScenarioDef& def, const sim::RoundRecord& round) {
  std::ostringstream out;
  io::JsonWriter j(out, 1);
  j.begin_object().key("time").value(static_cast<std::int64_t>(round.time));
  j.key("params")
      .begin_object()
      .key("reward")
      .value(def.auction.reward)
      .key("alpha")
      .value(def.auction.alpha)
      .end_object();
  j.key("tasks").begin_array();
  for (const TaskInfo& t : round.announcement.tasks)
    j.begin_object().key("id").value(t.id).key("x").value(t.position.x()).key("y").value(t.position.y()).end_object();
  j.end_array().key("agents").begin_array();
  for (const AgentRoundLog& a : round.log.agents) {
    j.begin_object()
        .key("id")
        .value(a.state.id)
        .key("x")
        .value(a.state.position.x())
        .key("y")
        .value(a.state.position.y());
    j.key("current_task");
    if (a.state.current_target)
      j.value(*a.state.current_target);
    else
      j.null();
    // The round's pricing work of this agent (planner calls and segment cache hits).
    j.key("planner_calls").value(a.planner_calls).key("cache_hits").value(a.cache_hits);
    j.end_object();
  }
  j.end_array().key("bids").begin_array();
  std::vector<int> first_bid;  // global index of each agent's first bid
  int index = 0;
  for (const AgentRoundLog& a : round.log.agents) {
    first_bid.push_back(index);
    for (std::size_t b = 0; b < a.bids.size(); ++b, ++index) {
      const Bid& bid = a.bids[b];
      const BidDetail d = b < a.details.size() ? a.details[b] : BidDetail{bid.cost, 0.0};
      const double utility = b < a.utilities.size() ? a.utilities[b] : -bid.cost;
      j.begin_object().key("agent").value(a.state.id).key("tasks").begin_array();
      for (TaskId t : bid.tasks) j.value(t);
      j.end_array().key("travel_cost").value(d.travel_cost).key("penalty").value(d.penalty);
      j.key("reward").value(utility + bid.cost).key("utility").value(utility).end_object();
    }
  }
  j.end_array().key("assignment").begin_array();
  for (const Assignment& as : round.outcome.assignments) {
    if (as.bid < 0) continue;
    for (std::size_t i = 0; i < round.log.agents.size(); ++i)
      if (round.log.agents[i].state.id == as.agent)
        j.begin_object().key("agent").value(as.agent).key("bid").value(first_bid[i] + as.bid).end_object();
  }
  j.end_array().key("objective").value(round.outcome.objective).key("solver").value(round.outcome.solver);
  j.key("status").value(to_string(round.outcome.status));
  if (const auto& p = round.outcome.program) {
    j.key("program").begin_object().key("objective").value(p->objective).key("bound").value(p->bound);
    j.key("gap").value(p->gap).key("work").value(p->work).end_object();
  }
  j.end_object();
  out << "\n";
  return out.str();
}

}  // namespace mrta::app
