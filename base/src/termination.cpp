#include "duet/base/termination.h"

#include <cmath>
#include <csignal>
#include <string>

#include "duet/base/error.h"

namespace duet {

Termination Termination::after(double seconds, const CancelFlag* cancel) {
  if (std::isnan(seconds) || seconds < 0.0) {
    throw InputError("time limit must be a number >= 0 seconds, got " + std::to_string(seconds));
  }
  Termination t;
  t.cancel_ = cancel;
  if (seconds <= kUnlimitedSeconds) {
    t.limited_ = true;
    t.at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  return t;
}

Termination Termination::onCancel(const CancelFlag* cancel) {
  Termination t;
  t.cancel_ = cancel;
  return t;
}

Termination Termination::within(double seconds) const {
  Termination t = *this;
  if (std::isnan(seconds) || seconds <= 0.0) {
    t.limited_ = true;
    t.at_ = Clock::now();
    return t;
  }
  if (seconds > kUnlimitedSeconds) return t;
  const Clock::time_point at =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  if (!t.limited_ || at < t.at_) {
    t.limited_ = true;
    t.at_ = at;
  }
  return t;
}

double Termination::remainingSeconds() const noexcept {
  if (!limited_) return std::numeric_limits<double>::infinity();
  const double left = std::chrono::duration<double>(at_ - Clock::now()).count();
  return left > 0.0 ? left : 0.0;
}

CancelFlag& interruptFlag() noexcept {
  static CancelFlag flag;
  return flag;
}

namespace {
void duetOnSigint(int sig) {
  CancelFlag& flag = interruptFlag();
  if (flag.requested()) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  flag.request();
}
}  // namespace

void installInterruptHandler() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction sa {};
  sa.sa_handler = duetOnSigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
}

}  // namespace duet
