// SPDX-License-Identifier: GPL-2.0-or-later
// systemd Type=notify (devices.md §9) through libsystemd's sd_notify: READY=1 once the start
// scene is shown, RELOADING=1 (+ MONOTONIC_USEC) then READY=1 around a reload, STOPPING=1 on
// SIGTERM, WATCHDOG=1 from the frame loop at half of $WATCHDOG_USEC. Without $NOTIFY_SOCKET (or
// built with AE_WITH_SYSTEMD=OFF) every call does nothing, so the daemon runs the same by hand.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "common/clock/clock.h"

namespace ae::daemon {

/// The notify messages, pure (tests compare them with what a fake NOTIFY_SOCKET receives).
[[nodiscard]] std::string ready_message(std::string_view status);
/// `monotonic` is CLOCK_MONOTONIC (what systemd 253+ compares MONOTONIC_USEC with).
[[nodiscard]] std::string reloading_message(ClockTime monotonic, std::string_view status);
/// Half of a watchdog timeout in microseconds (systemd's advice), at least 1 ms; nullopt for 0.
[[nodiscard]] std::optional<std::chrono::microseconds> watchdog_ping_interval(std::uint64_t watchdog_usec);

class Notifier {
 public:
  /// Reads $NOTIFY_SOCKET and $WATCHDOG_USEC/$WATCHDOG_PID (through sd_watchdog_enabled) once.
  Notifier();

  /// A notify socket is set and the build has libsystemd.
  [[nodiscard]] bool enabled() const { return enabled_; }
  /// How often the loop must send WATCHDOG=1; nullopt when systemd asked for no watchdog.
  [[nodiscard]] std::optional<std::chrono::microseconds> watchdog_interval() const { return watchdog_; }

  void ready(std::string_view status);
  void reloading(ClockTime monotonic, std::string_view status);
  void stopping();
  void status(std::string_view status);
  void watchdog();

 private:
  void send(const std::string& message);

  bool enabled_ = false;
  std::optional<std::chrono::microseconds> watchdog_;
};

}  // namespace ae::daemon
