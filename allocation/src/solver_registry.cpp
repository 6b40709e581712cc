// The registered winner solvers: one line each in the list below, the default (what a
// scenario without `auction.solver` uses) and the fallback (what the coordinator uses when the
// configured solver fails, and `mrtasim solve` by default). A solver's entry lives in its own
// file.
#include "mrta/allocation/winner_solver.hpp"

#define MRTA_WINNER_SOLVERS(X) \
  X(cbc)                       \
  X(exact)

namespace mrta::allocation {

#define MRTA_DECLARE_ENTRY(name) SolverEntry name##_solver_entry();
MRTA_WINNER_SOLVERS(MRTA_DECLARE_ENTRY)
#undef MRTA_DECLARE_ENTRY

const Registry<SolverFactory>& solvers() {
#define MRTA_ENTRY_MAKER(name) &name##_solver_entry,
  static const auto registry = registry_of<SolverFactory>("winner solver", {MRTA_WINNER_SOLVERS(MRTA_ENTRY_MAKER)},
                                                          /* the default: */ &cbc_solver_entry);
#undef MRTA_ENTRY_MAKER
  return registry;
}

const std::string& fallback_solver() {
  static const std::string name = solvers().at(exact_solver_entry().name).name;
  return name;
}

std::unique_ptr<WinnerSolver> make_solver(const std::string& name, const SolverDef& def) {
  return solvers().at(name).make(def);
}

}  // namespace mrta::allocation
