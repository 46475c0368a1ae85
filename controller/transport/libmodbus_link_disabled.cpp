// SPDX-License-Identifier: GPL-2.0-or-later
// The Modbus transport in a build without libmodbus (AE_WITH_MODBUS=OFF): the same API, where
// every call that would reach a unit fails with one clear message. USB lights still work.
#include "controller/transport/libmodbus_link.h"

#include <cerrno>
#include <cstring>

namespace ae::controller {

namespace {

Error not_built(const std::string& what) {
  return fail(what + ": this build has no Modbus transport (configured with AE_WITH_MODBUS=OFF)");
}

}  // namespace

// Without libmodbus there are no exception or frame errors, only the system's errno values.
ErrorKind modbus_error_kind(int err) {
  if (err == ETIMEDOUT || err == EAGAIN) return ErrorKind::timeout;
  return ErrorKind::device_gone;
}

std::string modbus_reason(int err) { return std::string(std::strerror(err)) + " (built without libmodbus)"; }

Result<std::unique_ptr<LibmodbusLink>> LibmodbusLink::create(const ModbusEndpoint& /*endpoint*/, std::string name) {
  return not_built("failed to set up " + name);
}
LibmodbusLink::LibmodbusLink(_modbus* ctx, ModbusEndpoint endpoint, std::string name)
    : ctx_{ctx}, endpoint_{std::move(endpoint)}, name_{std::move(name)} {}
LibmodbusLink::~LibmodbusLink() {
  static_cast<void>(ctx_);  // nothing was created; named for clang's -Wunused-private-field
}
Status LibmodbusLink::connect() { return not_built("failed to connect to " + name_); }
void LibmodbusLink::close() { connected_ = false; }
Error LibmodbusLink::call_error(const std::string& what, int /*err*/) { return not_built(what); }
Result<Registers> LibmodbusLink::read(bool /*holding*/, std::uint16_t /*address*/, std::uint16_t /*count*/) {
  return call_error("failed to read registers of " + name_, 0);
}
Result<Registers> LibmodbusLink::read_holding(std::uint16_t address, std::uint16_t count) {
  return read(true, address, count);
}
Result<Registers> LibmodbusLink::read_input(std::uint16_t address, std::uint16_t count) {
  return read(false, address, count);
}
Result<Bits> LibmodbusLink::read_bits(bool /*coils*/, std::uint16_t /*address*/, std::uint16_t /*count*/) {
  return call_error("failed to read bits of " + name_, 0);
}
Result<Bits> LibmodbusLink::read_coils(std::uint16_t address, std::uint16_t count) {
  return read_bits(true, address, count);
}
Result<Bits> LibmodbusLink::read_discrete_inputs(std::uint16_t address, std::uint16_t count) {
  return read_bits(false, address, count);
}
Status LibmodbusLink::write_holding(std::uint16_t /*address*/, std::span<const std::uint16_t> /*values*/) {
  return call_error("failed to write registers of " + name_, 0);
}
Status LibmodbusLink::write_single(std::uint16_t /*address*/, std::uint16_t /*value*/) {
  return call_error("failed to write a register of " + name_, 0);
}

}  // namespace ae::controller
