// SPDX-License-Identifier: GPL-2.0-or-later
// The Edutainer lamp: our open protocol for maker lamps, over USB HID (feature reports) or
// Modbus (holding/input registers). docs/protocols/edutainer-lamp.md is the specification;
// this file implements it exactly, with pure encoders and decoders for both transports.
//
// HID: numbered feature reports, multi-byte fields little-endian.
//   01 Set levels  (12 bytes)  id, mode, R, G, B, W (u16), fade ms (u16)
//   02 Watchdog    (13 bytes)  id, timeout (u16, 100 ms units, 0 = off), safe R, G, B, W, safe fade ms
//   03 Status      (21 bytes)  id, protocol major, minor, firmware major, minor, patch, channel mask,
//                              mode, status bits, fault bits (u16), current R, G, B, W, watchdog left
// Modbus: the same fields, one per 16-bit register (big-endian on the wire, as Modbus is).
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::edutainer_lamp {

// ---- identity ---------------------------------------------------------------------------------
/// pid.codes open-source VID. The PID is NOT allocated yet: 0x0001 is the pid.codes test PID,
/// for development only; the catalogue also matches the product string.
inline constexpr std::uint16_t kVendorId = 0x1209;
inline constexpr std::uint16_t kTestProductId = 0x0001;
inline constexpr std::uint16_t kUsagePage = 0xFF00;
inline constexpr std::uint8_t kUsage = 0x01;
inline constexpr std::string_view kProductPrefix = "Edutainer Lamp";

inline constexpr std::uint8_t kProtocolMajor = 1;
inline constexpr std::uint8_t kProtocolMinor = 0;

// ---- values -----------------------------------------------------------------------------------
enum class Mode : std::uint8_t {
  external = 0,  ///< the lamp shows the host's levels
  internal = 1,  ///< the lamp runs its own behaviour; host levels are stored, shown on return to external
};

inline constexpr std::chrono::milliseconds kMaxFade{65535};
/// The watchdog counts in 100 ms units, 16 bits.
inline constexpr std::chrono::milliseconds kWatchdogUnit{100};
inline constexpr std::chrono::milliseconds kMaxWatchdog{65535 * 100};

/// Report 01 / holding registers 0-6: the colour to show, committed atomically.
struct SetLevels {
  Rgbw16 levels;
  std::chrono::milliseconds fade{0};  ///< 0..65535 ms (clamped on encode), linear in drive level
  Mode mode = Mode::external;
  friend bool operator==(const SetLevels&, const SetLevels&) = default;
};

/// Report 02 / holding registers 7-12: the device-side fail-safe.
struct Watchdog {
  std::chrono::milliseconds timeout{0};  ///< 0 = disarmed; else rounded UP to 100 ms, max 6553.5 s
  Rgbw16 safe;                           ///< shown when the watchdog expires
  std::chrono::milliseconds safe_fade{0};///< fade to the safe colour, 0..65535 ms
  friend bool operator==(const Watchdog&, const Watchdog&) = default;
};

/// status bits (report 03 byte 8, input register 5)
namespace status_bit {
inline constexpr std::uint8_t kFading = 1U << 0;           ///< a fade is running
inline constexpr std::uint8_t kWatchdogArmed = 1U << 1;    ///< timeout != 0
inline constexpr std::uint8_t kWatchdogExpired = 1U << 2;  ///< showing the safe colour; cleared by Set levels
inline constexpr std::uint8_t kPowerOn = 1U << 3;          ///< no Set levels accepted since power-up
}  // namespace status_bit

/// fault bits (report 03 bytes 9-10, input register 6)
namespace fault_bit {
inline constexpr std::uint16_t kOverTemperature = 1U << 0;  ///< output derated
inline constexpr std::uint16_t kLedFault = 1U << 1;         ///< open or shorted LED string
inline constexpr std::uint16_t kSupply = 1U << 2;           ///< supply voltage out of range
inline constexpr std::uint16_t kSettingsLost = 1U << 3;     ///< stored settings bad, defaults in use (latched)
inline constexpr std::uint16_t kBadRequest = 1U << 4;       ///< last write rejected (latched until a good write)
inline constexpr std::uint16_t kOverCurrent = 1U << 5;      ///< output current limited
}  // namespace fault_bit

/// channel mask bits (report 03 byte 6, input register 3)
namespace channel_bit {
inline constexpr std::uint8_t kRed = 1U << 0;
inline constexpr std::uint8_t kGreen = 1U << 1;
inline constexpr std::uint8_t kBlue = 1U << 2;
inline constexpr std::uint8_t kWhite = 1U << 3;
}  // namespace channel_bit

struct FirmwareVersion {
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  std::uint8_t patch = 0;
  friend bool operator==(const FirmwareVersion&, const FirmwareVersion&) = default;
};

/// Report 03 / input registers 0-11.
struct StatusReport {
  std::uint8_t protocol_major = kProtocolMajor;
  std::uint8_t protocol_minor = kProtocolMinor;
  FirmwareVersion firmware;
  std::uint8_t channel_mask = 0;
  Mode mode = Mode::external;
  std::uint8_t status_bits = 0;
  std::uint16_t fault_bits = 0;
  Rgbw16 levels;                                   ///< what the LEDs show now (mid-fade included)
  std::chrono::milliseconds watchdog_remaining{0}; ///< 100 ms resolution; 0 when disarmed
  friend bool operator==(const StatusReport&, const StatusReport&) = default;
};

// ---- HID --------------------------------------------------------------------------------------
inline constexpr std::uint8_t kReportSetLevels = 0x01;
inline constexpr std::uint8_t kReportWatchdog = 0x02;
inline constexpr std::uint8_t kReportStatus = 0x03;
inline constexpr std::size_t kSetLevelsSize = 12;
inline constexpr std::size_t kWatchdogSize = 13;
inline constexpr std::size_t kStatusSize = 21;

/// Feature report buffers, report id in byte 0.
[[nodiscard]] std::array<std::uint8_t, kSetLevelsSize> encode(const SetLevels& cmd);
[[nodiscard]] std::array<std::uint8_t, kWatchdogSize> encode(const Watchdog& cmd);
[[nodiscard]] std::array<std::uint8_t, kStatusSize> encode(const StatusReport& status);

/// Exact size, id and mode checked.
[[nodiscard]] Result<SetLevels> decode_set_levels(std::span<const std::uint8_t> report);
[[nodiscard]] Result<Watchdog> decode_watchdog(std::span<const std::uint8_t> report);
/// Accepts reports longer than 21 bytes (later minor versions append fields) and rejects a
/// protocol major other than 1.
[[nodiscard]] Result<StatusReport> decode_status(std::span<const std::uint8_t> report);

/// The HID report descriptor a lamp presents (vendor page FF00, usage 01, the three feature reports).
[[nodiscard]] std::span<const std::uint8_t> report_descriptor();

// ---- Modbus -----------------------------------------------------------------------------------
namespace holding {
inline constexpr std::uint16_t kRed = 0, kGreen = 1, kBlue = 2, kWhite = 3;
inline constexpr std::uint16_t kFadeMs = 4;
inline constexpr std::uint16_t kMode = 5;
inline constexpr std::uint16_t kCommit = 6;       ///< write 1: apply registers 0-5 at once; reads 0
inline constexpr std::uint16_t kCommitValue = 1;
inline constexpr std::uint16_t kWatchdog = 7;     ///< 100 ms units, 0 = off; applies immediately
inline constexpr std::uint16_t kSafeRed = 8, kSafeGreen = 9, kSafeBlue = 10, kSafeWhite = 11;
inline constexpr std::uint16_t kSafeFadeMs = 12;
inline constexpr std::uint16_t kCount = 13;
}  // namespace holding

namespace input {
inline constexpr std::uint16_t kProtocolVersion = 0;  ///< major << 8 | minor
inline constexpr std::uint16_t kFirmwareVersion = 1;  ///< major << 8 | minor
inline constexpr std::uint16_t kFirmwarePatch = 2;
inline constexpr std::uint16_t kChannelMask = 3;
inline constexpr std::uint16_t kMode = 4;
inline constexpr std::uint16_t kStatusBits = 5;
inline constexpr std::uint16_t kFaultBits = 6;
inline constexpr std::uint16_t kRed = 7, kGreen = 8, kBlue = 9, kWhite = 10;
inline constexpr std::uint16_t kWatchdogRemaining = 11;  ///< 100 ms units
inline constexpr std::uint16_t kCount = 12;
inline constexpr std::uint16_t kSignature = 100;  ///< 100-102 = "AE" "LA" "MP"
inline constexpr std::array<std::uint16_t, 3> kSignatureValue{0x4145, 0x4C41, 0x4D50};
}  // namespace input

/// One FC16 write: `values` go to holding registers starting at `address`.
struct HoldingWrite {
  std::uint16_t address = 0;
  std::vector<std::uint16_t> values;
  friend bool operator==(const HoldingWrite&, const HoldingWrite&) = default;
};

/// Registers 0-6 in one FC16 frame: R, G, B, W, fade, mode, commit = 1.
[[nodiscard]] HoldingWrite modbus_encode(const SetLevels& cmd);
/// Registers 7-12 in one FC16 frame: timeout, safe R, G, B, W, safe fade.
[[nodiscard]] HoldingWrite modbus_encode(const Watchdog& cmd);
/// Input registers 0-11 (for emulators).
[[nodiscard]] std::vector<std::uint16_t> modbus_encode_status(const StatusReport& status);

/// Registers 0-6 as written (commit must be 1) -> the command.
[[nodiscard]] Result<SetLevels> modbus_decode_set_levels(std::span<const std::uint16_t> registers);
/// Registers 7-12 -> the command.
[[nodiscard]] Result<Watchdog> modbus_decode_watchdog(std::span<const std::uint16_t> registers);
/// Input registers 0-11 (or more) -> status; rejects protocol major != 1 and bad modes.
[[nodiscard]] Result<StatusReport> modbus_decode_status(std::span<const std::uint16_t> registers);
/// Input registers 100-102 must read "AELAMP".
[[nodiscard]] Status modbus_check_signature(std::span<const std::uint16_t> registers);

}  // namespace ae::fw::edutainer_lamp
