#pragma once
// Ends a Clp simplex solve on a stop request, or at a wall-clock deadline: Clp runs its pivots
// without polling anything of ours, and the LP of a large round (200 000 bids: about 15 s)
// would otherwise hold up an interrupt or a solver's time cap. The solve returns early; the
// caller then throws (StopToken::throw_if_requested) or treats the LP as unsolved.
#include "mrta/core/stop_token.hpp"

#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>

#include <chrono>
#include <optional>

namespace mrta::allocation {

/// A wall-clock time after which a solve should end; none: no cap.
using WallDeadline = std::optional<std::chrono::steady_clock::time_point>;

/// Stops the simplex at the end of the iteration in which a stop was requested or the deadline
/// passed.
class ClpStop : public ClpEventHandler {
 public:
  ClpStop(StopToken stop, WallDeadline deadline) : stop_(stop), deadline_(deadline) {}
  int event(Event which) override {
    if (which != endOfIteration) return -1;
    return stop_.requested() || (deadline_ && std::chrono::steady_clock::now() >= *deadline_) ? 0 : -1;
  }
  ClpEventHandler* clone() const override { return new ClpStop(*this); }

 private:
  StopToken stop_;
  WallDeadline deadline_;
};

/// Makes `lp`'s solves end on a stop request or at `deadline` (Clp keeps a copy of the handler).
inline void stop_on_request(ClpSimplex& lp, StopToken stop, WallDeadline deadline = std::nullopt) {
  const ClpStop handler(stop, deadline);
  lp.passInEventHandler(&handler);
}

}  // namespace mrta::allocation
