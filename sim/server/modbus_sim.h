// SPDX-License-Identifier: GPL-2.0-or-later
// The `edutainer-sim modbus` run loop: serve one emulated unit on TCP or RTU, apply its fades
// in real time and log the light as JSON lines until told to stop.
#pragma once

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "firmware_iface/core/result.h"
#include "firmware_iface/modbus_map.h"
#include "sim/devices/modbus_device.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/server/modbus_slave.h"

namespace ae::sim {

/// The emulator for a map: the Edutainer lamp's full register set (mode, commit, watchdog,
/// status) when map.driver is "edutainer_lamp" or its signature reads "AELAMP", else a generic
/// map-driven dimmer.
[[nodiscard]] std::unique_ptr<ModbusDevice> make_modbus_emulator(const fw::modbus::ModbusMap& map, const Clock& clock,
                                                                 const ModbusDimmerOptions& options);

/// "127.0.0.1:1502", "localhost:0", "[::1]:1502" -> host (without brackets) and port (0..65535).
[[nodiscard]] Result<std::pair<std::string, int>> parse_host_port(const std::string& text);

struct ModbusSimOptions {
  std::optional<std::string> tcp;     ///< HOST:PORT (port 0 = any free port)
  std::optional<SerialLine> rtu;      ///< or a serial line
  std::uint8_t unit = 1;
  std::FILE* log = nullptr;           ///< JSON lines; nullptr = no log
  std::string log_name = "the light log";  ///< what write errors call it ("light.jsonl", "stdout")
  ClockTime log_interval = std::chrono::milliseconds{50};
  std::optional<ClockTime> duration;    ///< stop by itself after this long
  std::ostream* status = nullptr;     ///< one "listening" line for people and scripts
  TcpLimits limits{};
};

/// One `--set ADDRESS=VALUE`: a holding register written before the unit is served.
struct RegisterSetting {
  std::uint16_t address = 0;
  std::uint16_t value = 0;
};

/// "13=100" -> {13, 100}; both decimal 0..65535, nothing else. Errors are invalid_input.
[[nodiscard]] Result<RegisterSetting> parse_register_setting(const std::string& text);

/// Write `settings` into `device` as a master's FC06 writes would, before serving: fade
/// registers last, so channel values show at once (within the fade minimum) and the fade
/// applies to what masters send later. A write the unit refuses (an unmapped address, a value
/// past the map's scale or the fade's range) is an invalid_input error naming the setting and
/// the Modbus exception; nothing is clamped or stored on the side.
[[nodiscard]] Status apply_register_settings(ModbusDevice& device, const fw::modbus::ModbusMap& map,
                                             std::span<const RegisterSetting> settings);

/// Serve until `stop` becomes non-zero (set it from a SIGINT/SIGTERM handler) or `duration` ends.
/// A log line that cannot be written ends the run with an I/O error.
/// @param[in] device  the unit; its clock must be `clock`
[[nodiscard]] Status run_modbus_sim(ModbusDevice& device, const Clock& clock, const ModbusSimOptions& options,
                                    const volatile std::sig_atomic_t& stop);

}  // namespace ae::sim
