// SPDX-License-Identifier: GPL-2.0-or-later
// Periodic rescan for transports without hot-plug (hidapi 0.13.1, libusb without
// LIBUSB_CAP_HAS_HOTPLUG): diff the set of present devices between scans. Pure apart from the
// injected enumerate function, so tests drive it with a fake clock and fake device lists.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/clock/clock.h"
#include "firmware_iface/core/result.h"

namespace ae::controller {

struct PresenceChange {
  enum class Kind { arrived, left };
  Kind kind;
  std::string key;  // stable identity: "27b8:01ed/2000ab12" (VID:PID/serial), never a path
  friend bool operator==(const PresenceChange&, const PresenceChange&) = default;
};

class PresenceTracker {
 public:
  using Enumerate = std::function<Result<std::vector<std::string>>()>;

  /// @param[in] enumerate  returns the keys of the devices present now
  /// @param[in] period     time between scans (node-busylight uses 2 s)
  PresenceTracker(Enumerate enumerate, std::chrono::milliseconds period);

  /// Scan if `now` (of one ae::Clock) is at or past the next scan time; returns the changes since the last scan.
  /// An enumeration error leaves the known set unchanged and is returned.
  [[nodiscard]] Result<std::vector<PresenceChange>> tick(ClockTime now);
  /// When the next scan is due.
  [[nodiscard]] ClockTime next_scan() const { return next_; }
  [[nodiscard]] const std::set<std::string>& present() const { return present_; }

 private:
  Enumerate enumerate_;
  std::chrono::milliseconds period_;
  std::optional<ClockTime> last_;
  ClockTime next_{};
  std::set<std::string> present_;
};

}  // namespace ae::controller
