// SPDX-License-Identifier: GPL-2.0-or-later
// Agile Innovative BlinkStick wire protocol (devices.md §3.2): pure encoders and decoders.
//
// All reports are FEATURE reports; the hidapi buffer is the report id followed by the payload.
// The host always sends normal values (the firmware inverts for common-anode wiring in mode 0).
// There are no device-side fades: the host streams frames.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/bytes.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::blinkstick {

inline constexpr std::uint16_t kVendorId = 0x20A0;
inline constexpr std::uint16_t kProductId = 0x41E5;
inline constexpr std::uint16_t kUsagePage = 0xFF00;

inline constexpr std::uint8_t kReportColour = 0x01;   // `01 R G B`
inline constexpr std::uint8_t kReportMode = 0x04;     // `04 m`
inline constexpr std::uint8_t kReportIndexed = 0x05;  // `05 ch idx R G B`
inline constexpr std::uint8_t kReportLedCount = 0x81; // `81 n` (newer units)
inline constexpr std::size_t kColourReportSize = 4;
inline constexpr std::size_t kModeReportSize = 2;
inline constexpr std::size_t kIndexedReportSize = 6;
/// Largest frame: report 9, 64 LEDs.
inline constexpr std::size_t kMaxFrameLeds = 64;

/// Colour of LED 0 (report 1).
struct SetColour {
  Rgb8 colour;
  friend bool operator==(const SetColour&, const SetColour&) = default;
};

/// One LED of a WS2812 chain (report 5; WS2812 mode only).
struct SetIndexed {
  std::uint8_t channel = 0;  ///< 0/1/2 = R/G/B output pin (Pro); 0 elsewhere
  std::uint8_t index = 0;
  Rgb8 colour;
  friend bool operator==(const SetIndexed&, const SetIndexed&) = default;
};

/// A whole frame (reports 6-9: 8, 16, 32, 64 LEDs, sent in G,R,B order). encode() picks the
/// smallest report that holds `leds` and pads the rest with off.
struct SetFrame {
  std::uint8_t channel = 0;
  std::vector<Rgb8> leds;  ///< 1..64 LEDs, index 0 first
  friend bool operator==(const SetFrame&, const SetFrame&) = default;
};

enum class Mode : std::uint8_t { rgb = 0, rgb_inverse = 1, ws2812 = 2 };

/// Report 4 (stored in EEPROM; setting it flashes the LEDs for 10 ms: do not re-send at start).
struct SetMode {
  Mode mode = Mode::rgb;
  friend bool operator==(const SetMode&, const SetMode&) = default;
};

using Command = std::variant<SetColour, SetIndexed, SetFrame, SetMode>;

/// Report id and LED capacity of the frame reports.
struct FrameReport {
  std::uint8_t id;
  std::size_t leds;
  [[nodiscard]] std::size_t size() const { return 2 + 3 * leds; }  // id + channel + GRB triples
};
inline constexpr std::array<FrameReport, 4> kFrameReports{{{0x06, 8}, {0x07, 16}, {0x08, 32}, {0x09, 64}}};

/// The smallest frame report holding `led_count` LEDs; an error for 0 or more than 64.
[[nodiscard]] Result<FrameReport> frame_report_for(std::size_t led_count);

[[nodiscard]] std::array<std::uint8_t, kColourReportSize> encode(const SetColour& cmd);
[[nodiscard]] std::array<std::uint8_t, kIndexedReportSize> encode(const SetIndexed& cmd);
[[nodiscard]] std::array<std::uint8_t, kModeReportSize> encode(const SetMode& cmd);
/// 26, 50, 98 or 194 bytes; an error for an empty frame or more than 64 LEDs.
[[nodiscard]] Result<Bytes> encode(const SetFrame& cmd);
/// Any command as a feature buffer (the fixed-size ones cannot fail).
[[nodiscard]] Result<Bytes> encode(const Command& cmd);

/// Decode a SET_REPORT feature buffer back to a command (emulators, round trips). The size must
/// be exactly the report's size; a decoded frame holds all LEDs of the report (padding included).
[[nodiscard]] Result<Command> decode_command(std::span<const std::uint8_t> buffer);

/// GET_REPORT replies: report 1 (`01 R G B`), report 4 (`04 m`), report 0x81 (`81 n`).
[[nodiscard]] Result<Rgb8> decode_colour_reply(std::span<const std::uint8_t> reply);
[[nodiscard]] Result<Mode> decode_mode_reply(std::span<const std::uint8_t> reply);
[[nodiscard]] Result<std::uint8_t> decode_led_count_reply(std::span<const std::uint8_t> reply);

/// Variant from the serial `BSnnnnnn-M.m` and bcdDevice (devices.md §3.2).
enum class Variant { unknown, original, pro, square, strip, nano, flex };
[[nodiscard]] Variant variant_from(std::string_view serial, std::uint16_t bcd_device);
/// LEDs per variant (original and Pro: 1, Square 8, Strip 8, Nano 2, Flex 32; unknown 1).
[[nodiscard]] std::size_t led_count(Variant v);

}  // namespace ae::fw::blinkstick
