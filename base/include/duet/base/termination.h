// duet — the one termination condition (DESIGN §2): a deadline and a cancel flag that
// the facade passes down to every method, motion oracle, planner, MIP and LP.
//
// In the spirit of OMPL's PlannerTerminationCondition: a long computation asks
// `term.stop()` at its natural check points (a simplex iteration block, a branch-and-
// bound node, a roadmap sample, a dRRT* iteration, a motion query) and, when it is
// true, returns the best it has with a status that says why it stopped
// (reason(): time limit or interrupted). A Termination is a small value (a time point
// and a pointer): copy it freely. A sub-computation with a budget of its own (e.g.
// dRRT*'s 3 s per motion query) takes `term.within(3.0)`: the earlier of the two
// deadlines, the same cancel flag.
//
// Cost of a check: one steady_clock read (about 20 ns) and one relaxed atomic load.
// Hot loops check every few iterations (see TerminationPoll).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

#include "duet/base/enum_names.h"

namespace duet {

/// A flag that another thread (or a signal handler) sets to ask a computation to stop.
/// Lock-free, so setting it from a signal handler is safe. Not copyable: computations
/// hold a pointer to it, and it must outlive them.
class CancelFlag {
 public:
  CancelFlag() = default;
  CancelFlag(const CancelFlag&) = delete;
  CancelFlag& operator=(const CancelFlag&) = delete;

  void request() noexcept { flag_.store(true, std::memory_order_relaxed); }
  void reset() noexcept { flag_.store(false, std::memory_order_relaxed); }
  bool requested() const noexcept { return flag_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
};

/// Why a computation stopped early. Only appended to.
enum class StopReason {
  kNone,         ///< it did not (stop() is false)
  kTimeLimit,    ///< the deadline passed
  kInterrupted,  ///< the cancel flag was set (Ctrl-C, a user's cancel)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(StopReason) {
  return duet::EnumNames<StopReason, 3>{{{StopReason::kNone, "none"}, {StopReason::kTimeLimit, "time_limit"}, {StopReason::kInterrupted, "interrupted"}}};
}

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops (no deadline, no cancel flag).
  Termination() = default;
  /// Stops `seconds` from now (+infinity or any value above kUnlimitedSeconds: no
  /// deadline) or when `cancel` (may be null; must outlive every copy) is set.
  /// Throws duet::InputError for NaN or a negative `seconds`; 0 is allowed (already
  /// expired: the computation returns at its first check).
  static Termination after(double seconds, const CancelFlag* cancel = nullptr);
  /// Stops when `cancel` is set (no deadline).
  static Termination onCancel(const CancelFlag* cancel);

  /// The same cancel flag and the earlier of this deadline and `seconds` from now.
  /// `seconds` <= 0 or NaN gives an expired deadline; +infinity keeps this one.
  Termination within(double seconds) const;

  /// Whether to stop now: the cancel flag is set or the deadline has passed.
  bool stop() const noexcept { return reason() != StopReason::kNone; }
  /// The cancel flag first (an interrupt is reported as such even past the deadline).
  StopReason reason() const noexcept {
    if (cancel_ && cancel_->requested()) return StopReason::kInterrupted;
    if (limited_ && Clock::now() >= at_) return StopReason::kTimeLimit;
    return StopReason::kNone;
  }
  bool interrupted() const noexcept { return cancel_ && cancel_->requested(); }
  bool expired() const noexcept { return limited_ && Clock::now() >= at_; }

  /// Seconds left before the deadline (>= 0; +infinity without one). Ignores the flag.
  double remainingSeconds() const noexcept;
  bool hasDeadline() const noexcept { return limited_; }
  Clock::time_point deadline() const noexcept { return at_; }
  const CancelFlag* cancelFlag() const noexcept { return cancel_; }

  /// Limits above this many seconds (about 31 years) count as no limit.
  static constexpr double kUnlimitedSeconds = 1e9;

 private:
  Clock::time_point at_{};
  bool limited_ = false;
  const CancelFlag* cancel_ = nullptr;
};

/// A check for hot loops: stop() reads the clock only every `every`-th call (the flag
/// and the clock are sticky once they said stop). Not thread-safe; one per loop.
class TerminationPoll {
 public:
  explicit TerminationPoll(const Termination& term, std::uint32_t every = 64) : term_(term), every_(every) {}
  bool stop() {
    if (stopped_) return true;
    if (++count_ < every_) return false;
    count_ = 0;
    stopped_ = term_.stop();
    return stopped_;
  }
  StopReason reason() const noexcept { return term_.reason(); }

 private:
  const Termination& term_;
  std::uint32_t every_;
  std::uint32_t count_ = 0;
  bool stopped_ = false;
};

/// The process-wide flag that installInterruptHandler's SIGINT handler sets.
CancelFlag& interruptFlag() noexcept;
/// Install a SIGINT handler that sets interruptFlag(); a second Ctrl-C while the
/// flag is already set restores the default action and re-raises (kills the process).
/// Idempotent. For commands; a library never installs it by itself.
void installInterruptHandler();

}  // namespace duet
