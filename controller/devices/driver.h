// SPDX-License-Identifier: GPL-2.0-or-later
// The uniform device model: what every light can do (Capabilities), what it is asked to show
// (Frame), and the Driver seam, a thin composition of one family's pure encoder with one link.
// Drivers do blocking I/O; only the Writer (writer.h) calls them, on its own schedule.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::controller {

using Millis = std::chrono::milliseconds;

struct Capabilities {
  std::uint32_t channel_max = 255;   // native full scale per channel (255, 100 %, PWM cycle ...)
  std::string colour_order = "rgb"; // wire order of the channels ("grb", "rbg" ...), informative
  bool has_white = false;           // a fourth (white) channel; else white is folded into R, G, B
  bool device_fade = false;         // the device runs fades itself (blink(1) 'c', Modbus fade register)
  Millis max_device_fade{0};        // longest fade the device takes in one command (longer: refused)
  Millis keepalive{0};              // call Driver::keep_alive() this often (0 = never)
  Millis refresh{0};                // re-send the last frame this often (0 = never)
  Millis min_gap{0};                // at least this long between writes
  int led_count = 1;
  double gamma = 1.0;               // curve the device applies itself (1.0 = levels are duty)
  bool readable = false;            // Driver::read() can report the shown colour
};

/// What a light is asked to show: 16-bit drive levels (linear light) and a transition time.
struct Frame {
  fw::Rgbw16 colour;
  Millis fade{0};
  friend bool operator==(const Frame&, const Frame&) = default;
};

/// A fade the device runs itself must be one it can run: refuses (ErrorKind::invalid_input,
/// naming the device and both times) a negative fade and one longer than
/// `caps.max_device_fade`, instead of clamping it. The Writer streams longer fades on the host.
[[nodiscard]] inline Status check_device_fade(const std::string& name, const Capabilities& caps, Millis fade) {
  if (fade.count() < 0)
    return fail(ErrorKind::invalid_input, "failed to write " + name + ": fade " + std::to_string(fade.count()) +
                                              " ms is negative");
  if (caps.device_fade && fade > caps.max_device_fade)
    return fail(ErrorKind::invalid_input, "failed to write " + name + ": fade " + std::to_string(fade.count()) +
                                              " ms is longer than the " + std::to_string(caps.max_device_fade.count()) +
                                              " ms the device can run");
  return ok();
}

class Driver {
 public:
  virtual ~Driver() = default;
  /// "blink1 2000ab12", "modbus-tcp://127.0.0.1:1502/1": the name every error carries.
  [[nodiscard]] virtual const std::string& name() const = 0;
  [[nodiscard]] virtual const Capabilities& capabilities() const = 0;
  /// (Re)open the link; closes a stale one first.
  [[nodiscard]] virtual Status open() = 0;
  virtual void close() = 0;
  /// False when never opened or closed. A lost device shows in the kind of the error a call
  /// returns (ErrorKind::device_gone, timeout, io); the Writer then closes and reopens.
  [[nodiscard]] virtual bool is_open() const = 0;
  /// Show `frame` (the full state: every channel). Fades are passed to the device only when
  /// capabilities().device_fade; the Writer streams host-side fades otherwise.
  [[nodiscard]] virtual Status write(const Frame& frame) = 0;
  /// The family's keep-alive or watchdog re-arm (Kuando keep-alive, blink(1) server tickle).
  [[nodiscard]] virtual Status keep_alive() = 0;
  /// The colour the device reports (capabilities().readable), in 16-bit levels.
  [[nodiscard]] virtual Result<fw::Rgbw16> read() = 0;
};

}  // namespace ae::controller
