// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/notify.h"

#include <algorithm>
#include <cstdlib>

#include "daemon/service/log.h"

#if AE_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace ae::daemon {

std::string ready_message(std::string_view status) {
  std::string m = "READY=1";
  if (!status.empty()) m += "\nSTATUS=" + std::string(status);
  return m;
}

std::string reloading_message(ClockTime monotonic, std::string_view status) {
  const auto usec = std::chrono::duration_cast<std::chrono::microseconds>(monotonic).count();
  std::string m = "RELOADING=1\nMONOTONIC_USEC=" + std::to_string(usec);
  if (!status.empty()) m += "\nSTATUS=" + std::string(status);
  return m;
}

std::optional<std::chrono::microseconds> watchdog_ping_interval(std::uint64_t watchdog_usec) {
  if (watchdog_usec == 0) return std::nullopt;
  return std::chrono::microseconds(std::max<std::uint64_t>(watchdog_usec / 2, 1000));
}

Notifier::Notifier() {
#if AE_HAVE_SYSTEMD
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && *socket != '\0';
  std::uint64_t usec = 0;
  // > 0 only when $WATCHDOG_USEC is set and $WATCHDOG_PID (if set) is this process.
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ = watchdog_ping_interval(usec);
#endif
}

void Notifier::ready(std::string_view status) { send(ready_message(status)); }
void Notifier::reloading(ClockTime monotonic, std::string_view status) { send(reloading_message(monotonic, status)); }
void Notifier::stopping() { send("STOPPING=1"); }
void Notifier::status(std::string_view status) { send("STATUS=" + std::string(status)); }
void Notifier::watchdog() { send("WATCHDOG=1"); }

void Notifier::send(const std::string& message) {
  if (!enabled_) return;
#if AE_HAVE_SYSTEMD
  const int r = sd_notify(0, message.c_str());
  if (r < 0)
    log_warning("failed to notify systemd (" + message.substr(0, message.find('\n')) + "): errno " +
                std::to_string(-r));
#else
  (void)message;
#endif
}

}  // namespace ae::daemon
