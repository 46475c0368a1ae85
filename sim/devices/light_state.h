// SPDX-License-Identifier: GPL-2.0-or-later
// What an emulated light emits, the shared vocabulary between the device emulators and the
// optical simulator (the light shining on a print).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "common/clock/clock.h"

namespace ae::sim {

/// Emitted light per channel, linear in radiant power, 0 = off, 1 = the channel at full drive.
/// `w` is a white channel (0 on RGB-only devices).
struct LightState {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double w = 0.0;
  friend bool operator==(const LightState&, const LightState&) = default;
};

/// Largest per-channel difference between two states (for "did it change" and test tolerances).
[[nodiscard]] inline double max_difference(const LightState& a, const LightState& b) {
  return std::fmax(std::fmax(std::fabs(a.r - b.r), std::fabs(a.g - b.g)),
                   std::fmax(std::fabs(a.b - b.b), std::fabs(a.w - b.w)));
}

/// How a device turns a drive level (0..1 of its range: PWM duty, register / scale) into light.
enum class Response {
  linear,   // PWM duty is proportional to emitted light (blink(1), BlinkStick, Kuando, ...)
  gamma22,  // a perceptual curve in the dimmer: light = level^2.2 (Wiren Board's "log curve")
};

/// Emitted light for a drive level in 0..1 (clamped).
[[nodiscard]] inline double emitted(double level, Response response) {
  const double x = std::fmin(1.0, std::fmax(0.0, level));
  return response == Response::gamma22 ? std::pow(x, 2.2) : x;
}

/// Anything whose light the optical simulator can look at: every emulator is one.
class LightSource {
 public:
  virtual ~LightSource() = default;
  /// The light emitted at time `t` (same epoch as the emulator's clock). For `t` at or after the
  /// last command this is exact (fades, blinking, keep-alive and watchdog expiry included).
  [[nodiscard]] virtual LightState light_at(ClockTime t) const = 0;
  /// A short name for logs and errors, e.g. "blink1 emulator".
  [[nodiscard]] virtual std::string name() const = 0;
};

/// Unplug / replug, shared by all emulators: while unplugged every link call fails as the real
/// transport does when the device is gone (hidapi -1 with ENODEV, LIBUSB_ERROR_NO_DEVICE, or a
/// dead Modbus peer), and the light is dark.
class PlugState {
 public:
  void unplug() { plugged_ = false; }
  void replug() { plugged_ = true; }
  [[nodiscard]] bool plugged() const { return plugged_; }
  /// ok() while plugged; else a device_gone error "failed to <what> on <device>: ENODEV (device unplugged)".
  [[nodiscard]] Status check(std::string_view device, std::string_view what) const {
    if (plugged_) return ok();
    return fail(ErrorKind::device_gone,
                "failed to " + std::string(what) + " on " + std::string(device) + ": ENODEV (device unplugged)");
  }

 private:
  bool plugged_ = true;
};

}  // namespace ae::sim
