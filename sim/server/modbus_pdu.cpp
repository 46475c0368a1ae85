// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/server/modbus_pdu.h"

#include <vector>

namespace ae::sim {

namespace {

constexpr std::uint8_t kReadCoils = 0x01;
constexpr std::uint8_t kReadDiscrete = 0x02;
constexpr std::uint8_t kReadHolding = 0x03;
constexpr std::uint8_t kReadInput = 0x04;
constexpr std::uint8_t kWriteSingle = 0x06;
constexpr std::uint8_t kWriteCoil = 0x05;
constexpr std::uint8_t kWriteMultiple = 0x10;
constexpr std::uint8_t kWriteCoils = 0x0F;

std::uint16_t be16(std::span<const std::uint8_t> p, std::size_t at) {
  return static_cast<std::uint16_t>((p[at] << 8) | p[at + 1]);
}

void put16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
}

Bytes code(std::uint8_t function, ModbusException e) { return exception_pdu(function, static_cast<std::uint8_t>(e)); }

Bytes answer_read(ModbusDevice& device, std::span<const std::uint8_t> q) {
  const std::uint8_t function = q[0];
  if (q.size() != 5) return code(function, ModbusException::illegal_data_value);
  const std::uint16_t address = be16(q, 1), count = be16(q, 3);
  if (count == 0 || count > ModbusDevice::kMaxRead) return code(function, ModbusException::illegal_data_value);
  Registers values;
  const auto table = function == kReadHolding ? RegisterTable::holding : RegisterTable::input;
  if (const ModbusException e = device.read_registers(table, address, count, values); e != ModbusException::none)
    return code(function, e);
  if (values.size() != count) return code(function, ModbusException::server_device_failure);
  Bytes out{function, static_cast<std::uint8_t>(2 * count)};
  for (std::uint16_t v : values) put16(out, v);
  return out;
}

// FC01/FC02: the bits packed eight to a byte, the first bit in the lowest bit (MAP 1.1b3 §6.1).
Bytes answer_read_bits(ModbusDevice& device, std::span<const std::uint8_t> q) {
  const std::uint8_t function = q[0];
  if (q.size() != 5) return code(function, ModbusException::illegal_data_value);
  const std::uint16_t address = be16(q, 1), count = be16(q, 3);
  if (count == 0 || count > ModbusDevice::kMaxReadBits) return code(function, ModbusException::illegal_data_value);
  Bits bits;
  const auto table = function == kReadCoils ? BitTable::coils : BitTable::discrete_inputs;
  if (const ModbusException e = device.read_bits(table, address, count, bits); e != ModbusException::none)
    return code(function, e);
  if (bits.size() != count) return code(function, ModbusException::server_device_failure);
  const std::size_t bytes = (count + 7u) / 8u;
  Bytes out{function, static_cast<std::uint8_t>(bytes)};
  out.resize(2 + bytes, 0);
  for (std::size_t i = 0; i < count; ++i)
    if (bits[i]) out[2 + i / 8] = static_cast<std::uint8_t>(out[2 + i / 8] | (1u << (i % 8)));
  return out;
}

// FC05: 0xFF00 is on, 0x0000 off, anything else exception 3; the reply echoes the request.
Bytes answer_write_coil(ModbusDevice& device, std::span<const std::uint8_t> q) {
  if (q.size() != 5) return code(q[0], ModbusException::illegal_data_value);
  const std::uint16_t value = be16(q, 3);
  if (value != 0xFF00 && value != 0x0000) return code(q[0], ModbusException::illegal_data_value);
  if (const ModbusException e = device.write_coils(be16(q, 1), Bits{value == 0xFF00}); e != ModbusException::none)
    return code(q[0], e);
  return Bytes(q.begin(), q.end());
}

// FC15: address, count, byte count, packed bits.
Bytes answer_write_coils(ModbusDevice& device, std::span<const std::uint8_t> q) {
  if (q.size() < 6) return code(q[0], ModbusException::illegal_data_value);
  const std::uint16_t address = be16(q, 1), count = be16(q, 3);
  const std::size_t bytes = q[5];
  if (count == 0 || count > ModbusDevice::kMaxWriteBits || bytes != (count + 7u) / 8u || q.size() != 6 + bytes)
    return code(q[0], ModbusException::illegal_data_value);
  Bits values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = ((q[6 + i / 8] >> (i % 8)) & 1u) != 0;
  if (const ModbusException e = device.write_coils(address, values); e != ModbusException::none) return code(q[0], e);
  Bytes out{q[0]};
  put16(out, address);
  put16(out, count);
  return out;
}

Bytes answer_write_single(ModbusDevice& device, std::span<const std::uint8_t> q) {
  if (q.size() != 5) return code(q[0], ModbusException::illegal_data_value);
  const std::uint16_t value[1] = {be16(q, 3)};
  if (const ModbusException e = device.write_registers(be16(q, 1), value, true); e != ModbusException::none)
    return code(q[0], e);
  return Bytes(q.begin(), q.end());  // the echo of the request
}

Bytes answer_write_multiple(ModbusDevice& device, std::span<const std::uint8_t> q) {
  if (q.size() < 6) return code(q[0], ModbusException::illegal_data_value);
  const std::uint16_t address = be16(q, 1), count = be16(q, 3);
  const std::size_t bytes = q[5];
  if (count == 0 || count > ModbusDevice::kMaxWrite || bytes != 2u * count || q.size() != 6 + bytes)
    return code(q[0], ModbusException::illegal_data_value);
  std::vector<std::uint16_t> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = be16(q, 6 + 2 * i);
  if (const ModbusException e = device.write_registers(address, values, false); e != ModbusException::none)
    return code(q[0], e);
  Bytes out{q[0]};
  put16(out, address);
  put16(out, count);
  return out;
}

}  // namespace

Bytes exception_pdu(std::uint8_t function, std::uint8_t exception_code) {
  return Bytes{static_cast<std::uint8_t>(function | kExceptionBit), exception_code};
}

Bytes answer_pdu(ModbusDevice& device, std::span<const std::uint8_t> request) {
  if (request.empty()) return {};
  switch (request[0]) {
    case kReadCoils:
    case kReadDiscrete: return answer_read_bits(device, request);
    case kWriteCoil: return answer_write_coil(device, request);
    case kWriteCoils: return answer_write_coils(device, request);
    case kReadHolding:
    case kReadInput: return answer_read(device, request);
    case kWriteSingle: return answer_write_single(device, request);
    case kWriteMultiple: return answer_write_multiple(device, request);
    default: return code(request[0], ModbusException::illegal_function);
  }
}

MbapSplit split_mbap(std::span<const std::uint8_t> stream) {
  MbapSplit s;
  if (stream.size() < kMbapHeader) return s;
  s.header.transaction = be16(stream, 0);
  s.header.protocol = be16(stream, 2);
  s.header.length = be16(stream, 4);
  s.header.unit = stream[6];
  if (s.header.length < 2 || s.header.length > kMaxMbapLength) {
    s.status = MbapStatus::bad_length;
    return s;
  }
  const std::size_t size = kMbapHeader - 1 + s.header.length;
  if (stream.size() < size) return s;
  s.size = size;
  s.status = s.header.protocol == 0 ? MbapStatus::frame : MbapStatus::discard;
  return s;
}

Bytes mbap_frame(const MbapHeader& request, std::span<const std::uint8_t> pdu) {
  Bytes out;
  out.reserve(kMbapHeader + pdu.size());
  put16(out, request.transaction);
  put16(out, 0);
  put16(out, static_cast<std::uint16_t>(pdu.size() + 1));
  out.push_back(request.unit);
  out.insert(out.end(), pdu.begin(), pdu.end());
  return out;
}

}  // namespace ae::sim
