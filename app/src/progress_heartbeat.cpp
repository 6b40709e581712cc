#include "mrta/app/progress_heartbeat.hpp"

#include <string>

namespace mrta::app {

ProgressHeartbeat::ProgressHeartbeat(std::function<void(const RunStatus&)> observe, Clock::duration every,
                                     Clock::duration long_round)
    : observe_(std::move(observe)), every_(every), long_round_(long_round), watcher_([this] { watch(); }) {}

ProgressHeartbeat::~ProgressHeartbeat() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  watcher_.join();
}

void ProgressHeartbeat::publish(const RunStatus& status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_ = status;
  round_step_.reset();
  observe_(latest_);
}

void ProgressHeartbeat::round_started(std::int64_t step) {
  const std::lock_guard<std::mutex> lock(mutex_);
  round_step_ = step;
  round_since_ = Clock::now();
}

void ProgressHeartbeat::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, every_, [this] { return stop_; })) {
    RunStatus s = latest_;
    if (round_step_ && Clock::now() - round_since_ >= long_round_) {
      s.step = *round_step_;
      s.activity = "in the round at step " + std::to_string(*round_step_);
    }
    observe_(s);
  }
}

}  // namespace mrta::app
