// SPDX-License-Identifier: GPL-2.0-or-later
// Anyma uDMX USB-to-DMX interface: one vendor control request sets a range of DMX channels.
// devices.md §4 does not cover the wire protocol; the source is the uDMX firmware's command
// header (uDMX_cmds.h, as in mirdej/udmx and the purr-data uDMX external):
//   bmRequestType 0x40 (vendor | device | host-to-device)
//   bRequest      2 = cmd_SetChannelRange
//   wValue        number of channels, 1 .. 512 - wIndex
//   wIndex        first channel, 0-based (0 = DMX slot 1)
//   data          the channel values, wLength >= wValue
// The interface times DMX itself; the host resends at least once per second (devices.md §4)
// and leaves a gap between frames (QLC+ #562).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "firmware_iface/core/bytes.h"
#include "firmware_iface/core/result.h"
#include "firmware_iface/link/usb_link.h"

namespace ae::fw::udmx {

/// The shared V-USB (obdev/VOTI) VID:PID; tell a uDMX apart by its strings.
inline constexpr std::uint16_t kVendorId = 0x16C0;
inline constexpr std::uint16_t kProductId = 0x05DC;
inline constexpr std::string_view kManufacturer = "www.anyma.ch";
inline constexpr std::string_view kProduct = "uDMX";

inline constexpr std::uint8_t kRequestType = 0x40;
inline constexpr std::uint8_t kSetSingleChannel = 1;
inline constexpr std::uint8_t kSetChannelRange = 2;
inline constexpr std::uint16_t kUniverseSize = 512;

/// Set `values.size()` channels starting at 0-based channel `start`.
struct ChannelRange {
  std::uint16_t start = 0;
  std::vector<std::uint8_t> values;  ///< 1 .. 512 - start values
  friend bool operator==(const ChannelRange&, const ChannelRange&) = default;
};

/// A control transfer: the SETUP fields plus the data stage (wLength = data.size()).
struct ControlRequest {
  ControlSetup setup;
  Bytes data;
  friend bool operator==(const ControlRequest&, const ControlRequest&) = default;
};

/// The cmd_SetChannelRange request; an error if the range is empty or runs past slot 512.
[[nodiscard]] Result<ControlRequest> encode(const ChannelRange& cmd);

/// Back from a received request (emulators): checks request type, request, wIndex < 512,
/// 1 <= wValue <= 512 - wIndex and data.size() >= wValue.
[[nodiscard]] Result<ChannelRange> decode(const ControlSetup& setup, std::span<const std::uint8_t> data);

}  // namespace ae::fw::udmx
