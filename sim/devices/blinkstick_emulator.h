// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Agile Innovative BlinkStick behind HidLink (devices.md §3.2): feature reports only,
// id 1 = LED 0 in R,G,B, id 5 = one LED, ids 6..9 = a frame of 8/16/32/64 LEDs in G,R,B order,
// id 4 = mode (0 normal, 1 inverse, 2 WS2812), ids 2/3 = 32-byte name/data, id 0x81 = LED count.
// No device-side fades: the host streams frames.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct BlinkStickOptions {
  std::size_t leds = 8;           // 1 original, 2 Nano, 8 Square/Strip, 32 Flex, 64 max
  std::uint8_t mode = 0;          // power-on mode (EEPROM)
  std::string serial = "BS000001-3.0";
};

class BlinkStickEmulator final : public HidLink, public EmulatedDevice {
 public:
  /// @param[in] clock  unused (no device-side timing); taken for a uniform constructor
  explicit BlinkStickEmulator(const Clock& clock, BlinkStickOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "blinkstick emulator " + options_.serial; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// The host-side value of LED `index` (R, G, B as sent, before the mode's inversion).
  [[nodiscard]] std::array<std::uint8_t, 3> led(std::size_t index) const { return leds_.at(index); }
  [[nodiscard]] std::uint8_t mode() const { return mode_; }
  /// Number of times the mode was written (each write flashes the LEDs for 10 ms on hardware).
  [[nodiscard]] int mode_writes() const { return mode_writes_; }

 private:
  BlinkStickOptions options_;
  PlugState plug_;
  std::vector<std::array<std::uint8_t, 3>> leds_;
  std::uint8_t mode_ = 0;
  int mode_writes_ = 0;
  std::array<std::uint8_t, 32> name_{};
  std::array<std::uint8_t, 32> data_{};
};

}  // namespace ae::sim
