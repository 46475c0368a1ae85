// SPDX-License-Identifier: GPL-2.0-or-later
// One Writer per device (devices.md §7): the caller submits frames and never blocks; the
// Writer's tick() does the device I/O on whoever drives it (a WriterThread, or the daemon's
// event loop), with the time (`ae::ClockTime` of one `ae::Clock`) passed in, so tests run it on a fake clock.
//
// Rules: only the latest frame is sent (a newer submit replaces an unsent one); at least
// `min_gap` between writes; the last state re-sent every `refresh`; Driver::keep_alive() every
// `keepalive`; host-side fades streamed for devices without their own (and for fades longer
// than the device's own can be); on an error the device
// is closed and reopened with exponential backoff (never giving up) and the full state replayed.
// Which error closes the device is decided by its ae::ErrorKind: device_gone, timeout and io at
// once, others (a request the device refused) after `failures_before_reopen` in a row.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "common/clock/clock.h"
#include "controller/devices/backoff.h"
#include "controller/devices/driver.h"

namespace ae::controller {

enum class HealthState { ok, degraded, disconnected };
[[nodiscard]] const char* to_string(HealthState state);

struct Health {
  HealthState state = HealthState::disconnected;  // until the first open succeeds
  std::string last_error;                         // empty until something failed
  int consecutive_failures = 0;
  std::optional<ClockTime> retry_at;              // when the next reopen/retry is due
};

struct WriterConfig {
  Millis min_gap{0};      // overrides nothing when 0: the larger of this and the capability is used
  Millis refresh{0};      // likewise
  Millis keepalive{0};    // likewise (0 = use the capability)
  Millis fade_step{20};   // host-side fade frame interval (50 Hz), never below min_gap
  int failures_before_reopen = 3;  // refused (not lost-link) failures in a row before closing the device
  BackoffPolicy backoff{};
  std::uint64_t seed = 0x5eed;     // jitter seed
};

struct WriterStats {
  std::uint64_t submitted = 0;
  std::uint64_t written = 0;       // frames that reached the device
  std::uint64_t superseded = 0;    // frames replaced before they were sent (latest-only rule)
  std::uint64_t keepalives = 0;
  std::uint64_t errors = 0;
  std::uint64_t opens = 0;         // successful opens, the first included
};

class Writer {
 public:
  /// @param[in] driver  used only from tick(); must outlive the Writer
  Writer(Driver& driver, WriterConfig config = {});

  /// Ask for `frame`; returns at once (thread-safe). Replaces any frame not yet sent.
  void submit(const Frame& frame);
  /// Do what is due at `now`: (re)open, write, refresh, keep-alive. Returns when tick() next
  /// has something to do (a later submit() may make it sooner).
  [[nodiscard]] ClockTime tick(ClockTime now);

  [[nodiscard]] Health health() const;          // thread-safe copy
  [[nodiscard]] WriterStats stats() const;      // thread-safe copy
  /// The last frame requested (what a reconnect replays), if any.
  [[nodiscard]] std::optional<Frame> target() const;
  [[nodiscard]] const std::string& name() const { return driver_.name(); }

  /// The effective timings (config and capabilities merged).
  [[nodiscard]] Millis min_gap() const { return min_gap_; }
  [[nodiscard]] Millis refresh() const { return refresh_; }
  [[nodiscard]] Millis keepalive() const { return keepalive_; }

 private:
  struct HostFade {
    fw::Rgbw16 from;
    fw::Rgbw16 to;
    ClockTime start;
    Millis duration;
  };
  [[nodiscard]] fw::Rgbw16 colour_at(ClockTime now) const;
  void on_error(ClockTime now, const Error& error);
  void set_state(HealthState state, const std::string& error);
  [[nodiscard]] ClockTime next_deadline(ClockTime now) const;

  Driver& driver_;
  WriterConfig config_;
  Millis min_gap_;
  Millis refresh_;
  Millis keepalive_;
  Backoff backoff_;

  mutable std::mutex mutex_;  // guards pending_, health_, stats_, target_
  std::optional<Frame> pending_;
  Health health_;
  WriterStats stats_;
  std::optional<Frame> target_;

  // worker-only state
  bool dirty_ = false;         // target_ not yet written
  bool replay_ = false;        // reopened: re-send the full state
  bool keepalive_due_ = false; // reopened: re-arm the device watchdog at once
  std::optional<HostFade> fade_;
  fw::Rgbw16 shown_{};
  std::optional<ClockTime> last_write_;
  std::optional<ClockTime> last_keepalive_;
  std::optional<ClockTime> retry_at_;
};

}  // namespace ae::controller
