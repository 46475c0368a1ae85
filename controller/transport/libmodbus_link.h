// SPDX-License-Identifier: GPL-2.0-or-later
// ModbusLink over libmodbus 3.1.6, TCP or RTU, one unit per link, used from one thread.
//
// Policy (devices.md §6.2): explicit response and byte timeouts; libmodbus error recovery NONE
// (its LINK mode can block for seconds); on a connection loss, timeout or malformed frame the
// link closes itself and its error says so by its kind (device_gone, timeout, io), and the
// owner (the Writer) reconnects with backoff and re-sends the full state. Exception responses
// (invalid_input) leave the link open.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "firmware_iface/link/modbus_endpoint.h"
#include "firmware_iface/link/modbus_link.h"

struct _modbus;

namespace ae::controller {

/// Pure classification of errno after a failed libmodbus call; decides whether the link stays
/// usable:
///   invalid_input  the unit answered with an exception response: link fine, request refused
///   timeout        no (complete) answer in time: close, the stream may be out of step
///   io             bad CRC, wrong transaction/unit/function, bad length: close and resync
///   device_gone    reset, refused, broken pipe, not connected: close and reconnect
[[nodiscard]] ErrorKind modbus_error_kind(int err);

/// "Illegal data address (exception response)", "Connection timed out (timeout)" ...
[[nodiscard]] std::string modbus_reason(int err);

class LibmodbusLink final : public ModbusLink {
 public:
  /// Create the libmodbus context (nothing is opened yet).
  /// @param[in] endpoint  where and how to talk
  /// @param[in] name      the device address in every error, e.g. "modbus-tcp://127.0.0.1:1502/1"
  [[nodiscard]] static Result<std::unique_ptr<LibmodbusLink>> create(const ModbusEndpoint& endpoint, std::string name);
  ~LibmodbusLink() override;
  LibmodbusLink(const LibmodbusLink&) = delete;
  LibmodbusLink& operator=(const LibmodbusLink&) = delete;

  /// Connect (TCP) or open the port (RTU; the bus itself is only tested by the first request).
  [[nodiscard]] Status connect();
  void close();
  [[nodiscard]] bool connected() const { return connected_; }
  [[nodiscard]] const std::string& name() const { return name_; }

  [[nodiscard]] Result<Registers> read_holding(std::uint16_t address, std::uint16_t count) override;
  [[nodiscard]] Result<Registers> read_input(std::uint16_t address, std::uint16_t count) override;
  [[nodiscard]] Result<Bits> read_coils(std::uint16_t address, std::uint16_t count) override;
  [[nodiscard]] Result<Bits> read_discrete_inputs(std::uint16_t address, std::uint16_t count) override;
  [[nodiscard]] Status write_holding(std::uint16_t address, std::span<const std::uint16_t> values) override;
  [[nodiscard]] Status write_single(std::uint16_t address, std::uint16_t value) override;

 private:
  LibmodbusLink(_modbus* ctx, ModbusEndpoint endpoint, std::string name);
  [[nodiscard]] Error call_error(const std::string& what, int err);
  [[nodiscard]] Result<Registers> read(bool holding, std::uint16_t address, std::uint16_t count);
  [[nodiscard]] Result<Bits> read_bits(bool coils, std::uint16_t address, std::uint16_t count);

  _modbus* ctx_ = nullptr;
  ModbusEndpoint endpoint_;
  std::string name_;
  bool connected_ = false;
};

}  // namespace ae::controller
