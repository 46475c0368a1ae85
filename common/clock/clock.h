// SPDX-License-Identifier: GPL-2.0-or-later
// The one time base of the project. Code that waits, fades, refreshes or times out asks the
// Clock it was given and never reads a system clock itself, so tests drive it by advancing a
// FakeClock and the executables run the same code on a SteadyClock. Used by the controller's
// writers and the simulator's emulators alike.
#pragma once

#include <chrono>

namespace ae {

/// Time since a clock's epoch (its t = 0), in nanoseconds. A duration, so instants of one
/// clock subtract and compare directly and tests can write `ClockTime{0}`.
using ClockTime = std::chrono::nanoseconds;

class Clock {
 public:
  virtual ~Clock() = default;
  /// The current time since this clock's epoch; never decreases.
  [[nodiscard]] virtual ClockTime now() const = 0;
};

/// Real monotonic time (std::chrono::steady_clock), with t = 0 at construction.
class SteadyClock final : public Clock {
 public:
  SteadyClock() : epoch_{std::chrono::steady_clock::now()} {}
  [[nodiscard]] ClockTime now() const override {
    return std::chrono::duration_cast<ClockTime>(std::chrono::steady_clock::now() - epoch_);
  }

 private:
  std::chrono::steady_clock::time_point epoch_;
};

/// A clock that moves only when told to: tests advance it between steps.
class FakeClock final : public Clock {
 public:
  explicit FakeClock(ClockTime start = ClockTime{0}) : now_{start} {}
  [[nodiscard]] ClockTime now() const override { return now_; }
  /// Move forward by `step` (negative steps are ignored: time never goes back).
  void advance(ClockTime step) {
    if (step > ClockTime{0}) now_ += step;
  }
  /// Jump to absolute time `t` if it is later than now.
  void set(ClockTime t) {
    if (t > now_) now_ = t;
  }

 private:
  ClockTime now_;
};

/// Seconds as a double, for logs and JSON.
[[nodiscard]] inline double seconds(ClockTime t) { return std::chrono::duration<double>(t).count(); }

}  // namespace ae
