// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/modbus_sim.h"

#include <algorithm>
#include <charconv>

#include "sim/devices/edutainer_lamp_emulator.h"
#include "sim/devices/light_log.h"

namespace ae::sim {

std::unique_ptr<ModbusDevice> make_modbus_emulator(const fw::modbus::ModbusMap& map, const Clock& clock,
                                                   const ModbusDimmerOptions& options) {
  const bool lamp = map.driver == "edutainer_lamp" || (map.signature && map.signature->text == "AELAMP");
  if (lamp) return std::make_unique<EdutainerLampModbusEmulator>(clock);
  return std::make_unique<ModbusDimmerEmulator>(map, clock, options);
}

Result<std::pair<std::string, int>> parse_host_port(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    return fail("failed to parse \"" + text + "\": expected HOST:PORT, e.g. 127.0.0.1:1502");
  int port = -1;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, port);
  if (ec != std::errc{} || end != last || port < 0 || port > 65535)
    return fail("failed to parse port \"" + text.substr(colon + 1) + "\": expected 0..65535");
  return std::pair{text.substr(0, colon), port};
}

Status run_modbus_sim(ModbusDevice& device, const Clock& clock, const ModbusSimOptions& options,
                      const volatile std::sig_atomic_t& stop) {
  std::unique_ptr<ModbusSlave> slave;
  std::string where;
  if (options.tcp) {
    auto hp = parse_host_port(*options.tcp);
    if (!hp) return hp.error().context("failed to start the modbus slave");
    auto s = ModbusSlave::tcp(hp->first, hp->second, device, options.unit);
    if (!s) return s.error().context("failed to start the modbus slave");
    slave = std::move(*s);
    where = "tcp " + hp->first + ":" + std::to_string(slave->port());
  } else if (options.rtu) {
    auto s = ModbusSlave::rtu(*options.rtu, device, options.unit);
    if (!s) return s.error().context("failed to start the modbus slave");
    slave = std::move(*s);
    where = "rtu " + options.rtu->device + " " + std::to_string(options.rtu->baud) + " 8" + options.rtu->parity +
            std::to_string(options.rtu->stop_bits);
  } else {
    return fail("failed to start the modbus slave: give --tcp HOST:PORT or --rtu DEVICE");
  }
  if (options.status != nullptr) {
    std::fprintf(options.status, "edutainer-sim: %s as unit %u on %s\n", device.name().c_str(), unsigned{options.unit},
                 where.c_str());
    std::fflush(options.status);
  }

  LightLogger log{options.log, options.log_interval};
  log.sample(clock.now(), device.light_at(clock.now()), true);
  const auto tick = std::chrono::duration_cast<std::chrono::milliseconds>(options.log_interval);
  while (stop == 0) {
    const ClockTime now = clock.now();
    if (options.duration && now >= *options.duration) break;
    auto served = slave->poll(std::clamp(tick, std::chrono::milliseconds{5}, std::chrono::milliseconds{200}));
    if (!served) return served.error().context("failed to serve " + where);
    log.sample(clock.now(), device.light_at(clock.now()));
  }
  log.sample(clock.now(), device.light_at(clock.now()), true);
  return ok();
}

}  // namespace ae::sim
