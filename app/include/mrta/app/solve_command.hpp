#pragma once
// `mrtasim solve ROUND.json`: the winner determination of one dumped round, solved again.
#include "mrta/core/scenario_def.hpp"

#include <cstdint>
#include <iosfwd>
#include <string>

namespace mrta::app {

/// Arguments of `mrtasim solve`.
struct SolveArgs {
  std::string round;   ///< a round file (docs/outputs.md)
  std::string solver;  ///< a registered winner solver; empty: the registry's fallback solver
  std::int64_t budget = mrta::kDefaultSolveBudget;  ///< work units (search nodes)
  double time_limit_ms = 0.0;                       ///< > 0: also stop after this much wall time (not reproducible)
  double gap = 0.0;                                 ///< > 0: stop once proved within this relative gap
};

/// Solves the round and prints objective, bound, gap, status, time and the chosen bids to
/// `out`. Throws mrta::InputError for a malformed file, an unknown solver, a negative budget,
/// a negative time limit or a gap tolerance outside [0, 1].
int solve_command(const SolveArgs& args, std::ostream& out);

}  // namespace mrta::app
