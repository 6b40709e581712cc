#include "mrta/app/run_progress.hpp"

#include <algorithm>

namespace mrta::app {

RunProgress::RunProgress(std::string label, ProgressStyle style, std::ostream& out, double delay_s, double every_s)
    : label_(std::move(label)), style_(style), out_(out), delay_s_(delay_s), every_s_(every_s) {}

std::string RunProgress::text(const RunStatus& s, double elapsed_s) const {
  std::string t = label_ + ": step " + std::to_string(s.step);
  if (s.last_step) t += "/" + std::to_string(*s.last_step);
  t += ", tasks " + std::to_string(s.tasks_done) + "/" + std::to_string(s.tasks_total) + ", " +
       format_duration(elapsed_s);
  // The share done: of the steps when the run ends at a fixed step, else of the tasks.
  double share = 0;
  if (s.last_step && *s.last_step > 0)
    share = static_cast<double>(s.step) / static_cast<double>(*s.last_step);
  else if (s.tasks_total > 0)
    share = static_cast<double>(s.tasks_done) / static_cast<double>(s.tasks_total);
  share = std::clamp(share, 0.0, 1.0);
  if (!s.activity.empty())
    t += ", " + s.activity;
  else
    t += ", ETA " + (share > 0 ? format_duration(elapsed_s * (1 - share) / share) : std::string("--"));
  return t;
}

void RunProgress::update(const RunStatus& status) {
  if (style_ == ProgressStyle::Off) return;
  const Clock::time_point now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < delay_s_) return;
  const double since = std::chrono::duration<double>(now - last_).count();
  const bool new_activity = status.activity != last_activity_;
  if (shown_ && !new_activity && since < (style_ == ProgressStyle::Bar ? 0.25 : every_s_)) return;
  // One write a line: stderr is unbuffered, and a shared log would get the pieces interleaved.
  if (style_ == ProgressStyle::Bar)
    out_ << ("\r" + text(status, elapsed) + "\033[K") << std::flush;  // erase what a longer line left
  else
    out_ << (text(status, elapsed) + "\n") << std::flush;
  shown_ = true;
  last_ = now;
  last_activity_ = status.activity;
}

void RunProgress::finish() {
  if (style_ == ProgressStyle::Bar && shown_) out_ << "\n" << std::flush;
  shown_ = false;
}

}  // namespace mrta::app
