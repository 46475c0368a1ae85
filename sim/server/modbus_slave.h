// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus slave over libmodbus (TCP with several clients, or RTU on a serial line / pty) that
// serves one emulated unit (a ModbusDevice). Every request is validated and answered by the
// device before libmodbus builds the reply, so unmapped addresses and bad values get exception
// replies and libmodbus 3.1.6's own reply checks (devices.md §6.2) never see a bad frame.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

struct SerialLine {
  std::string device;     ///< e.g. /dev/pts/3
  int baud = 19200;
  char parity = 'N';      ///< 'N', 'E' or 'O'
  int stop_bits = 1;
};

class ModbusSlave {
 public:
  /// Listen on `host`:`port` (port 0 = any free port; see port()).
  /// @param[in] device  the unit to serve (must outlive the slave)
  /// @param[in] unit    unit id answered (TCP also answers 0 and 255, the "no unit" ids)
  [[nodiscard]] static Result<std::unique_ptr<ModbusSlave>> tcp(const std::string& host, int port, ModbusDevice& device,
                                                                std::uint8_t unit);
  /// Open a serial line as RTU slave `unit`.
  [[nodiscard]] static Result<std::unique_ptr<ModbusSlave>> rtu(const SerialLine& line, ModbusDevice& device,
                                                                std::uint8_t unit);
  ~ModbusSlave();
  ModbusSlave(const ModbusSlave&) = delete;
  ModbusSlave& operator=(const ModbusSlave&) = delete;

  /// Wait up to `timeout` for requests and answer those that arrived. Returns the number of
  /// requests answered; an interrupted wait (a signal) returns 0. Errors only for a broken
  /// listening socket; clients that go away are dropped quietly.
  [[nodiscard]] Result<int> poll(std::chrono::milliseconds timeout);
  /// The TCP port actually bound (0 for RTU).
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::size_t clients() const { return clients_.size(); }
  /// Requests answered with an exception so far.
  [[nodiscard]] int exceptions() const { return exceptions_; }

 private:
  struct Context;  // the libmodbus handles
  ModbusSlave(ModbusDevice& device, std::uint8_t unit);
  [[nodiscard]] bool answer(int length);  // false: the connection is broken

  ModbusDevice& device_;
  std::uint8_t unit_;
  std::unique_ptr<Context> ctx_;
  bool rtu_ = false;
  int listen_fd_ = -1;
  int port_ = 0;
  std::vector<int> clients_;
  int exceptions_ = 0;
};

}  // namespace ae::sim
