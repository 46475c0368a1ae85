// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Embrava Blynclight (and the Plantronics rebadge) behind HidLink (devices.md §3.5):
// write-only output report `00 R B G flags music vol FF 22` (note R, B, G order). flags: bit7 off,
// bit6 dim, bit5 flash, bits 4..2 speed 1/2/4 = slow/medium/fast. No device fades.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct BlynclightOptions {
  double dim_factor = 0.5;  // light in dim mode relative to full (unverified)
  /// Flash half-periods for speed slow / medium / fast (unverified: not in the reference).
  ClockTime slow = std::chrono::milliseconds{1000};
  ClockTime medium = std::chrono::milliseconds{500};
  ClockTime fast = std::chrono::milliseconds{250};
};

class BlynclightEmulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kBufferSize = 9;

  explicit BlynclightEmulator(const Clock& clock, BlynclightOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "blynclight emulator"; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// The colour as R, G, B (reordered from the wire's R, B, G).
  [[nodiscard]] std::array<std::uint8_t, 3> rgb() const { return rgb_; }
  [[nodiscard]] std::uint8_t flags() const { return flags_; }
  [[nodiscard]] std::uint8_t music() const { return music_; }
  [[nodiscard]] std::uint8_t volume() const { return volume_; }

 private:
  const Clock& clock_;
  BlynclightOptions options_;
  PlugState plug_;
  std::array<std::uint8_t, 3> rgb_{};
  std::uint8_t flags_ = 0x80;  // power-on: off
  std::uint8_t music_ = 0;
  std::uint8_t volume_ = 0;
  ClockTime since_{0};
};

}  // namespace ae::sim
