// SPDX-License-Identifier: GPL-2.0-or-later
// The frame loop's time (devices.md §10): frame k is due at start + k x period on CLOCK_MONOTONIC,
// absolute deadlines, so a late frame is skipped rather than shifting every later one (no drift).
// MonotonicClock is the ae::Clock the daemon gives the engine and every Writer: CLOCK_MONOTONIC
// itself, so its values are the timerfd's and systemd's MONOTONIC_USEC.
#pragma once

#include <chrono>

#include "common/clock/clock.h"
#include "firmware_iface/core/result.h"

namespace ae::daemon {

/// CLOCK_MONOTONIC since boot.
class MonotonicClock final : public Clock {
 public:
  [[nodiscard]] ClockTime now() const override;
};

/// The first frame deadline start + k x period that is later than `now` (k >= 1). Pure.
/// `period` must be > 0.
[[nodiscard]] ClockTime next_frame(ClockTime start, ClockTime period, ClockTime now);

/// A timerfd on CLOCK_MONOTONIC armed at absolute times; readable when the deadline passed.
class FrameTimer {
 public:
  [[nodiscard]] static Result<FrameTimer> open();
  FrameTimer(FrameTimer&& other) noexcept;
  FrameTimer& operator=(FrameTimer&&) = delete;
  FrameTimer(const FrameTimer&) = delete;
  ~FrameTimer();

  [[nodiscard]] int fd() const { return fd_; }
  /// Fire at `deadline` (a MonotonicClock time); a deadline already past fires at once.
  [[nodiscard]] Status arm(ClockTime deadline);
  /// Clear the readable state after poll() said so.
  void acknowledge();

 private:
  explicit FrameTimer(int fd) : fd_{fd} {}
  int fd_ = -1;
};

}  // namespace ae::daemon
