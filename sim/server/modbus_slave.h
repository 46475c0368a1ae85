// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus slave serving one emulated unit (a ModbusDevice) to real masters: Modbus TCP on a
// poll() loop of its own (every connection has its own buffers and frame deadline, so a slow or
// stalled client delays nobody else), or RTU on a serial line / pty through libmodbus. Requests
// are answered by answer_pdu (modbus_pdu.h), so unmapped addresses and bad values get exception
// replies and libmodbus 3.1.6's own reply checks (devices.md §6.2) never see a bad frame.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "firmware_iface/core/bytes.h"
#include "firmware_iface/core/result.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

struct SerialLine {
  std::string device;     ///< e.g. /dev/pts/3
  int baud = 19200;
  char parity = 'N';      ///< 'N', 'E' or 'O'
  int stop_bits = 1;
};

/// Bounds of the TCP server.
struct TcpLimits {
  int backlog = 512;                              ///< listen() backlog (the kernel caps it at somaxconn)
  std::size_t max_clients = 1000;                 ///< further connections are accepted and closed at once
  std::chrono::milliseconds frame_timeout{2000};  ///< a partial frame older than this drops its connection
  std::size_t max_pending_reply = 64 * 1024;      ///< a client that reads none of its replies is dropped
};

class ModbusSlave {
 public:
  /// Listen on `host`:`port` (port 0 = any free port; see address() and port()). `host` is
  /// resolved with getaddrinfo ("localhost", "127.0.0.1", "::1", "0.0.0.0"); a host that does
  /// not resolve or cannot be bound is an error naming it.
  /// @param[in] device  the unit to serve (must outlive the slave)
  /// @param[in] unit    unit id answered (TCP also answers 0 and 255, the "no unit" ids)
  [[nodiscard]] static Result<std::unique_ptr<ModbusSlave>> tcp(const std::string& host, int port, ModbusDevice& device,
                                                                std::uint8_t unit, const TcpLimits& limits = {});
  /// Serve RTU on a serial line.
  [[nodiscard]] static Result<std::unique_ptr<ModbusSlave>> rtu(const SerialLine& line, ModbusDevice& device,
                                                                std::uint8_t unit);
  ~ModbusSlave();
  ModbusSlave(const ModbusSlave&) = delete;
  ModbusSlave& operator=(const ModbusSlave&) = delete;

  /// Wait up to `timeout` for requests and answer those that arrived. Returns the number of
  /// requests answered; an interrupted wait (a signal) returns 0. Errors only for a broken
  /// listening socket; clients that go away or break the protocol are dropped quietly.
  [[nodiscard]] Result<int> poll(std::chrono::milliseconds timeout);
  /// The TCP port actually bound (0 for RTU).
  [[nodiscard]] int port() const { return port_; }
  /// Where it serves: "127.0.0.1:1502", "[::1]:1502" (the bound address), or the serial device.
  [[nodiscard]] const std::string& address() const { return address_; }
  [[nodiscard]] std::size_t clients() const;
  /// Requests answered with an exception so far.
  [[nodiscard]] int exceptions() const { return exceptions_; }

 private:
  struct Tcp;  // the listening socket and the connections
  struct Rtu;  // the libmodbus handle
  ModbusSlave(ModbusDevice& device, std::uint8_t unit);
  [[nodiscard]] Result<int> poll_tcp(std::chrono::milliseconds timeout);
  [[nodiscard]] Result<int> poll_rtu(std::chrono::milliseconds timeout);
  /// The reply PDU to a request PDU addressed to `unit` (counts exceptions).
  [[nodiscard]] Bytes answer(std::uint8_t unit, std::span<const std::uint8_t> pdu);

  ModbusDevice& device_;
  std::uint8_t unit_;
  std::unique_ptr<Tcp> tcp_;
  std::unique_ptr<Rtu> rtu_;
  int port_ = 0;
  std::string address_;
  int exceptions_ = 0;
};

}  // namespace ae::sim
