// SPDX-License-Identifier: GPL-2.0-or-later
// The shape every emulated Modbus unit has: register reads and writes answered with a Modbus
// exception code (what the libmodbus slave in edutainer-sim sends back), plus the ModbusLink the
// controller's drivers talk to in-process. One unit per object.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "firmware_iface/link/modbus_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

/// Modbus exception codes (Modbus application protocol v1.1b3 §7); none = a normal reply.
enum class ModbusException : std::uint8_t {
  none = 0,
  illegal_function = 1,
  illegal_data_address = 2,
  illegal_data_value = 3,
  server_device_failure = 4,
};

[[nodiscard]] const char* to_string(ModbusException e);

enum class RegisterTable : std::uint8_t { holding, input };
/// The two bit tables: coils (FC01 read, FC05/FC15 write) and discrete inputs (FC02, read-only
/// to masters: a push button).
enum class BitTable : std::uint8_t { coils, discrete_inputs };

class ModbusDevice : public ModbusLink, public EmulatedDevice {
 public:
  static constexpr std::uint16_t kMaxRead = 125;        // registers per FC03/FC04
  static constexpr std::uint16_t kMaxWrite = 123;       // registers per FC16
  static constexpr std::uint16_t kMaxReadBits = 2000;   // bits per FC01/FC02
  static constexpr std::uint16_t kMaxWriteBits = 1968;  // coils per FC15

  /// Read `count` registers from `table` at `address` into `out` (resized to `count`).
  [[nodiscard]] virtual ModbusException read_registers(RegisterTable table, std::uint16_t address, std::uint16_t count,
                                                       Registers& out) = 0;
  /// Write holding registers. `single` = FC06 (one value), else FC16. Applies all or nothing.
  [[nodiscard]] virtual ModbusException write_registers(std::uint16_t address, std::span<const std::uint16_t> values,
                                                        bool single) = 0;
  /// Read `count` bits from `table` at `address` into `out` (resized to `count`). A unit
  /// without bits (the default) answers exception 2, as a real one with no such address does.
  [[nodiscard]] virtual ModbusException read_bits(BitTable table, std::uint16_t address, std::uint16_t count,
                                                  Bits& out);
  /// Write coils (FC05 one, FC15 several). All or nothing; the default unit has none (exception 2).
  [[nodiscard]] virtual ModbusException write_coils(std::uint16_t address, const Bits& values);
  /// Press (true) or release a button wired to discrete input `address` (tests, `edutainer-sim
  /// modbus --press`); the default unit has none (exception 2).
  [[nodiscard]] virtual ModbusException set_discrete_input(std::uint16_t address, bool on);
  /// The largest address in use + 1 per table (for sizing the libmodbus mapping).
  [[nodiscard]] virtual std::uint16_t table_size(RegisterTable table) const = 0;

  // ModbusLink, in terms of the two calls above; exceptions become errors naming the code.
  [[nodiscard]] Result<Registers> read_holding(std::uint16_t address, std::uint16_t count) final;
  [[nodiscard]] Result<Registers> read_input(std::uint16_t address, std::uint16_t count) final;
  [[nodiscard]] Result<Bits> read_coils(std::uint16_t address, std::uint16_t count) final;
  [[nodiscard]] Result<Bits> read_discrete_inputs(std::uint16_t address, std::uint16_t count) final;
  [[nodiscard]] Status write_holding(std::uint16_t address, std::span<const std::uint16_t> values) final;
  [[nodiscard]] Status write_single(std::uint16_t address, std::uint16_t value) final;

 protected:
  PlugState plug_;
};

}  // namespace ae::sim
