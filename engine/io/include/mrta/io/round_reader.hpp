#pragma once
// Reads a dumped auction round (`--dump-rounds`, docs/outputs.md) back as plain data, so that
// its winner determination can be solved again (`mrtasim solve`), or an instance written by
// hand or converted from elsewhere can be solved in the same form.
#include "mrta/core/stop_token.hpp"
#include "mrta/core/task.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrta::io {

/// The largest magnitude of a bid's utility (or a CATS price) a round file may state: sums of
/// a round's values stay exact to well below a unit, and far from what the LP solvers accept.
inline constexpr double kMaxUtility = 1e15;

/// One bid as the round file states it; `utility` is taken as given.
struct RoundBid {
  AgentId agent = 0;
  std::vector<TaskId> tasks;  ///< distinct, each announced in the round
  double utility = 0.0;       ///< -infinity for `null` (a dump's non-finite utility): never a winner
  std::int64_t number = -1;   ///< the bid's own number where the file gives one (CATS), else -1
};

/// What `mrtasim solve` needs of a round file: the announced tasks, the bidding agents, the
/// bids, and the recorded answer when the file has one.
struct RoundFile {
  std::int64_t time = 0;
  std::vector<TaskId> tasks;    ///< announced task ids, distinct, in file order
  std::vector<AgentId> agents;  ///< agent ids, distinct, in file order
  std::vector<RoundBid> bids;   ///< in file order (an index here is the file's bid index)
  /// The recorded value of the winner-determination program (`program.objective`), if any.
  std::optional<double> program_objective;
  /// Read from a combinatorial auction in the CATS format (cats_reader.hpp): the tasks are its
  /// goods, the agents its bidders.
  bool cats = false;
  std::int64_t goods = 0;        ///< CATS: goods in the header (the tasks are those some bid holds)
  std::int64_t dummy_goods = 0;  ///< CATS: dummy goods in the header
};

/// Parses a round file's text, or a CATS file's (cats_reader.hpp) when it looks like one;
/// `source` names it in errors. Throws mrta::InputError at the
/// offending place ("FILE:LINE:COL: bids[3].tasks[1]: task 17 is not announced in 'tasks'").
RoundFile parse_round(const std::string& text, const std::string& source, StopToken stop = {});

/// Reads and parses the round file at `path`.
RoundFile read_round(const std::string& path, StopToken stop = {});

}  // namespace mrta::io
