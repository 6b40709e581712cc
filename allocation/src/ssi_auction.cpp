// The coordinator of the sequential single-item auction and its registry entry. After an
// award only the winner's path changed, so only the winner (and agents whose best task was
// just taken) send a new bid; every other bid is kept from the sub-round before.
#include "mrta/allocation/ssi_auction.hpp"

#include "mrta/allocation/bidding_rules.hpp"

#include "mrta/allocation/methods.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace mrta::allocation {

SsiAuction::SsiAuction(std::vector<std::unique_ptr<TravelCost>> cost_models, SsiOptions options, StageClock* clock,
                       StopToken stop, int threads)
    : options_(options), clock_(clock), stop_(stop), pool_(threads) {
  for (auto& c : cost_models) {
    if (!c) throw std::invalid_argument("SsiAuction: a cost model is null");
    agents_.push_back(
        std::make_unique<SsiAgent>(std::move(c), options.objective, options.max_tasks, options.keep_target));
  }
}

AgentSide& SsiAuction::agent(AgentId agent) { return *agents_.at(static_cast<std::size_t>(agent)); }

RoundOutcome SsiAuction::run_round(const Announcement& announcement, RoundLog& log) {
  const std::size_t n = agents_.size();
  if (log.agents.size() < n) log.agents.resize(n);
  awards_.clear();
  std::vector<double> agent_ms(n, 0.0);
  // Runs one call of agent i's onboard half, timed into its agent_ms.
  const auto on_agent = [&](std::size_t i, const auto& call) {
    const double t0 = now();
    call(*agents_[i]);
    agent_ms[i] += now() - t0;
  };

  // Agents price their insertions at once (each touches only its own state); what they send
  // is read in agent order.
  std::vector<std::optional<SsiBid>> best(n);
  std::int64_t received = 0;
  std::vector<char> asked(n, 0);
  const auto count_received = [&] {
    for (std::size_t i = 0; i < n; ++i)
      if (asked[i] && best[i]) ++received;
  };
  pool_.for_each(n, [&](std::size_t i) {
    stop_.throw_if_requested();
    on_agent(i, [&](SsiAgent& a) { a.begin_round(announcement); });
  });
  // Kept targets are allocated before the first sub-round; should two agents claim one task,
  // the lower id keeps it (the other drops its claim when told).
  for (std::size_t i = 0; i < n; ++i) {
    std::optional<TaskId> kept;
    on_agent(i, [&](SsiAgent& a) { kept = a.claim(); });
    if (kept)
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) on_agent(j, [&](SsiAgent& a) { a.taken(*kept); });
  }
  std::fill(asked.begin(), asked.end(), 1);
  pool_.for_each(n, [&](std::size_t i) { on_agent(i, [&](SsiAgent& a) { best[i] = a.bid(); }); });
  count_received();

  double coordinator_ms = 0.0;
  std::int64_t sub_rounds = 0;
  for (;;) {
    stop_.throw_if_requested();
    const double t0 = now();
    std::optional<std::size_t> winner;  // lowest bid, ties: lowest agent id
    for (std::size_t i = 0; i < n; ++i)
      if (best[i] && (!winner || best[i]->bid < best[*winner]->bid)) winner = i;
    coordinator_ms += now() - t0;
    if (!winner) break;
    ++sub_rounds;
    const std::size_t w = *winner;
    const SsiBid won = *best[w];
    awards_.push_back(SsiAward{static_cast<AgentId>(w), won.task, won.bid});
    // The winner and the agents whose best task was just taken bid again.
    for (std::size_t i = 0; i < n; ++i) asked[i] = i == w || (best[i] && best[i]->task == won.task);
    pool_.for_each(n, [&](std::size_t i) {
      on_agent(i, [&](SsiAgent& a) {
        if (i == w)
          a.award(won.task);
        else
          a.taken(won.task);
        if (asked[i]) best[i] = a.bid();
      });
    });
    count_received();
  }

  const double t0 = now();
  RoundOutcome outcome;
  outcome.status = SolveStatus::Feasible;
  outcome.solver = "ssi";
  outcome.columns = received;
  double total = 0.0, makespan = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Bid path = agents_[i]->path();
    const SsiAgentStats s = agents_[i]->stats();
    AgentRoundLog& a = log.agents[i];
    a.agent_ms = agent_ms[i];
    a.planner_calls = s.planner_calls;
    a.cache_hits = s.cache_hits;
    a.expanded_cells = s.expanded_cells;
    a.figures.set("insertions", static_cast<double>(s.insertions));
    total += path.cost;
    makespan = std::max(makespan, path.cost);
    outcome.assignments.push_back(Assignment{static_cast<AgentId>(i), path.tasks, path.tasks.empty() ? -1 : 0});
    if (!path.tasks.empty()) {
      a.details.push_back(BidDetail{path.cost, 0.0});
      a.bids.push_back(std::move(path));
    }
  }
  outcome.objective = options_.objective == SsiObjective::MiniMax ? -makespan : -total;
  log.figures.set("sub_rounds", static_cast<double>(sub_rounds));
  log.coordinator_ms = coordinator_ms + (now() - t0);
  return outcome;
}

std::vector<ColumnSpec> SsiAuction::columns() {
  return {
      {"sub_rounds", FigureKind::Count, FigureScope::Round, "ssi: tasks awarded one at a time in this round"},
      {"insertions", FigureKind::Count, FigureScope::Agent, "ssi: insertion positions this agent priced"},
  };
}

SsiOptions ssi_options(const AuctionDef& def) {
  const MethodEntry& entry = methods().at("ssi");
  SsiOptions o;
  o.objective =
      param_text(def, entry, "auction.ssi.objective") == "minimax" ? SsiObjective::MiniMax : SsiObjective::MiniSum;
  o.max_tasks = static_cast<int>(param_number(def, entry, "auction.ssi.max_tasks"));
  o.keep_target = def.keep_target;
  return o;
}

MethodEntry ssi_method_entry() {
  MethodEntry e;
  e.name = "ssi";
  e.description = "sequential single-item auctions: one task per sub-round to the lowest insertion bid";
  e.params = {
      {"auction.ssi.objective",
       ParamType::Choice,
       "minisum",
       0.0,
       0.0,
       {"minisum", "minimax"},
       "team objective: minisum bids the marginal path cost, minimax the resulting path cost"},
      {"auction.ssi.max_tasks", ParamType::Integer, "0", 0, 100000, {}, "tasks per agent path and round, 0: no cap"},
      keep_target_param(),
  };
  e.columns = SsiAuction::columns();
  e.make = [](const MethodContext& context) -> std::unique_ptr<AllocationMethod> {
    std::vector<std::unique_ptr<TravelCost>> costs;
    costs.reserve(static_cast<std::size_t>(context.agents));
    for (int i = 0; i < context.agents; ++i) costs.push_back(context.cost_model());
    return std::make_unique<SsiAuction>(std::move(costs), ssi_options(*context.auction), context.clock, context.stop,
                                        context.threads);
  };
  return e;
}

}  // namespace mrta::allocation
