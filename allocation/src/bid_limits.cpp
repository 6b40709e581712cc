#include "mrta/allocation/bid_limits.hpp"

#include "mrta/core/travel_time.hpp"

#include <algorithm>

namespace mrta::allocation {

BidLimits::BidLimits(const Announcement& announcement, const AgentState& self)
    : now_(announcement.time),
      budget_(self.budget),
      active_(budget_.has_value() || std::any_of(announcement.tasks.begin(), announcement.tasks.end(),
                                                 [](const TaskInfo& t) { return t.deadline.has_value(); })) {}

bool BidLimits::in_time(const TaskInfo& task, double travel) const {
  return !task.deadline || completion_step(now_, travel) <= *task.deadline;
}

bool BidLimits::affordable(double travel) const { return !budget_ || travel <= *budget_ + kTravelTolerance; }

}  // namespace mrta::allocation
