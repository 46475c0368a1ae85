// SPDX-License-Identifier: GPL-2.0-or-later
// Delcom USB visual indicator (904xxx / 907xxx "USB IO HID") wire protocol (devices.md §3.6).
// 8-byte FEATURE reports; byte 0 is the major command and doubles as the report id.
//   write (major 101 = 0x65): `65 minor LSB MSB 00 00 00 00`
//   read firmware info: send major 10, then GET_REPORT 8 bytes
// Port 1 pins: P1.0 green, P1.1 red, P1.2 blue (yellow on some), P1.3 buzzer; ACTIVE LOW.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::delcom {

inline constexpr std::uint16_t kVendorId = 0x0FC5;
inline constexpr std::uint16_t kProductId = 0xB080;
inline constexpr std::size_t kReportSize = 8;
using Report = std::array<std::uint8_t, kReportSize>;

inline constexpr std::uint8_t kMajorWrite = 101;       // 0x65
inline constexpr std::uint8_t kMajorFirmwareInfo = 10; // 0x0A
inline constexpr std::uint8_t kMinorPort1 = 0x02;
inline constexpr std::uint8_t kMinorSetReset = 0x0C;
inline constexpr std::uint8_t kMinorPwm = 0x22;
inline constexpr std::uint8_t kMaxPercent = 100;

/// Pin numbers of port 1 and their masks.
enum class Pin : std::uint8_t { green = 0, red = 1, blue = 2, buzzer = 3 };
[[nodiscard]] constexpr std::uint8_t mask(Pin p) { return static_cast<std::uint8_t>(1U << static_cast<unsigned>(p)); }

/// Minor 02: write port 1. The host says which pins are ON; encode() inverts (active low).
struct WritePort1 {
  std::uint8_t on_pins = 0;  ///< bit n = P1.n on
  friend bool operator==(const WritePort1&, const WritePort1&) = default;
};

/// Minor 0C: LSB = pins to reset (LED on), MSB = pins to set (LED off); reset wins.
struct SetResetPins {
  std::uint8_t on_pins = 0;   ///< reset = drive low = on
  std::uint8_t off_pins = 0;  ///< set = drive high = off
  friend bool operator==(const SetResetPins&, const SetResetPins&) = default;
};

/// Minor 22: PWM duty of one pin, 0-100 % (power-on default 80 %). One report per pin.
struct SetPwm {
  std::uint8_t pin = 0;      ///< 0..3
  std::uint8_t percent = 0;  ///< 0..100 (clamped on encode)
  friend bool operator==(const SetPwm&, const SetPwm&) = default;
};

using Command = std::variant<WritePort1, SetResetPins, SetPwm>;

[[nodiscard]] Report encode(const WritePort1& cmd);
[[nodiscard]] Report encode(const SetResetPins& cmd);
[[nodiscard]] Report encode(const SetPwm& cmd);
[[nodiscard]] Report encode(const Command& cmd);
/// The request `0A 00 00 00 00 00 00 00` sent before reading the firmware info.
[[nodiscard]] Report encode_firmware_info_request();

/// Decode an 8-byte write report (major 0x65, minors 02, 0C, 22; other bytes must be 0).
[[nodiscard]] Result<Command> decode_command(std::span<const std::uint8_t> report);

/// A colour as the reports to send, in order: PWM for green, red, blue, then one set/reset report
/// that switches on exactly the channels above 0 % and off the others (the buzzer stays off).
/// @param[in] percent  0..100 per channel (use to_rgb8(level, 100))
[[nodiscard]] std::array<Report, 4> colour_reports(Rgb8 percent);

struct FirmwareInfo {
  std::uint32_t serial = 0;  ///< little-endian in bytes 0-3
  std::uint8_t version = 0;
  std::uint8_t day = 0;
  std::uint8_t month = 0;
  std::uint8_t year = 0;     ///< two digits, as the device reports it
  friend bool operator==(const FirmwareInfo&, const FirmwareInfo&) = default;
};

/// The 8-byte firmware info reply: serial LE32, version, day, month, year. The reply carries
/// no report id (the serial's low byte sits in byte 0), so only size and plausibility (day
/// 1-31, month 1-12) are checked.
[[nodiscard]] Result<FirmwareInfo> decode_firmware_info(std::span<const std::uint8_t> reply);
[[nodiscard]] Report encode_firmware_info(const FirmwareInfo& info);

}  // namespace ae::fw::delcom
