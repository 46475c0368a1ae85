// SPDX-License-Identifier: GPL-2.0-or-later
// Where and how to reach one Modbus unit: a pure value of the device model (parsed from an
// address, held by the Modbus drivers, handed to a LinkProvider). The transports that use it
// (libmodbus in controller/transport/, the emulators in sim/) include this, not the reverse.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace ae {

struct ModbusEndpoint {
  enum class Kind { tcp, rtu };
  Kind kind = Kind::tcp;
  // TCP
  std::string host;
  std::uint16_t port = 502;
  // RTU
  std::string device;        // "/dev/ttyUSB0"
  int baud = 19200;
  char parity = 'N';         // 'N', 'E' or 'O'
  int data_bits = 8;
  int stop_bits = 1;
  // both
  int unit = 1;              // slave id 1-247 (0 = broadcast, 255 = TCP "unused")
  std::chrono::milliseconds response_timeout{300};
  std::chrono::milliseconds byte_timeout{100};
};

}  // namespace ae
