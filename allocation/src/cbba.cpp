#include "mrta/allocation/cbba.hpp"

#include "mrta/allocation/bidding_rules.hpp"
#include "mrta/allocation/bundle_reward.hpp"
#include "mrta/allocation/cbba_comm_graph.hpp"
#include "mrta/allocation/sealed_bid_auction.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrta::allocation {

Cbba::Cbba(CbbaOptions options, std::vector<std::unique_ptr<CbbaAgent>> agents, StageClock* clock, StopToken stop,
           int threads)
    : options_(options), agents_(std::move(agents)), clock_(clock), stop_(stop), pool_(threads) {
  for (const auto& a : agents_)
    if (!a) throw std::invalid_argument("Cbba: an agent is null");
}

AgentSide& Cbba::agent(AgentId agent) { return *agents_.at(static_cast<std::size_t>(agent)); }

namespace {

bool same_table(const CbbaMessage& a, const CbbaMessage& b) { return a.bids == b.bids && a.winners == b.winners; }

}  // namespace

RoundOutcome Cbba::run_round(const Announcement& announcement, RoundLog& log) {
  const std::size_t n = agents_.size();
  double coordinator_ms = 0.0;
  pool_.for_each(n, [&](std::size_t i) { agents_[i]->begin_round(announcement); });

  double t0 = now();
  // The one use of true positions outside the onboard halves: who is in radio range.
  CommGraph graph = CommGraph::complete(n);
  if (options_.comm_range > 0.0) {
    std::vector<Vec2> positions;
    for (std::size_t i = 0; i < n; ++i) positions.push_back(log.agents.at(i).state.position);
    graph = CommGraph::within_range(positions, options_.comm_range);
  }
  const std::size_t quiet_needed = graph.diameter() + 1;
  std::vector<CbbaMessage> previous(n);
  for (std::size_t i = 0; i < n; ++i)
    previous[i] = CbbaMessage{static_cast<AgentId>(i),
                              std::vector<double>(announcement.tasks.size(), 0.0),
                              std::vector<AgentId>(announcement.tasks.size(), kNoWinner),
                              {}};
  coordinator_ms += now() - t0;

  std::int64_t iterations = 0, messages = 0;
  std::size_t quiet = 0;
  converged_ = false;
  std::vector<CbbaMessage> sent(n);
  std::vector<std::vector<const CbbaMessage*>> inbox(n);
  for (std::int64_t t = 1; t <= options_.max_iterations; ++t) {
    stop_.throw_if_requested();
    iterations = t;
    // Each agent builds its bundle from its own state and tables, all at once.
    pool_.for_each(n, [&](std::size_t i) {
      stop_.throw_if_requested();
      agents_[i]->build_bundle();
      sent[i] = agents_[i]->message(t);
    });
    t0 = now();
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) changed = changed || !same_table(sent[i], previous[i]);
    quiet = changed ? 0 : quiet + 1;
    coordinator_ms += now() - t0;
    if (quiet >= quiet_needed) {
      converged_ = true;
      break;
    }
    if (t == options_.max_iterations) break;
    // Delivery: every agent reads the messages its neighbours sent (read only) into its own
    // tables, all at once.
    t0 = now();
    for (std::size_t i = 0; i < n; ++i) {
      inbox[i].clear();
      for (std::size_t k : graph.neighbours(i)) inbox[i].push_back(&sent[k]);
      messages += static_cast<std::int64_t>(inbox[i].size());
    }
    coordinator_ms += now() - t0;
    pool_.for_each(n, [&](std::size_t i) { agents_[i]->receive(inbox[i], t); });
    std::swap(previous, sent);
  }

  // Conflict-freedom: a task in two paths stays with the higher bid (ties: lower agent id).
  t0 = now();
  std::vector<Bid> paths(n);
  std::vector<std::vector<double>> bids(n);
  for (std::size_t i = 0; i < n; ++i) {
    paths[i] = agents_[i]->path_bid();
    bids[i] = agents_[i]->path_bids();
  }
  std::int64_t conflicts = 0;
  for (const TaskInfo& task : announcement.tasks) {
    std::size_t keeper = n;
    double keeper_bid = 0.0;
    std::vector<std::size_t> holders;
    for (std::size_t i = 0; i < n; ++i) {
      const auto it = std::find(paths[i].tasks.begin(), paths[i].tasks.end(), task.id);
      if (it == paths[i].tasks.end()) continue;
      holders.push_back(i);
      const double y = bids[i][static_cast<std::size_t>(it - paths[i].tasks.begin())];
      if (keeper == n || outbids(y, static_cast<AgentId>(i), keeper_bid, static_cast<AgentId>(keeper))) {
        keeper = i;
        keeper_bid = y;
      }
    }
    for (std::size_t i : holders) {
      if (i == keeper) continue;
      agents_[i]->drop(task.id);
      ++conflicts;
    }
  }
  coordinator_ms += now() - t0;

  RoundOutcome outcome;
  outcome.status = SolveStatus::Feasible;
  outcome.solver = "cbba";
  for (std::size_t i = 0; i < n; ++i) {
    AgentRoundLog& a = log.agents.at(i);
    const Bid path = agents_[i]->path_bid();
    const std::vector<double> own = agents_[i]->path_bids();
    Assignment as{static_cast<AgentId>(i), path.tasks, -1};
    if (!path.tasks.empty()) {
      as.bid = 0;
      for (double y : own) outcome.objective += y;
      if (*std::max_element(own.begin(), own.end()) <= 0.0) outcome.liveness_rule = true;
      a.bids.push_back(path);
      a.details.push_back(BidDetail{path.cost, 0.0});
      a.utilities.push_back(bundle_reward(options_.scoring.reward, options_.scoring.alpha, path.tasks.size()) -
                            path.cost);
    }
    outcome.assignments.push_back(std::move(as));
    const CbbaAgentStats st = agents_[i]->stats();
    a.agent_ms = st.agent_ms;
    a.planner_calls = st.planner_calls;
    a.cache_hits = st.cache_hits;
    a.expanded_cells = st.expanded_cells;
    a.figures.set("bundle_ms", st.bundle_ms);
  }
  log.coordinator_ms = coordinator_ms;
  log.figures.set("iterations", static_cast<double>(iterations));
  log.figures.set("messages", static_cast<double>(messages));
  log.figures.set("conflicts", static_cast<double>(conflicts));
  return outcome;
}

std::vector<ColumnSpec> Cbba::columns() {
  return {
      {"bundle_ms", FigureKind::Milliseconds, FigureScope::Agent,
       "bundle construction time of the agent over the round"},
      {"iterations", FigureKind::Count, FigureScope::Round, "consensus iterations of the round"},
      {"messages", FigureKind::Count, FigureScope::Round, "agent-to-agent consensus messages sent"},
      {"conflicts", FigureKind::Count, FigureScope::Round, "tasks removed from a second path after consensus"},
  };
}

MethodEntry cbba_method_entry() {
  MethodEntry e;
  e.name = "cbba";
  e.description = "Consensus-Based Bundle Algorithm: greedy bundles and consensus on winning bids";
  e.params = {
      {"auction.cbba.max_bundle", ParamType::Integer, "5", 1, 100, {}, "tasks per agent bundle at most"},
      {"auction.cbba.comm_range",
       ParamType::Real,
       "0",
       0.0,
       1e300,
       {},
       "agents within this range (map units) hear each other; 0: everyone hears everyone"},
      {"auction.cbba.max_iterations",
       ParamType::Integer,
       "100",
       1,
       10000,
       {},
       "consensus iterations per round at most"},
  };
  for (ParamSpec& p : sealed_bid_params())
    if (p.key == "auction.reward" || p.key == "auction.alpha") e.params.push_back(std::move(p));
  e.params.push_back(keep_target_param());
  e.columns = Cbba::columns();
  e.make = [e](const MethodContext& context) {
    const AuctionDef& def = *context.auction;
    CbbaOptions options;
    options.scoring.reward = def.reward;
    options.scoring.alpha = def.alpha;
    options.scoring.max_bundle = static_cast<int>(param_number(def, e, "auction.cbba.max_bundle"));
    options.scoring.keep_target = def.keep_target;
    options.comm_range = param_number(def, e, "auction.cbba.comm_range");
    options.max_iterations = static_cast<int>(param_number(def, e, "auction.cbba.max_iterations"));
    std::vector<std::unique_ptr<CbbaAgent>> agents;
    agents.reserve(static_cast<std::size_t>(context.agents));
    for (int i = 0; i < context.agents; ++i)
      agents.push_back(
          std::make_unique<CbbaAgent>(i, context.agents, options.scoring, context.cost_model(), context.clock));
    return std::make_unique<Cbba>(options, std::move(agents), context.clock, context.stop, context.threads);
  };
  return e;
}

}  // namespace mrta::allocation
