// SPDX-License-Identifier: GPL-2.0-or-later
// The Modbus transport seam (house rule R1), one unit (slave) per link: registers for lights,
// bits (coils, discrete inputs) for visitor buttons. libmodbus implements it
// in controller/transport/ (TCP and RTU), the emulated dimmers in sim/devices/.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae {

using Registers = std::vector<std::uint16_t>;
/// Coils or discrete inputs, one element per bit, in address order (a visitor button).
using Bits = std::vector<bool>;

class ModbusLink {
 public:
  virtual ~ModbusLink() = default;
  /// Function code 03.
  [[nodiscard]] virtual Result<Registers> read_holding(std::uint16_t address, std::uint16_t count) = 0;
  /// Function code 04.
  [[nodiscard]] virtual Result<Registers> read_input(std::uint16_t address, std::uint16_t count) = 0;
  /// Function code 01 (coils, the bits a master may also write).
  [[nodiscard]] virtual Result<Bits> read_coils(std::uint16_t address, std::uint16_t count) = 0;
  /// Function code 02 (discrete inputs, read-only bits such as a push button).
  [[nodiscard]] virtual Result<Bits> read_discrete_inputs(std::uint16_t address, std::uint16_t count) = 0;
  /// Function code 16 (write multiple); one register written with code 16 too.
  [[nodiscard]] virtual Status write_holding(std::uint16_t address, std::span<const std::uint16_t> values) = 0;
  /// Function code 06 (write single), for devices that accept no code 16.
  [[nodiscard]] virtual Status write_single(std::uint16_t address, std::uint16_t value) = 0;
};

}  // namespace ae
