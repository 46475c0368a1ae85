// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus request answered by an emulated unit, as pure functions (Modbus Application Protocol
// 1.1b3): one request PDU (function code + data) becomes the reply PDU or the exception PDU, and
// the MBAP header of Modbus TCP is split off a byte stream and checked (protocol id 0, length =
// unit id + PDU). No I/O and no libmodbus here: the slave (modbus_slave.h) frames and sends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware_iface/core/bytes.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

inline constexpr std::uint8_t kExceptionBit = 0x80;
/// Exception 0x0B: a TCP request for a unit this server does not serve.
inline constexpr std::uint8_t kGatewayTargetFailed = 0x0B;

/// The exception PDU for `function`: {function | 0x80, code}.
[[nodiscard]] Bytes exception_pdu(std::uint8_t function, std::uint8_t code);

/// Answer one request PDU with `device`: FC01/FC02 bit reads, FC03/FC04 register reads, FC05/FC15
/// coil writes, FC06/FC16 register writes; any other function
/// (0x80 and above included, which are exception codes and never requests) is exception 1, a
/// malformed request exception 3, and the device's own refusals their code. An empty request
/// gets an empty reply (nothing to answer).
[[nodiscard]] Bytes answer_pdu(ModbusDevice& device, std::span<const std::uint8_t> request);

/// True when `reply` is an exception PDU.
[[nodiscard]] inline bool is_exception(std::span<const std::uint8_t> reply) {
  return !reply.empty() && (reply[0] & kExceptionBit) != 0;
}

inline constexpr std::size_t kMbapHeader = 7;       // transaction, protocol, length, unit
inline constexpr std::size_t kMaxMbapLength = 254;  // unit id + the longest PDU (253)

struct MbapHeader {
  std::uint16_t transaction = 0;
  std::uint16_t protocol = 0;
  std::uint16_t length = 0;  // bytes after this field: unit id + PDU
  std::uint8_t unit = 0;
};

/// What the front of a TCP stream holds.
enum class MbapStatus {
  need_more,   ///< not a whole frame yet
  frame,       ///< a Modbus frame of `size` bytes: answer it
  discard,     ///< a whole frame with a protocol id other than 0 (not Modbus): drop it, no reply
  bad_length,  ///< length field below 2 or above 254: the stream cannot be re-synchronised
};

struct MbapSplit {
  MbapStatus status = MbapStatus::need_more;
  MbapHeader header;
  std::size_t size = 0;  ///< whole frame (header + PDU) for frame and discard
};

/// Look at the front of `stream` for one MBAP frame.
[[nodiscard]] MbapSplit split_mbap(std::span<const std::uint8_t> stream);

/// A TCP reply: MBAP header (the request's transaction id and unit, protocol 0) + `pdu`.
[[nodiscard]] Bytes mbap_frame(const MbapHeader& request, std::span<const std::uint8_t> pdu);

}  // namespace ae::sim
