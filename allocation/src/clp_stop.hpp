#pragma once
// Ends a Clp simplex solve on a stop request: Clp runs its pivots without polling anything of
// ours, and the LP of a large round (200 000 bids: about 15 s) would otherwise hold up an
// interrupt. The solve returns early; the caller then throws (StopToken::throw_if_requested).
#include "mrta/core/stop_token.hpp"

#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>

namespace mrta::allocation {

/// Stops the simplex at the end of the iteration in which a stop was requested.
class ClpStop : public ClpEventHandler {
 public:
  explicit ClpStop(StopToken stop) : stop_(stop) {}
  int event(Event which) override { return which == endOfIteration && stop_.requested() ? 0 : -1; }
  ClpEventHandler* clone() const override { return new ClpStop(*this); }

 private:
  StopToken stop_;
};

/// Makes `lp`'s solves end on a stop request (Clp keeps a copy of the handler).
inline void stop_on_request(ClpSimplex& lp, StopToken stop) {
  const ClpStop handler(stop);
  lp.passInEventHandler(&handler);
}

}  // namespace mrta::allocation
