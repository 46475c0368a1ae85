// SPDX-License-Identifier: GPL-2.0-or-later
// Embrava Blynclight (and the Plantronics rebadge) wire protocol (devices.md §3.5).
// Write-only OUTPUT report, no report id, 9-byte hidapi buffer in R, B, G order:
//   00 R B G flags music volume FF 22
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::embrava {

struct UsbId {
  std::uint16_t vid;
  std::uint16_t pid;
};
/// Blynclight, Mini, Plus, 0E53:2517, Plantronics 047F:D005.
inline constexpr std::array<UsbId, 5> kUsbIds{{{0x2C0D, 0x0001}, {0x2C0D, 0x000A}, {0x2C0D, 0x000C},
                                               {0x0E53, 0x2517}, {0x047F, 0xD005}}};
inline constexpr std::size_t kBufferSize = 9;
using Buffer = std::array<std::uint8_t, kBufferSize>;
inline constexpr std::uint8_t kFooter0 = 0xFF;
inline constexpr std::uint8_t kFooter1 = 0x22;

/// Flash speed, flags bits 4-2 (one-hot: 1 slow, 2 medium, 4 fast).
enum class FlashSpeed : std::uint8_t { none = 0, slow = 1, medium = 2, fast = 4 };

struct Command {
  Rgb8 colour;                     ///< sent as R, B, G
  bool off = false;                ///< flags bit 7
  bool dim = false;                ///< flags bit 6
  bool flash = false;              ///< flags bit 5 (mind WCAG 2.3.1: the controller limits it)
  FlashSpeed speed = FlashSpeed::none;
  std::uint8_t tune = 0;           ///< music bits 7-4 (0..15)
  bool play = false;               ///< music bit 3
  bool repeat = false;             ///< music bit 2
  std::uint8_t volume = 0;         ///< volume bits 7-4 (0..15)
  bool mute = false;               ///< volume bit 3
  friend bool operator==(const Command&, const Command&) = default;
};

[[nodiscard]] Buffer encode(const Command& cmd);

/// Decode the 9-byte buffer (00 first) or the bare 8-byte report: checks the size, the id, the
/// FF 22 footer, the speed value and that reserved bits are 0.
[[nodiscard]] Result<Command> decode_command(std::span<const std::uint8_t> buffer);

}  // namespace ae::fw::embrava
