// SPDX-License-Identifier: GPL-2.0-or-later
// DMX fixture profiles as data: which slots of a fixture carry R, G, B, W and a master dimmer,
// 8 or 16 bits per channel (16-bit = coarse slot then fine slot). Profiles live in
// configs/devices/dmx-fixtures.toml (read by common/config/devices); render() turns a colour into the fixture's slots, which the
// uDMX encoder (udmx_protocol.h) or any other DMX output then sends.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/bytes.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::dmx {

enum class Role : std::uint8_t { r, g, b, w, dimmer };

struct FixtureChannel {
  Role role = Role::r;
  std::uint16_t offset = 0;  ///< 0-based slot within the fixture (coarse slot for 16-bit)
  friend bool operator==(const FixtureChannel&, const FixtureChannel&) = default;
};

/// A slot that always carries one value (e.g. shutter open = 255, mode = manual).
struct FixedSlot {
  std::uint16_t offset = 0;
  std::uint8_t value = 0;
  friend bool operator==(const FixedSlot&, const FixedSlot&) = default;
};

struct FixtureProfile {
  std::string name;
  std::uint16_t footprint = 0;      ///< slots the fixture occupies, 1..512
  std::uint8_t resolution = 8;      ///< 8 or 16 bits for every channel of `channels`
  std::vector<FixtureChannel> channels;
  std::vector<FixedSlot> fixed;     ///< slots not listed anywhere are 0
  friend bool operator==(const FixtureProfile&, const FixtureProfile&) = default;
};

/// Slots inside the footprint, no slot used twice, resolution 8 or 16, each role at most once.
[[nodiscard]] Status validate(const FixtureProfile& profile);

/// The fixture's `footprint` slots for a colour. With a dimmer channel the colour channels carry
/// the colour and the dimmer slot(s) `dimmer`; without one the colour is scaled by `dimmer`.
/// Roles the profile lacks are dropped (fold white first for RGB fixtures).
/// @param[in] profile  a valid profile
/// @param[in] colour   16-bit levels
/// @param[in] dimmer   master level, kLevelMax = full
[[nodiscard]] Bytes render(const FixtureProfile& profile, Rgbw16 colour, std::uint16_t dimmer = kLevelMax);

/// What a fixture's slots say (emulators, round trips): colour and dimmer levels.
struct FixtureState {
  Rgbw16 colour;
  std::uint16_t dimmer = kLevelMax;  ///< kLevelMax when the profile has no dimmer
  friend bool operator==(const FixtureState&, const FixtureState&) = default;
};
/// @param[in] slots  at least `footprint` slots starting at the fixture's first slot
[[nodiscard]] Result<FixtureState> decode(const FixtureProfile& profile, std::span<const std::uint8_t> slots);

/// Copy a fixture's slots into a 512-slot universe at DMX address `address` (1-based).
[[nodiscard]] Status place(std::span<std::uint8_t> universe, std::uint16_t address, std::span<const std::uint8_t> slots);

}  // namespace ae::fw::dmx
