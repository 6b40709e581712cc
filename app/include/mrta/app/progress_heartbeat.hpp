#pragma once
// Keeps a run's progress line alive while one long call holds the run's thread: a first round
// that builds hundreds of distance fields, or a hard winner determination, takes seconds in
// which no event ends, so nothing would report. A watcher thread re-reports the last status
// meanwhile, and names the round once it has run for a while.
#include "mrta/app/run_progress.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace mrta::app {

/// Forwards a run's statuses to `observe`, from the run's thread (publish) and from its own
/// watcher; every call of `observe` holds one lock, so it needs no thread safety of its own.
class ProgressHeartbeat {
 public:
  using Clock = std::chrono::steady_clock;

  /// Re-reports every `every`; a round running longer than `long_round` is named in the
  /// status's activity ("in the round at step T").
  explicit ProgressHeartbeat(std::function<void(const RunStatus&)> observe,
                             Clock::duration every = std::chrono::milliseconds(250),
                             Clock::duration long_round = std::chrono::seconds(2));
  ~ProgressHeartbeat();
  ProgressHeartbeat(const ProgressHeartbeat&) = delete;
  ProgressHeartbeat& operator=(const ProgressHeartbeat&) = delete;

  /// The run's current status, reported now.
  void publish(const RunStatus& status);
  /// A round starts at `step`; it ends at the next publish.
  void round_started(std::int64_t step);

 private:
  void watch();

  std::function<void(const RunStatus&)> observe_;
  Clock::duration every_, long_round_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  RunStatus latest_;
  std::optional<std::int64_t> round_step_;
  Clock::time_point round_since_;
  std::thread watcher_;
};

}  // namespace mrta::app
