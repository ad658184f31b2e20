#pragma once
/// @file stop.h
/// Stopping a run from outside: a time limit and a cancellation flag, checked at stage boundaries
/// and inside the long loops (merge, proof, cover). A run installs its StopToken on its thread with
/// a StopScope; parallel_for hands it on to its workers; check_stop() anywhere below throws
/// TimeLimitError (or Cancelled) once the token says stop. Nothing is written by a stopped run:
/// the outputs are written only after the run returns.
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "error.h"

namespace guardspeed {

/// The time limit was reached; `what()` names the stage ("time limit of 1 s reached while merging ...").
class TimeLimitError : public Error {
 public:
  using Error::Error;
};

/// The run was cancelled (StopToken::cancel; Ctrl-C in Python).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

/// What a run checks: a deadline (none by default) and a cancellation flag.
class StopToken {
 public:
  using Clock = std::chrono::steady_clock;
  StopToken() = default;
  /// A token that stops `seconds` from now (seconds > 0; +inf or 0 for no limit).
  explicit StopToken(double seconds);

  void cancel() { cancelled_ = true; }
  bool has_deadline() const { return has_deadline_; }
  double limit_seconds() const { return seconds_; }
  Clock::time_point deadline() const { return deadline_; }
  /// Seconds left before the deadline (a large number without one; 0 once it has passed).
  double seconds_left() const;
  /// The stage the run has reached, for the message ("merging pieces into cells").
  void set_stage(const std::string& stage);
  std::string stage() const;
  /// Throws TimeLimitError or Cancelled when the run must stop.
  void check() const;

 private:
  bool has_deadline_ = false;
  double seconds_ = 0;
  Clock::time_point deadline_{};
  mutable std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::string stage_ = "starting";
};

/// The token of the calling thread's run (null outside a run).
const StopToken* current_stop();
/// Installs `token` as the calling thread's for the scope's life (nested scopes restore the outer one).
class StopScope {
 public:
  explicit StopScope(const StopToken* token);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  const StopToken* previous_;
};

/// Throws when the calling thread's run must stop; free when it has no token.
inline void check_stop() {
  if (const StopToken* t = current_stop()) t->check();
}
/// Records the stage the calling thread's run has reached (for the time limit's message).
void set_stop_stage(const std::string& stage);

}  // namespace guardspeed
