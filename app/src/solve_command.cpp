// `mrtasim solve`: re-solves a dumped round with any registered winner solver, so that solvers
// can be compared on real rounds and instances from elsewhere can be solved
// (docs/outputs.md, "Round files as input").
#include "mrta/app/solve_command.hpp"

#include "mrta/allocation/winner_solver.hpp"
#include "mrta/app/commands.hpp"
#include "mrta/app/interrupt.hpp"
#include "mrta/app/round_program.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/round_reader.hpp"
#include "mrta/io/text_format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace mrta::app {

namespace {

// Dense indices of ids in increasing order.
std::vector<std::int32_t> sorted_ids(std::vector<std::int32_t> ids) {
  std::sort(ids.begin(), ids.end());
  return ids;
}

int dense(const std::vector<std::int32_t>& sorted, std::int32_t id) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), id) - sorted.begin());
}

// A bid by its index in the file; a CATS bid by its own number, as a bidder's bid on goods.
void print_bid(std::ostream& out, const io::RoundFile& round, int bid) {
  const io::RoundBid& b = round.bids[static_cast<std::size_t>(bid)];
  out << "bid " << (round.cats ? b.number : bid) << (round.cats ? ": bidder " : ": agent ") << b.agent
      << (round.cats ? ", goods [" : ", tasks [");
  for (std::size_t k = 0; k < b.tasks.size(); ++k) out << (k ? ", " : "") << b.tasks[k];
  out << (round.cats ? "], price " : "], utility ") << io::format_number(b.utility) << "\n";
}

}  // namespace

RoundProgram round_program(const io::RoundFile& round) {
  const std::vector<std::int32_t> agents = sorted_ids(round.agents);
  const std::vector<std::int32_t> tasks = sorted_ids(round.tasks);
  RoundProgram out;
  out.problem.agents = static_cast<int>(agents.size());
  out.problem.tasks = static_cast<int>(tasks.size());
  for (std::size_t b = 0; b < round.bids.size(); ++b) {
    const io::RoundBid& bid = round.bids[b];
    if (bid.tasks.empty() || !(bid.utility > 0.0)) continue;
    allocation::WdpColumn column{dense(agents, bid.agent), {}, bid.utility};
    for (TaskId t : bid.tasks) column.tasks.push_back(dense(tasks, t));
    out.problem.columns.push_back(std::move(column));
    out.column_bid.push_back(static_cast<int>(b));
  }
  return out;
}

int solve_command(const SolveArgs& args, std::ostream& out) {
  const std::string& name = args.solver.empty() ? allocation::fallback_solver() : args.solver;
  if (allocation::solvers().find(name) == nullptr)
    throw InputError("--solver",
                     "unknown winner solver '" + name + "' (registered: " + allocation::solvers().joined_names() + ")");
  if (args.budget < 0 || args.budget > kMaxSolveBudget)
    throw InputError("--budget",
                     "must be in 0..1000000000000 (as auction.solve_budget), got " + std::to_string(args.budget));
  if (!(args.time_limit_ms >= 0.0) || !std::isfinite(args.time_limit_ms))
    throw InputError("--time-limit", "must be a finite number >= 0, got " + io::format_number(args.time_limit_ms));
  if (!(args.gap >= 0.0 && args.gap <= 1.0))
    throw InputError("--gap", "must be a number in [0, 1], got " + io::format_number(args.gap));
  const io::RoundFile round = io::read_round(args.round, interrupt_token());
  const RoundProgram program = round_program(round);
  auto solver = allocation::make_solver(
      name,
      allocation::SolverDef{
          .budget = args.budget, .time_limit_ms = args.time_limit_ms, .gap = args.gap, .stop = interrupt_token()});
  const auto t0 = std::chrono::steady_clock::now();
  const allocation::SolveResult result = solver->solve(program.problem);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (round.cats)
    out << "auction: " << args.round << " (CATS, " << round.goods << " goods, " << round.dummy_goods
        << " dummy): " << round.agents.size() << " bidders, " << round.tasks.size() << " goods in bids, "
        << round.bids.size() << " bids, " << program.problem.columns.size() << " columns\n";
  else
    out << "round: " << args.round << " (time " << round.time << "): " << round.agents.size() << " agents, "
        << round.tasks.size() << " tasks, " << round.bids.size() << " bids, " << program.problem.columns.size()
        << " columns\n";
  out << "solver: " << name << ", budget " << args.budget;
  if (args.time_limit_ms > 0.0) out << ", time limit " << io::format_number(args.time_limit_ms) << " ms";
  if (args.gap > 0.0) out << ", gap tolerance " << io::format_number(args.gap);
  out << "\n";
  out << "status: " << to_string(result.status) << "\n";
  out << "objective: " << io::format_number(result.objective) << "\n";
  out << "bound: " << io::format_number(result.bound) << "\n";
  out << "gap: " << io::format_number(allocation::relative_gap(result)) << "\n";
  out << "work: " << result.nodes << "\n";
  out << "time_ms: " << io::format_number(ms) << "\n";
  out << "chosen: " << result.chosen.size() << " bids\n";
  for (int j : result.chosen) print_bid(out, round, program.column_bid[static_cast<std::size_t>(j)]);
  return result.status == SolveStatus::Failed ? kExitFailure : kExitOk;
}

}  // namespace mrta::app
