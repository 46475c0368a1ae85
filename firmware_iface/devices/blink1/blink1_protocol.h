// SPDX-License-Identifier: GPL-2.0-or-later
// ThingM blink(1) mk1-mk4 wire protocol (devices.md §3.1): pure encoders and decoders, no I/O.
//
// Every command is one feature report with id 1; the hidapi buffer is 9 bytes:
//   01, ASCII command, six arguments (unused = 0), one spare 00.
// Reads (colour, version) send the command, then GET_REPORT id 1 into the same 9 bytes.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::blink1 {

inline constexpr std::uint16_t kVendorId = 0x27B8;
inline constexpr std::uint16_t kProductId = 0x01ED;
inline constexpr std::uint16_t kUsagePage = 0xFF00;
inline constexpr std::uint8_t kReportId = 0x01;
/// hidapi buffer size, report id included.
inline constexpr std::size_t kReportSize = 9;
using Report = std::array<std::uint8_t, kReportSize>;

/// Fade times go on the wire in 10 ms units, 16 bits: 0 .. 655.35 s.
inline constexpr std::chrono::milliseconds kMaxTime{655350};

/// Command letters (byte 1).
inline constexpr std::uint8_t kCmdFadeTo = 'c';       // 0x63
inline constexpr std::uint8_t kCmdSetNow = 'n';       // 0x6E
inline constexpr std::uint8_t kCmdReadColour = 'r';   // 0x72
inline constexpr std::uint8_t kCmdServerTickle = 'D'; // 0x44
inline constexpr std::uint8_t kCmdVersion = 'v';      // 0x76

/// Fade to a colour in firmware ('c'). No reply.
struct FadeTo {
  Rgb8 colour;
  std::chrono::milliseconds time{0};  ///< rounded down to 10 ms, clamped to kMaxTime
  std::uint8_t led = 0;               ///< 0 = all, 1/2 = one LED (mk2+)
  friend bool operator==(const FadeTo&, const FadeTo&) = default;
};

/// Set a colour immediately ('n'). No reply.
struct SetNow {
  Rgb8 colour;
  friend bool operator==(const SetNow&, const SetNow&) = default;
};

/// Ask for the current colour of one LED ('r', mk2+); reply via decode_colour_reply().
struct ReadColour {
  std::uint8_t led = 0;
  friend bool operator==(const ReadColour&, const ReadColour&) = default;
};

/// The device-side watchdog ('D'): unless re-tickled within `timeout`, the blink(1) plays its
/// pattern slots start..end. Firmware v204 caps the timeout near 62 s. No reply.
struct ServerTickle {
  bool enable = true;                  ///< false disarms the watchdog
  std::chrono::milliseconds timeout{0};///< rounded down to 10 ms, clamped to kMaxTime
  bool keep_state = false;             ///< st = 1: keep the current colour on expiry (mk2)
  std::uint8_t start = 0;              ///< first pattern position played on expiry
  std::uint8_t end = 0;                ///< last pattern position (0 = to the end)
  friend bool operator==(const ServerTickle&, const ServerTickle&) = default;
};

/// Ask for the firmware version ('v'); reply via decode_version_reply().
struct GetVersion {
  friend bool operator==(const GetVersion&, const GetVersion&) = default;
};

using Command = std::variant<FadeTo, SetNow, ReadColour, ServerTickle, GetVersion>;

/// Encode one command as the 9-byte hidapi feature buffer. Out-of-range times are clamped.
[[nodiscard]] Report encode(const FadeTo& cmd);
[[nodiscard]] Report encode(const SetNow& cmd);
[[nodiscard]] Report encode(const ReadColour& cmd);
[[nodiscard]] Report encode(const ServerTickle& cmd);
[[nodiscard]] Report encode(const GetVersion& cmd);
[[nodiscard]] Report encode(const Command& cmd);

/// Decode a host-to-device buffer (8 or 9 bytes: the spare byte may be missing) back to a
/// command, for emulators and round-trip tests. Rejects a wrong report id or an unknown or
/// unsupported command letter (pattern, bootloader ... are not modelled here).
[[nodiscard]] Result<Command> decode_command(std::span<const std::uint8_t> buffer);

/// What 'r' answers: `01 72 R G B Th Tl n`.
struct ColourReply {
  Rgb8 colour;
  std::chrono::milliseconds time{0};  ///< the fade time of the last fade, 10 ms units on the wire
  std::uint8_t led = 0;
  friend bool operator==(const ColourReply&, const ColourReply&) = default;
};

/// @param[in] reply  the GET_REPORT buffer, 8 or more bytes, report id first
[[nodiscard]] Result<ColourReply> decode_colour_reply(std::span<const std::uint8_t> reply);
/// The reply an emulator returns for 'r'.
[[nodiscard]] Report encode_colour_reply(const ColourReply& reply);

/// The version reply: `01 76 00 d1 d2 ...`, version = (d1 - '0') * 100 + (d2 - '0'), e.g. 204.
/// Rejects non-digit bytes. @param[in] reply  8 or more bytes
[[nodiscard]] Result<std::uint16_t> decode_version_reply(std::span<const std::uint8_t> reply);
/// The reply an emulator returns for 'v': digits '0' + major, '0' + minor in bytes 3 and 4.
/// @param[in] major, minor  0..9 each (clamped), so 204 is (2, 4)
[[nodiscard]] Report encode_version_reply(std::uint8_t major, std::uint8_t minor);

/// The mk generation from the serial's first hex digit: 2 mk2, 3 mk3, 4 mk4, otherwise 1.
[[nodiscard]] int generation_from_serial(std::string_view serial);

}  // namespace ae::fw::blink1
