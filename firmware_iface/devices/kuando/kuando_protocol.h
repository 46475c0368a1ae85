// SPDX-License-Identifier: GPL-2.0-or-later
// Kuando (Plenom) Busylight UC Alpha / UC Omega wire protocol (devices.md §3.4).
//
// One 64-byte OUTPUT report without report id (hidapi buffer = 00 + 64 bytes):
//   bytes 0-55   seven 8-byte steps, each a big-endian 64-bit word, top nibble = opcode
//   bytes 56-63  sensitivity, timeout, trigger, FF FF FF, checksum high, checksum low
// checksum = 16-bit sum of bytes 0-61 (of the 64-byte report), big-endian.
// Colours are PWM percent, 0-100. Without a timely keep-alive the light goes dark.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"

namespace ae::fw::kuando {

inline constexpr std::uint16_t kPlenomVendorId = 0x27BB;
inline constexpr std::uint16_t kMicrochipVendorId = 0x04D8;
/// (VID, PID) pairs: Alpha 04D8:F848, 27BB:3BCA, 27BB:3BCB, 27BB:3BCE; Omega 27BB:3BCD, 27BB:3BCF.
struct UsbId {
  std::uint16_t vid;
  std::uint16_t pid;
  bool omega;
};
inline constexpr std::array<UsbId, 6> kUsbIds{{{0x04D8, 0xF848, false},
                                               {0x27BB, 0x3BCA, false},
                                               {0x27BB, 0x3BCB, false},
                                               {0x27BB, 0x3BCE, false},
                                               {0x27BB, 0x3BCD, true},
                                               {0x27BB, 0x3BCF, true}}};

inline constexpr std::size_t kStepCount = 7;
inline constexpr std::size_t kReportSize = 64;             // the device's report
inline constexpr std::size_t kBufferSize = kReportSize + 1;// hidapi buffer with the 00 id
static_assert(kReportSize == kStepCount * 8 + 8);
inline constexpr std::uint8_t kMaxPercent = 100;
inline constexpr std::uint8_t kMaxKeepAliveSeconds = 15;
using Buffer = std::array<std::uint8_t, kBufferSize>;

/// An unused step: all zero bytes (opcode 0).
struct Nop {
  friend bool operator==(const Nop&, const Nop&) = default;
};

/// Opcode 1: show a colour, then jump to `target` (`1t rep R G B on off flags`).
struct Jump {
  std::uint8_t target = 0;       ///< step 0..7 (4 bits)
  std::uint8_t repeat = 0;
  Rgb8 colour;                   ///< PWM percent, 0..100 per channel (clamped on encode)
  std::uint8_t on_tenths = 0;    ///< on time in 0.1 s (on = off = 0: steady)
  std::uint8_t off_tenths = 0;   ///< off time in 0.1 s
  bool update = false;           ///< flags bit 7
  std::uint8_t ringtone = 0;     ///< flags bits 6..3 (0..15)
  std::uint8_t volume = 0;       ///< flags bits 2..0 (0..7)
  friend bool operator==(const Jump&, const Jump&) = default;
};

/// Opcode 2: reset (`20 00 00 00 00 00 00 00`).
struct Reset {
  friend bool operator==(const Reset&, const Reset&) = default;
};

/// Opcode 8: keep-alive (`8s 00 ...`): go dark unless another report arrives within s seconds.
struct KeepAlive {
  std::uint8_t timeout_s = kMaxKeepAliveSeconds;  ///< 0..15 (clamped on encode)
  friend bool operator==(const KeepAlive&, const KeepAlive&) = default;
};

/// Opcode 4 (bootloader) has no encoder on purpose: never send it; decode_report() rejects it.
using Step = std::variant<Nop, Jump, Reset, KeepAlive>;

struct Report {
  std::array<Step, kStepCount> steps{};
  std::uint8_t sensitivity = 0;
  std::uint8_t timeout = 0;
  std::uint8_t trigger = 0;
  friend bool operator==(const Report&, const Report&) = default;
};

/// The 64-bit big-endian word of one step.
[[nodiscard]] std::uint64_t step_word(const Step& step);

/// The 65-byte hidapi output buffer (00, 64-byte report with padding and checksum).
[[nodiscard]] Buffer encode(const Report& report);

/// The checksum over the first 62 bytes of a 64-byte report.
[[nodiscard]] std::uint16_t checksum(std::span<const std::uint8_t> report62);

/// Decode a report: 65 bytes starting with the 00 id, or the bare 64 bytes. Checks the size,
/// the id, the FF FF FF padding, the checksum and every step's opcode.
[[nodiscard]] Result<Report> decode_report(std::span<const std::uint8_t> buffer);

/// A steady colour: step 0 = jump to 0 showing `percent` with the update flag set.
/// @param[in] percent  0..100 per channel (use to_rgb8(level, 100))
[[nodiscard]] Report steady_colour(Rgb8 percent);
/// A keep-alive report: step 0 = keep-alive with `timeout_s` (0..15); keep the refresh shorter.
[[nodiscard]] Report keep_alive(std::uint8_t timeout_s);

}  // namespace ae::fw::kuando
