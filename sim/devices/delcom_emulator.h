// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Delcom USB visual indicator (904xxx / 907xxx) behind HidLink (devices.md §3.6):
// 8-byte feature reports whose byte 0 is the major command and the report id. Writes
// `65 minor LSB MSB 00 00 00 00`: minor 02 port 1 (active low), 0C reset/set pins (reset wins),
// 22 PWM of one pin in percent. Reads 0A (firmware info) and 64 (ports). Pins: P1.0 green,
// P1.1 red, P1.2 blue, P1.3 buzzer. No device fades.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct DelcomOptions {
  std::uint32_t serial = 0x00012345;
  std::uint8_t version = 58;
  std::uint8_t day = 1, month = 6, year = 15;  // firmware date, year - 2000
};

class DelcomEmulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kReportSize = 8;

  explicit DelcomEmulator(const Clock& clock, DelcomOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "delcom emulator " + std::to_string(options_.serial); }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// Port 1 latch as on the wire (active low: a 0 bit lights the pin).
  [[nodiscard]] std::uint8_t port1() const { return port1_; }
  /// PWM percent of pins 0..3.
  [[nodiscard]] std::uint8_t pwm(std::size_t pin) const { return pwm_.at(pin); }
  [[nodiscard]] bool pin_on(std::size_t pin) const { return (port1_ & (1U << pin)) == 0; }
  /// Last value sent with a minor this emulator only records (flash, duty, prescaler, sync, buzzer).
  [[nodiscard]] const std::map<std::uint8_t, std::array<std::uint8_t, 2>>& recorded() const { return recorded_; }

 private:
  DelcomOptions options_;
  PlugState plug_;
  std::uint8_t port1_ = 0xFF;  // all pins high: all off
  std::array<std::uint8_t, 4> pwm_{};
  std::map<std::uint8_t, std::array<std::uint8_t, 2>> recorded_;
};

}  // namespace ae::sim
