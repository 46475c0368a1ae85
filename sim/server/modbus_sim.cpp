// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/server/modbus_sim.h"

#include <algorithm>
#include <charconv>
#include <ostream>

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
    return fail(ErrorKind::invalid_input, "failed to parse \"" + text + "\": expected HOST:PORT, e.g. 127.0.0.1:1502");
  std::string host = text.substr(0, colon);
  if (host.front() == '[') {
    if (host.size() < 3 || host.back() != ']')
      return fail(ErrorKind::invalid_input, "failed to parse \"" + text + "\": expected [IPV6]:PORT, e.g. [::1]:1502");
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string::npos) {
    return fail(ErrorKind::invalid_input, "failed to parse \"" + text + "\": write an IPv6 address in brackets, [::1]:1502");
  }
  int port = -1;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, port);
  if (ec != std::errc{} || end != last || port < 0 || port > 65535)
    return fail(ErrorKind::invalid_input, "failed to parse port \"" + text.substr(colon + 1) + "\": expected 0..65535");
  return std::pair{host, port};
}

Result<RegisterSetting> parse_register_setting(const std::string& text) {
  const auto bad = [&] {
    return fail(ErrorKind::invalid_input, "failed to parse --set \"" + text + "\": expected ADDRESS=VALUE, both 0..65535");
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) return bad();
  auto number = [](std::string_view s) -> std::optional<std::uint16_t> {
    unsigned v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || v > 65535) return std::nullopt;
    return static_cast<std::uint16_t>(v);
  };
  const std::string_view all{text};
  const auto address = number(all.substr(0, eq));
  const auto value = number(all.substr(eq + 1));
  if (!address || !value) return bad();
  return RegisterSetting{*address, *value};
}

Status apply_register_settings(ModbusDevice& device, const fw::modbus::ModbusMap& map,
                               std::span<const RegisterSetting> settings) {
  const auto is_fade = [&](const RegisterSetting& s) { return map.fade && s.address == map.fade->address; };
  auto write = [&](const RegisterSetting& s) -> Status {
    const std::uint16_t value[1] = {s.value};
    const ModbusException e = device.write_registers(s.address, value, true);
    if (e == ModbusException::none) return ok();
    return fail(ErrorKind::invalid_input, "failed to apply --set " + std::to_string(s.address) + "=" +
                                              std::to_string(s.value) + ": " + device.name() + " refuses it (" +
                                              to_string(e) + ")");
  };
  for (const RegisterSetting& s : settings)
    if (!is_fade(s)) AE_TRY(write(s), "failed to set the power-on registers");
  for (const RegisterSetting& s : settings)
    if (is_fade(s)) AE_TRY(write(s), "failed to set the power-on registers");
  return ok();
}

Status run_modbus_sim(ModbusDevice& device, const Clock& clock, const ModbusSimOptions& options,
                      const volatile std::sig_atomic_t& stop) {
  std::unique_ptr<ModbusSlave> slave;
  std::string where;
  if (options.tcp) {
    auto hp = parse_host_port(*options.tcp);
    if (!hp) return hp.error().context("failed to start the modbus slave");
    auto s = ModbusSlave::tcp(hp->first, hp->second, device, options.unit, options.limits);
    if (!s) return s.error().context("failed to start the modbus slave");
    slave = std::move(*s);
    where = "tcp " + slave->address();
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
    *options.status << "edutainer-sim: " << device.name() << " as unit " << unsigned{options.unit} << " on " << where
                    << std::endl;
  }

  LightLogger log{options.log, options.log_interval, options.log_name};
  AE_TRY(log.sample(clock.now(), device.light_at(clock.now()), true), "failed to log the light");
  const auto tick = std::chrono::duration_cast<std::chrono::milliseconds>(options.log_interval);
  while (stop == 0) {
    const ClockTime now = clock.now();
    if (options.duration && now >= *options.duration) break;
    auto served = slave->poll(std::clamp(tick, std::chrono::milliseconds{5}, std::chrono::milliseconds{200}));
    if (!served) return served.error().context("failed to serve " + where);
    AE_TRY(log.sample(clock.now(), device.light_at(clock.now())), "failed to log the light");
  }
  AE_TRY(log.sample(clock.now(), device.light_at(clock.now()), true), "failed to log the light");
  return ok();
}

}  // namespace ae::sim
