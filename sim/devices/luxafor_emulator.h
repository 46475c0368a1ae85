// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Luxafor Flag / Orb / Mute behind HidLink (devices.md §3.3): output reports without a
// report id (hidapi buffer 00 + 8 bytes), six LEDs with selectors FF all, 41 back, 42 front,
// 01..06 one LED; modes 1 static, 2 fade (device-side), 3 strobe, 4 wave, 6 pattern. The Mute's
// button arrives as input report 83 00|01.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct LuxaforOptions {
  /// Time per unit of the fade "time" byte and of the strobe "speed" byte. devices.md gives no
  /// unit (unverified); 10 ms keeps a 255 fade near the 2.5 s seen on hardware demos.
  ClockTime unit = std::chrono::milliseconds{10};
  std::string product = "Flag";
};

class LuxaforEmulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kBufferSize = 9;  // 00 + 8-byte report
  static constexpr std::size_t kLeds = 6;        // 1..3 front, 4..6 back

  explicit LuxaforEmulator(const Clock& clock, LuxaforOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "luxafor " + options_.product + " emulator"; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// Drive levels of LED `index` (0-based) at `t`.
  [[nodiscard]] Levels led_at(std::size_t index, ClockTime t) const;
  /// The last mode byte received (1 static, 2 fade, 3 strobe, 4 wave, 6 pattern).
  [[nodiscard]] std::uint8_t last_mode() const { return last_mode_; }
  /// Press or release the Mute's button: queues input report 83 01|00.
  void set_button(bool pressed);

 private:
  struct Strobe {
    ClockTime start{0};
    ClockTime half_period{0};
    int repeat = 0;
    Levels colour{};
  };
  [[nodiscard]] Result<std::vector<std::size_t>> select(std::uint8_t selector) const;
  void settle(ClockTime now);

  const Clock& clock_;
  LuxaforOptions options_;
  PlugState plug_;
  std::array<Fade, kLeds> leds_{};
  std::array<std::optional<Strobe>, kLeds> strobes_{};
  std::uint8_t last_mode_ = 0;
  std::deque<Bytes> input_;
};

}  // namespace ae::sim
