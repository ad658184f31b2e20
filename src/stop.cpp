#include "stop.h"

#include <cmath>
#include <sstream>

namespace guardspeed {

namespace {
thread_local const StopToken* t_current = nullptr;

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}
}  // namespace

StopToken::StopToken(double seconds) {
  if (std::isnan(seconds) || seconds < 0) throw Error("the time limit must be a number of seconds >= 0");
  if (seconds > 0 && std::isfinite(seconds)) {
    has_deadline_ = true;
    seconds_ = seconds;
    // Clamped to a year: a steady_clock time_point cannot hold every double.
    const double s = std::min(seconds, 365.0 * 86400);
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
}

double StopToken::seconds_left() const {
  if (!has_deadline_) return 1e30;
  const double left = std::chrono::duration<double>(deadline_ - Clock::now()).count();
  return left > 0 ? left : 0;
}

void StopToken::set_stage(const std::string& stage) {
  const std::lock_guard<std::mutex> lock(mutex_);
  stage_ = stage;
}

std::string StopToken::stage() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

void StopToken::check() const {
  if (cancelled_) throw Cancelled();
  if (has_deadline_ && Clock::now() >= deadline_)
    throw TimeLimitError("time limit of " + seconds_text(seconds_) + " s reached while " + stage());
}

const StopToken* current_stop() { return t_current; }

StopScope::StopScope(const StopToken* token) : previous_(t_current) { t_current = token; }
StopScope::~StopScope() { t_current = previous_; }

void set_stop_stage(const std::string& stage) {
  if (const StopToken* t = t_current) const_cast<StopToken*>(t)->set_stage(stage);
}

}  // namespace guardspeed
