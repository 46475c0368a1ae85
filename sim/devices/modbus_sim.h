// SPDX-License-Identifier: GPL-2.0-or-later
// The `edutainer-sim modbus` run loop: serve one emulated unit on TCP or RTU, apply its fades
// in real time and log the light as JSON lines until told to stop.
#pragma once

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "firmware_iface/core/result.h"
#include "firmware_iface/modbus_map.h"
#include "sim/devices/modbus_device.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/devices/modbus_slave.h"

namespace ae::sim {

/// The emulator for a map: the Edutainer lamp's full register set (mode, commit, watchdog,
/// status) when map.driver is "edutainer_lamp" or its signature reads "AELAMP", else a generic
/// map-driven dimmer.
[[nodiscard]] std::unique_ptr<ModbusDevice> make_modbus_emulator(const fw::modbus::ModbusMap& map, const Clock& clock,
                                                                 const ModbusDimmerOptions& options);

/// "127.0.0.1:1502" -> host and port (port 0..65535).
[[nodiscard]] Result<std::pair<std::string, int>> parse_host_port(const std::string& text);

struct ModbusSimOptions {
  std::optional<std::string> tcp;     ///< HOST:PORT (port 0 = any free port)
  std::optional<SerialLine> rtu;      ///< or a serial line
  std::uint8_t unit = 1;
  std::FILE* log = nullptr;           ///< JSON lines; nullptr = no log
  ClockTime log_interval = std::chrono::milliseconds{50};
  std::optional<ClockTime> duration;    ///< stop by itself after this long
  std::FILE* status = nullptr;        ///< one "listening" line for people and scripts
};

/// Serve until `stop` becomes non-zero (set it from a SIGINT/SIGTERM handler) or `duration` ends.
/// @param[in] device  the unit; its clock must be `clock`
[[nodiscard]] Status run_modbus_sim(ModbusDevice& device, const Clock& clock, const ModbusSimOptions& options,
                                    const volatile std::sig_atomic_t& stop);

}  // namespace ae::sim
