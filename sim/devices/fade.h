// SPDX-License-Identifier: GPL-2.0-or-later
// Device-side fades and the emulated-device interface shared by every family.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "common/clock/clock.h"
#include "sim/devices/light_state.h"

namespace ae::sim {

/// Drive levels of one LED, 0..1 per channel, in the order r, g, b, w.
using Levels = std::array<double, 4>;

/// One LED's linear fade in drive levels (firmware fades step through PWM values, as blink(1),
/// Luxafor mode 2 and Modbus dimmers do): `from` at `start`, `to` at `start + length`.
class Fade {
 public:
  /// Jump to `target` at once (a fade of zero length).
  void set(ClockTime now, const Levels& target) { start_fade(now, target, ClockTime{0}); }
  /// Start fading from the current level at `now` to `target` over `length`.
  void start_fade(ClockTime now, const Levels& target, ClockTime length) {
    from_ = at(now);
    to_ = target;
    start_ = now;
    length_ = length < ClockTime{0} ? ClockTime{0} : length;
  }
  /// Levels at time `t` (before the fade started: its start level).
  [[nodiscard]] Levels at(ClockTime t) const {
    if (t >= start_ + length_ || length_ == ClockTime{0}) return t < start_ ? from_ : to_;
    if (t <= start_) return from_;
    const double u = seconds(t - start_) / seconds(length_);
    Levels out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = from_[i] + (to_[i] - from_[i]) * u;
    return out;
  }
  [[nodiscard]] const Levels& target() const { return to_; }
  [[nodiscard]] bool fading_at(ClockTime t) const { return t >= start_ && t < start_ + length_; }
  [[nodiscard]] ClockTime end() const { return start_ + length_; }

 private:
  Levels from_{};
  Levels to_{};
  ClockTime start_{0};
  ClockTime length_{0};
};

/// The light of several LEDs seen together: the mean of their emitted light, so all LEDs at full
/// drive give 1.0 per channel.
[[nodiscard]] inline LightState mean_light(const std::vector<Levels>& leds, Response response) {
  LightState s;
  if (leds.empty()) return s;
  for (const Levels& l : leds) {
    s.r += emitted(l[0], response);
    s.g += emitted(l[1], response);
    s.b += emitted(l[2], response);
    s.w += emitted(l[3], response);
  }
  const auto n = static_cast<double>(leds.size());
  return {s.r / n, s.g / n, s.b / n, s.w / n};
}

/// Drive level of an 8-bit value.
[[nodiscard]] inline double level8(unsigned v) { return static_cast<double>(v) / 255.0; }

/// Every emulator: a light source that can be unplugged and replugged. Replugging is a power
/// cycle: the device comes back in its power-on state (dark), as real hardware does.
class EmulatedDevice : public LightSource {
 public:
  virtual void unplug() = 0;
  virtual void replug() = 0;
  [[nodiscard]] virtual bool plugged() const = 0;
};

}  // namespace ae::sim
