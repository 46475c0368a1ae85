// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Anyma uDMX USB-DMX interface behind UsbLink, with the DMX fixtures it drives.
// Wire protocol (not covered by devices.md; from the uDMX firmware's command list): vendor
// requests to the device, bmRequestType 0x40,
//   bRequest 1 SetSingleChannel: wValue = value, wIndex = channel (0-based), no data
//   bRequest 2 SetChannelRange:  wValue = channel count, wIndex = first channel, data = values
// The interface keeps a 512-slot universe and retransmits it by itself; a fixture profile maps
// slots to light. DMX counts as lost after 1 s without a packet (devices.md §4): the fixture
// then holds or blacks out as its profile says.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/link/usb_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

/// One DMX fixture on the universe.
struct DmxFixture {
  enum class OnLoss { hold, blackout };
  std::string name = "par";
  std::uint16_t address = 1;     ///< DMX start address, 1..512
  /// One letter per slot from `address`: R, G, B, W colour, D master dimmer, '-' unused; the
  /// lower-case letter of a role is its fine slot (16-bit: "RrGgBb" = coarse, fine per colour).
  std::string layout = "RGB";
  OnLoss on_loss = OnLoss::blackout;
};

/// A fixture from a configs/devices/dmx-fixtures.toml profile (the profile is data; the slots are
/// read back by this emulator's own layout parsing, not by fw::dmx::decode).
/// @param[in] address  DMX start address, 1..512
[[nodiscard]] DmxFixture fixture_from_profile(const fw::dmx::FixtureProfile& profile, std::uint16_t address,
                                              DmxFixture::OnLoss on_loss = DmxFixture::OnLoss::blackout);

struct UdmxOptions {
  std::vector<DmxFixture> fixtures{DmxFixture{}};
  /// The uDMX retransmits its buffer without host traffic; false models interfaces that only
  /// send when the host writes (then DMX is lost 1 s after the last write).
  bool retransmits = true;
  ClockTime loss_after = std::chrono::seconds{1};
};

class UdmxEmulator final : public UsbLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kUniverse = 512;
  static constexpr std::uint8_t kRequestType = 0x40;  // vendor | host-to-device | device
  static constexpr std::uint8_t kSetSingleChannel = 1;
  static constexpr std::uint8_t kSetChannelRange = 2;

  explicit UdmxEmulator(const Clock& clock, UdmxOptions options = {});

  [[nodiscard]] Status control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) override;
  [[nodiscard]] Result<Bytes> control_in(const ControlSetup& setup, std::uint16_t length) override;

  /// Mean light of all fixtures.
  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "udmx emulator"; }
  /// Unplugging stops the DMX signal; fixtures react after `loss_after`.
  void unplug() override;
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  [[nodiscard]] LightState fixture_light_at(std::size_t index, ClockTime t) const;
  /// Slot value, 1-based DMX address.
  [[nodiscard]] std::uint8_t slot(std::uint16_t address) const { return universe_.at(address - 1U); }
  /// True while fixtures receive DMX at `t`.
  [[nodiscard]] bool signal_at(ClockTime t) const;

 private:
  const Clock& clock_;
  UdmxOptions options_;
  PlugState plug_;
  std::array<std::uint8_t, kUniverse> universe_{};
  ClockTime last_write_{0};
  std::optional<ClockTime> unplugged_at_;
};

}  // namespace ae::sim
