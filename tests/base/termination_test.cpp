#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <thread>

#include "duet/base/error.h"
#include "duet/base/termination.h"

using duet::CancelFlag;
using duet::StopReason;
using duet::Termination;

TEST_CASE("a default Termination never stops", "[base]") {
  const Termination t;
  CHECK_FALSE(t.stop());
  CHECK(t.reason() == StopReason::kNone);
  CHECK(std::isinf(t.remainingSeconds()));
  CHECK_FALSE(t.hasDeadline());
}

TEST_CASE("Termination::after expires after its time", "[base]") {
  const Termination t = Termination::after(0.05);
  CHECK(t.hasDeadline());
  CHECK(t.remainingSeconds() <= 0.05);
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  CHECK(t.stop());
  CHECK(t.reason() == StopReason::kTimeLimit);
  CHECK(t.remainingSeconds() == 0.0);
  CHECK(Termination::after(0.0).stop());
}

TEST_CASE("Termination::after rejects NaN and negative limits, treats huge ones as none", "[base]") {
  CHECK_THROWS_AS(Termination::after(-1.0), duet::InputError);
  CHECK_THROWS_AS(Termination::after(std::nan("")), duet::InputError);
  CHECK_FALSE(Termination::after(std::numeric_limits<double>::infinity()).hasDeadline());
  CHECK_FALSE(Termination::after(1e300).hasDeadline());
}

TEST_CASE("the cancel flag stops a Termination and wins over the deadline", "[base]") {
  CancelFlag flag;
  const Termination t = Termination::after(0.0, &flag);
  CHECK(t.reason() == StopReason::kTimeLimit);
  flag.request();
  CHECK(t.reason() == StopReason::kInterrupted);
  CHECK(t.interrupted());
  flag.reset();
  const Termination c = Termination::onCancel(&flag);
  CHECK_FALSE(c.stop());
  flag.request();
  CHECK(c.stop());
}

TEST_CASE("within takes the earlier deadline and keeps the cancel flag", "[base]") {
  CancelFlag flag;
  const Termination outer = Termination::after(100.0, &flag);
  const Termination inner = outer.within(0.01);
  CHECK(inner.remainingSeconds() <= 0.01);
  CHECK(outer.within(1000.0).deadline() == outer.deadline());
  CHECK(Termination().within(5.0).hasDeadline());
  CHECK_FALSE(Termination().within(std::numeric_limits<double>::infinity()).hasDeadline());
  CHECK(outer.within(0.0).stop());
  CHECK(inner.cancelFlag() == &flag);
  flag.request();
  CHECK(outer.within(1000.0).interrupted());
}

TEST_CASE("TerminationPoll reads the condition every k-th call and stays stopped", "[base]") {
  CancelFlag flag;
  const Termination t = Termination::onCancel(&flag);
  duet::TerminationPoll poll(t, 4);
  flag.request();
  int calls = 0;
  while (!poll.stop()) ++calls;
  CHECK(calls == 3);
  flag.reset();
  CHECK(poll.stop());
}

TEST_CASE("the SIGINT handler sets the interrupt flag", "[base]") {
  duet::installInterruptHandler();
  duet::interruptFlag().reset();
  std::raise(SIGINT);
  CHECK(duet::interruptFlag().requested());
  duet::interruptFlag().reset();
}

TEST_CASE("duet errors share one base", "[base]") {
  CHECK_THROWS_AS(throw duet::InputError("x"), duet::Error);
  CHECK_THROWS_AS(throw duet::InternalError("x"), duet::Error);
  CHECK_THROWS_AS(throw duet::InputError("x"), std::runtime_error);
  CHECK(std::string(duet::toString(StopReason::kInterrupted)) == "interrupted");
}
