// SPDX-License-Identifier: GPL-2.0-or-later
// The time base of every emulator. Emulators never read a system clock themselves: they ask the
// Clock they were given, so tests drive fades, keep-alives and watchdogs by advancing a
// VirtualClock, and edutainer-sim runs the same code on a SteadyClock.
#pragma once

#include <chrono>

namespace ae::sim {

/// Time since the clock's epoch (the emulator world's t = 0), in nanoseconds.
using SimTime = std::chrono::nanoseconds;

class Clock {
 public:
  virtual ~Clock() = default;
  /// The current time since this clock's epoch; never decreases.
  [[nodiscard]] virtual SimTime now() const = 0;
};

/// A clock that moves only when told to: tests advance it between commands.
class VirtualClock final : public Clock {
 public:
  explicit VirtualClock(SimTime start = SimTime{0}) : now_{start} {}
  [[nodiscard]] SimTime now() const override { return now_; }
  /// Move forward by `step` (negative steps are ignored: time never goes back).
  void advance(SimTime step) {
    if (step > SimTime{0}) now_ += step;
  }
  /// Jump to absolute time `t` if it is later than now.
  void set(SimTime t) {
    if (t > now_) now_ = t;
  }

 private:
  SimTime now_;
};

/// Real monotonic time, with t = 0 at construction.
class SteadyClock final : public Clock {
 public:
  SteadyClock() : epoch_{std::chrono::steady_clock::now()} {}
  [[nodiscard]] SimTime now() const override {
    return std::chrono::duration_cast<SimTime>(std::chrono::steady_clock::now() - epoch_);
  }

 private:
  std::chrono::steady_clock::time_point epoch_;
};

/// Seconds as a double, for logs and JSON.
[[nodiscard]] inline double seconds(SimTime t) { return std::chrono::duration<double>(t).count(); }

}  // namespace ae::sim
