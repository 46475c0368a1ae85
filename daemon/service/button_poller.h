// SPDX-License-Identifier: GPL-2.0-or-later
// Visitor buttons (issue 8 §1): each station's button polled at ~20 Hz through controller::Button
// on a thread of its own, so a slow or absent Modbus device never delays a frame. A press is the
// rising edge (released -> pressed); holding the button down fires once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "controller/devices/links.h"
#include "firmware_iface/core/result.h"

namespace ae::daemon {

/// Rising-edge detection, pure: true when `now` is pressed and `before` was not.
[[nodiscard]] constexpr bool pressed_edge(bool before, bool now) { return now && !before; }

struct ButtonSpec {
  std::size_t station = 0;
  std::string address;  // contract §3: modbus-tcp://HOST:PORT/UNIT?discrete=N | ?coil=N
};

class ButtonPoller {
 public:
  /// Parses every address first (an error names it); starts the thread when there is a button.
  /// @param[in] links  must outlive the poller
  [[nodiscard]] static Result<std::unique_ptr<ButtonPoller>> start(std::vector<ButtonSpec> buttons,
                                                                   controller::LinkProvider& links,
                                                                   std::function<void(std::size_t)> on_press,
                                                                   std::chrono::milliseconds period);
  ~ButtonPoller();  // stops and joins
  ButtonPoller(const ButtonPoller&) = delete;
  ButtonPoller& operator=(const ButtonPoller&) = delete;

  /// Whether this build can poll buttons (controller::Button is there).
  [[nodiscard]] static bool supported();

 private:
  struct Impl;
  explicit ButtonPoller(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ae::daemon
