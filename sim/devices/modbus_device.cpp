// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/modbus_device.h"

namespace ae::sim {

const char* to_string(ModbusException e) {
  switch (e) {
    case ModbusException::none: return "no exception";
    case ModbusException::illegal_function: return "exception 1 (illegal function)";
    case ModbusException::illegal_data_address: return "exception 2 (illegal data address)";
    case ModbusException::illegal_data_value: return "exception 3 (illegal data value)";
    case ModbusException::server_device_failure: return "exception 4 (server device failure)";
  }
  return "unknown exception";
}

namespace {
std::string range(std::uint16_t address, std::size_t count) {
  return std::to_string(address) + (count > 1 ? ".." + std::to_string(address + count - 1) : "");
}
}  // namespace

Result<Registers> ModbusDevice::read_holding(std::uint16_t address, std::uint16_t count) {
  AE_TRY(plug_.check(name(), "read holding registers"), "modbus fc03");
  Registers out;
  if (const auto e = read_registers(RegisterTable::holding, address, count, out); e != ModbusException::none)
    return fail("failed to read holding registers " + range(address, count) + " of " + name() + ": " + to_string(e));
  return out;
}

Result<Registers> ModbusDevice::read_input(std::uint16_t address, std::uint16_t count) {
  AE_TRY(plug_.check(name(), "read input registers"), "modbus fc04");
  Registers out;
  if (const auto e = read_registers(RegisterTable::input, address, count, out); e != ModbusException::none)
    return fail("failed to read input registers " + range(address, count) + " of " + name() + ": " + to_string(e));
  return out;
}

ModbusException ModbusDevice::read_bits(BitTable /*table*/, std::uint16_t /*address*/, std::uint16_t count, Bits& out) {
  out.assign(count, false);
  return ModbusException::illegal_data_address;
}

ModbusException ModbusDevice::write_coils(std::uint16_t /*address*/, const Bits& /*values*/) {
  return ModbusException::illegal_data_address;
}

ModbusException ModbusDevice::set_discrete_input(std::uint16_t /*address*/, bool /*on*/) {
  return ModbusException::illegal_data_address;
}

Result<Bits> ModbusDevice::read_coils(std::uint16_t address, std::uint16_t count) {
  AE_TRY(plug_.check(name(), "read coils"), "modbus fc01");
  Bits out;
  if (const auto e = read_bits(BitTable::coils, address, count, out); e != ModbusException::none)
    return fail("failed to read coils " + range(address, count) + " of " + name() + ": " + to_string(e));
  return out;
}

Result<Bits> ModbusDevice::read_discrete_inputs(std::uint16_t address, std::uint16_t count) {
  AE_TRY(plug_.check(name(), "read discrete inputs"), "modbus fc02");
  Bits out;
  if (const auto e = read_bits(BitTable::discrete_inputs, address, count, out); e != ModbusException::none)
    return fail("failed to read discrete inputs " + range(address, count) + " of " + name() + ": " + to_string(e));
  return out;
}

Status ModbusDevice::write_holding(std::uint16_t address, std::span<const std::uint16_t> values) {
  AE_TRY(plug_.check(name(), "write holding registers"), "modbus fc16");
  if (const auto e = write_registers(address, values, false); e != ModbusException::none)
    return fail("failed to write holding registers " + range(address, values.size()) + " of " + name() + ": " +
                to_string(e));
  return ok();
}

Status ModbusDevice::write_single(std::uint16_t address, std::uint16_t value) {
  AE_TRY(plug_.check(name(), "write holding register"), "modbus fc06");
  const std::uint16_t v[1] = {value};
  if (const auto e = write_registers(address, v, true); e != ModbusException::none)
    return fail("failed to write holding register " + std::to_string(address) + " of " + name() + ": " + to_string(e));
  return ok();
}

}  // namespace ae::sim
