// SPDX-License-Identifier: GPL-2.0-or-later
// Luxafor Flag / Orb / Mute / Bluetooth wire protocol (devices.md §3.3): static colour and
// device-side fade. OUTPUT report without report id: hidapi buffer = 00 + 8 bytes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::luxafor {

inline constexpr std::uint16_t kVendorId = 0x04D8;
inline constexpr std::uint16_t kProductId = 0xF372;  // every model; the product string tells them apart
inline constexpr std::size_t kBufferSize = 9;
using Buffer = std::array<std::uint8_t, kBufferSize>;

/// LED selector (byte 2): FF all, 41 back, 42 front, 01-06 one LED.
inline constexpr std::uint8_t kAllLeds = 0xFF;
inline constexpr std::uint8_t kBackLeds = 0x41;
inline constexpr std::uint8_t kFrontLeds = 0x42;

inline constexpr std::uint8_t kModeStatic = 0x01;
inline constexpr std::uint8_t kModeFade = 0x02;

/// Mode 1: `00 01 led R G B 00 00 00`.
struct Static {
  std::uint8_t led = kAllLeds;
  Rgb8 colour;
  friend bool operator==(const Static&, const Static&) = default;
};

/// Mode 2: `00 02 led R G B time 00 00`; the device fades from its current colour.
struct Fade {
  std::uint8_t led = kAllLeds;
  Rgb8 colour;
  std::uint8_t time = 0;  ///< device units (the reference gives no unit; larger = slower)
  friend bool operator==(const Fade&, const Fade&) = default;
};

using Command = std::variant<Static, Fade>;

[[nodiscard]] Buffer encode(const Static& cmd);
[[nodiscard]] Buffer encode(const Fade& cmd);
[[nodiscard]] Buffer encode(const Command& cmd);

/// True for the selectors of devices.md §3.3 (FF, 41, 42, 01-06).
[[nodiscard]] bool valid_led(std::uint8_t led);

/// Decode a 9-byte output buffer (00 first) or the bare 8-byte report. Rejects other modes
/// (strobe, wave, pattern are not modelled), bad LED selectors and non-zero trailing bytes.
[[nodiscard]] Result<Command> decode_command(std::span<const std::uint8_t> buffer);

enum class Model { unknown, flag, orb, mute, bluetooth };
/// The model from the last word of the USB product string ("LUXAFOR FLAG" -> flag).
[[nodiscard]] Model model_from_product(std::string_view product);

}  // namespace ae::fw::luxafor
