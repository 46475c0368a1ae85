// SPDX-License-Identifier: GPL-2.0-or-later
// Modbus colour register maps as data (devices.md §6.1, house rule R5): which holding registers
// carry which channel, the scale, an optional fade and commit/latch register, FC06 vs FC16 and an
// optional signature in input registers. One map per product in configs/devices/*.toml.
//
// Addresses in a ModbusMap are always 0-based PDU addresses; a file may say `address_base = 1`
// (manual style) and the parser subtracts 1; "4x" numbering such as 40001 is not accepted.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "firmware_iface/colour.h"
#include "firmware_iface/core/result.h"
#include "firmware_iface/devices/config/led_emission.h"

namespace ae::fw::modbus {

enum class WriteFunction : std::uint8_t {
  fc06 = 6,   ///< write single register, one frame per register
  fc16 = 16,  ///< write multiple registers, contiguous registers in one frame
};

enum class Channel : std::uint8_t { r, g, b, w };

struct ChannelRegister {
  Channel channel = Channel::r;
  std::uint16_t address = 0;
  friend bool operator==(const ChannelRegister&, const ChannelRegister&) = default;
};

/// A device-side fade/transition time register: value = round(ms / unit_ms), clamped to min..max.
struct FadeRegister {
  std::uint16_t address = 0;
  std::uint32_t unit_ms = 1;  ///< >= 1
  std::uint16_t min = 0;
  std::uint16_t max = 65535;
  friend bool operator==(const FadeRegister&, const FadeRegister&) = default;
};

/// A commit/latch/live register written after the colour so all channels change together.
struct LatchRegister {
  std::uint16_t address = 0;
  std::uint16_t value = 1;                 ///< written last to apply
  std::optional<std::uint16_t> arm;        ///< written first, before the colour (e.g. live mode off)
  bool in_frame = false;                   ///< FC16: may share the colour frame when contiguous
  friend bool operator==(const LatchRegister&, const LatchRegister&) = default;
};

/// A register written with a fixed value in every colour update (e.g. "mode = external").
struct ConstantRegister {
  std::uint16_t address = 0;
  std::uint16_t value = 0;
  friend bool operator==(const ConstantRegister&, const ConstantRegister&) = default;
};

/// Identification text in input registers (WB-MRGB: 200.. one ASCII character per register).
struct Signature {
  std::uint16_t address = 0;        ///< first input register
  std::string text;                 ///< ASCII
  std::uint8_t chars_per_register = 1;  ///< 1 (low byte) or 2 (high byte first)
  [[nodiscard]] std::uint16_t register_count() const {
    return static_cast<std::uint16_t>((text.size() + chars_per_register - 1) / chars_per_register);
  }
  friend bool operator==(const Signature&, const Signature&) = default;
};

/// Serial line defaults for RTU (informative; the installation config may override them).
struct SerialDefaults {
  std::uint32_t baud = 19200;
  char parity = 'E';  ///< 'N', 'E' or 'O'
  std::uint8_t stop_bits = 1;
  friend bool operator==(const SerialDefaults&, const SerialDefaults&) = default;
};

struct ModbusMap {
  std::string name;            ///< product name, for messages
  std::string driver;          ///< e.g. "modbus_rgb"
  std::uint8_t unit = 1;       ///< default unit (slave) id, 1..247
  std::vector<ChannelRegister> channels;  ///< 1..4 channels, addresses unique
  std::uint32_t scale = 255;   ///< full-scale register value (255, 1000, 65535 ...)
  std::optional<FadeRegister> fade;
  std::optional<LatchRegister> latch;
  std::vector<ConstantRegister> constants;
  WriteFunction write = WriteFunction::fc16;
  std::optional<Signature> signature;
  std::optional<SerialDefaults> serial;
  /// The LEDs this controller drives (the map's [emission] table), when the map gives them.
  std::optional<LedEmission> emission;
  friend bool operator==(const ModbusMap&, const ModbusMap&) = default;
};

/// One Modbus write: FC06 carries exactly one value.
struct RegisterWrite {
  WriteFunction function = WriteFunction::fc16;
  std::uint16_t address = 0;
  std::vector<std::uint16_t> values;
  friend bool operator==(const RegisterWrite&, const RegisterWrite&) = default;
};

/// Consistency checks of a map (the file reader, common/config/devices, applies them too).
[[nodiscard]] Status validate(const ModbusMap& map);

/// The writes that show `colour` with a device fade of `fade`, in the order to send them:
/// latch arm (if any), fade register (if any), constants and channels, latch (if any). With FC16
/// contiguous registers share a frame (the one holding the fade register goes first; the latch
/// joins the last frame only when `in_frame` and contiguous); with FC06 every register is a frame.
/// Channel value = scale_level(level, scale); channels the map lacks are dropped (fold white first).
/// @param[in] map     a valid map
/// @param[in] colour  16-bit levels
/// @param[in] fade    device transition time (ignored when the map has no fade register)
[[nodiscard]] std::vector<RegisterWrite> encode_colour(const ModbusMap& map, Rgbw16 colour,
                                                       std::chrono::milliseconds fade);

/// The holding register span covering every channel register: (first address, count).
[[nodiscard]] std::pair<std::uint16_t, std::uint16_t> colour_read_range(const ModbusMap& map);

/// Registers read from `first_address` (normally colour_read_range) back to a colour; channels
/// the map lacks are 0. Errors if a channel register is outside `registers` or above `scale`.
[[nodiscard]] Result<Rgbw16> decode_colour(const ModbusMap& map, std::uint16_t first_address,
                                           std::span<const std::uint16_t> registers);

/// The fade register value for `fade` (round to nearest unit, clamped to min..max).
[[nodiscard]] std::uint16_t fade_value(const FadeRegister& reg, std::chrono::milliseconds fade);

/// The input registers a signature occupies, encoded (for emulators and tests).
[[nodiscard]] std::vector<std::uint16_t> encode_signature(const Signature& sig);
/// Compare input registers read at sig.address with the signature; error names what was read.
[[nodiscard]] Status check_signature(const Signature& sig, std::span<const std::uint16_t> registers);

}  // namespace ae::fw::modbus
