#include "mrta/allocation/sealed_bid_auction.hpp"

#include "mrta/allocation/bidding_rules.hpp"
#include "mrta/allocation/coordinator.hpp"
#include "mrta/allocation/winner_solver.hpp"

#include <stdexcept>

namespace mrta::allocation {

SealedBidAuction::SealedBidAuction(const AuctionDef& def, std::vector<std::unique_ptr<Bidder>> bidders,
                                   std::unique_ptr<WinnerSolver> solver, StageClock* clock, StopToken stop, int threads)
    : coordinator_(def, std::move(solver), stop), clock_(clock), stop_(stop), pool_(threads) {
  for (auto& b : bidders) {
    if (!b) throw std::invalid_argument("SealedBidAuction: a bidder is null");
    agents_.emplace_back(std::move(b));
  }
}

AgentSide& SealedBidAuction::agent(AgentId agent) { return agents_.at(static_cast<std::size_t>(agent)); }

RoundOutcome SealedBidAuction::run_round(const Announcement& announcement, RoundLog& log) {
  const Announcement sent = coordinator_.announce(announcement.time, announcement.tasks);
  // Every agent bids from its own state alone, so the agents bid at once; the sets are
  // gathered in agent order.
  std::vector<BidSet> sets(agents_.size());
  if (log.agents.size() < agents_.size()) log.agents.resize(agents_.size());
  pool_.for_each(agents_.size(), [&](std::size_t i) {
    stop_.throw_if_requested();
    const double t0 = now();
    sets[i] = agents_[i].bid(sent);
    log.agents[i].agent_ms = now() - t0;
  });
  // The bids go to the coordinator and then into the round's log: moved, not copied (1500 an
  // agent a round in the paper's method); the outcome refers to bids by index only.
  std::vector<AgentBids> bids;
  bids.reserve(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    BidSet& set = sets[i];
    AgentRoundLog& a = log.agents[i];
    a.planner_calls = set.stats.planner_calls;
    a.cache_hits = set.stats.cache_hits;
    a.expanded_cells = set.stats.expanded_cells;
    a.figures.set("tree_ms", set.stats.tree_ms);
    a.figures.set("refine_ms", set.stats.refine_ms);
    a.figures.set("tree_nodes", static_cast<double>(set.stats.tree_nodes));
    a.utilities.reserve(a.utilities.size() + set.bids.size());
    for (const Bid& b : set.bids) a.utilities.push_back(coordinator_.bundle_reward(b.tasks.size()) - b.cost);
    bids.push_back(AgentBids{static_cast<AgentId>(i), std::move(set.bids)});
    a.details = std::move(set.details);
  }
  const double t0 = now();
  RoundOutcome outcome = coordinator_.allocate(bids);
  log.coordinator_ms = now() - t0;
  for (std::size_t i = 0; i < agents_.size(); ++i) log.agents[i].bids = std::move(bids[i].bids);
  return outcome;
}

std::vector<ColumnSpec> SealedBidAuction::columns() {
  return {
      {"tree_ms", FigureKind::Milliseconds, FigureScope::Agent, "candidate generation time per agent"},
      {"refine_ms", FigureKind::Milliseconds, FigureScope::Agent, "cost estimation (pricing) time per agent"},
      {"tree_nodes", FigureKind::Count, FigureScope::Agent, "candidate bundles considered per agent"},
  };
}

std::unique_ptr<AllocationMethod> make_sealed_bid_auction(
    const MethodContext& context,
    const std::function<std::unique_ptr<Bidder>(const AuctionDef&, std::unique_ptr<TravelCost>, StageClock*)>&
        make_bidder) {
  const AuctionDef& def = *context.auction;
  std::vector<std::unique_ptr<Bidder>> bidders;
  bidders.reserve(static_cast<std::size_t>(context.agents));
  for (int i = 0; i < context.agents; ++i) bidders.push_back(make_bidder(def, context.cost_model(), context.clock));
  return std::make_unique<SealedBidAuction>(def, std::move(bidders),
                                            make_solver(def.solver, solver_def(def, context.stop)), context.clock,
                                            context.stop, context.threads);
}

std::vector<ParamSpec> sealed_bid_params() {
  return {
      {"auction.reward", ParamType::Real, "300", 0.0, kMaxReward, {}, "R_t, reward of one task (map units)"},
      {"auction.alpha", ParamType::Real, "0.7", 0.0, 1.0, {}, "diminishing reward factor of R_tot, in (0, 1)"},
      {"auction.beta", ParamType::Real, "0.5", 0.0, 1e300, {}, "switching penalty factor"},
      {"auction.gamma", ParamType::Real, "0.005", 0.0, 1e300, {}, "switching penalty decay, 1/map unit"},
      {"auction.solver",
       ParamType::Choice,
       solvers().default_name(),
       0.0,
       0.0,
       {},
       "winner determination solver (see solvers)"},
      {"auction.solve_budget",
       ParamType::Integer,
       std::to_string(kDefaultSolveBudget),
       0.0,
       static_cast<double>(kMaxSolveBudget),
       {},
       "work units (search nodes) per round's winner determination; then incumbent and gap"},
      {"auction.solve_time_ms",
       ParamType::Real,
       "0",
       0.0,
       kMaxSolveTimeMs,
       {},
       "> 0: wall-clock cap per winner determination, ms (not reproducible); 0: none"},
      {"auction.solve_gap",
       ParamType::Real,
       "0",
       0.0,
       1.0,
       {},
       "> 0: a winner determination may stop once proved within this relative gap; 0: prove the optimum"},
      {"auction.idle", ParamType::Choice, "work", 0.0, 0.0, {"work", "wait"}, "what agents left without a winner do"},
      keep_target_param(),
  };
}

}  // namespace mrta::allocation
