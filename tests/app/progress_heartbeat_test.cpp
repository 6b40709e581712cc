// The progress heartbeat: statuses published from the run's thread are forwarded at once; while
// a round runs longer than the threshold the watcher reports it by name; the next status ends it.
#include "mrta/app/progress_heartbeat.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mrta::app {
namespace {

using namespace std::chrono_literals;

// The statuses a heartbeat reported, from either of its threads.
struct Seen {
  std::mutex mutex;
  std::vector<RunStatus> statuses;
  std::vector<RunStatus> copy() {
    const std::lock_guard<std::mutex> lock(mutex);
    return statuses;
  }
  std::function<void(const RunStatus&)> recorder() {
    return [this](const RunStatus& s) {
      const std::lock_guard<std::mutex> lock(mutex);
      statuses.push_back(s);
    };
  }
};

TEST(ProgressHeartbeat, NamesALongRoundUntilTheNextStatus) {
  Seen seen;
  {
    ProgressHeartbeat beat(seen.recorder(), 5ms, 40ms);
    RunStatus s;
    s.step = 4;
    s.tasks_total = 9;
    beat.publish(s);
    ASSERT_FALSE(seen.copy().empty());
    EXPECT_EQ(seen.copy().front().step, 4);
    beat.round_started(5);
    std::this_thread::sleep_for(300ms);
    const std::vector<RunStatus> during = seen.copy();
    ASSERT_FALSE(during.empty());
    EXPECT_EQ(during.back().activity, "in the round at step 5");
    EXPECT_EQ(during.back().step, 5);
    EXPECT_EQ(during.back().tasks_total, 9);
    s.step = 6;
    beat.publish(s);
    std::this_thread::sleep_for(60ms);
    const std::vector<RunStatus> after = seen.copy();
    for (std::size_t i = during.size(); i < after.size(); ++i) {
      EXPECT_EQ(after[i].activity, "") << "status " << i << " after the round ended";
      EXPECT_EQ(after[i].step, 6);
    }
  }
  // A round shorter than the threshold is never named.
  Seen brief;
  {
    ProgressHeartbeat beat(brief.recorder(), 5ms, 10s);
    beat.publish(RunStatus{});
    beat.round_started(10);
    std::this_thread::sleep_for(50ms);
    beat.publish(RunStatus{});
  }
  for (const RunStatus& s : brief.copy()) EXPECT_EQ(s.activity, "");
}

}  // namespace
}  // namespace mrta::app
