// SPDX-License-Identifier: GPL-2.0-or-later
// edutainer-sim: emulated lights that real masters and the daemon can talk to.
//   edutainer-sim modbus --tcp 127.0.0.1:1502 --map wirenboard-mrgb [--unit 1] [--log FILE|-]
//   edutainer-sim modbus --rtu /dev/pts/3 --baud 19200 --parity N --map ledsc-rgbw
//   edutainer-sim list-maps
// The work is in sim/devices (modbus_sim.h, map_library.h); this file parses arguments,
// installs the signal handlers and reports errors.
// CLI11 2.1 trips gcc 12's -Wnull-dereference inside its own string helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <csignal>
#include <cstdio>
#include <vector>
#include <string>

#include "sim/devices/map_library.h"
#include "sim/devices/modbus_sim.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int /*sig*/) { g_stop = 1; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: select() returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a client that vanishes mid-reply must not kill the slave
}

int report(const ae::Error& e) {
  std::fprintf(stderr, "edutainer-sim: %s\n", e.message().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"edutainer-sim: emulated exhibition lights (a Modbus RGB controller slave) for tests and people"};
  app.require_subcommand(1);

  std::string maps_dir;
  auto* list = app.add_subcommand("list-maps", "list the Modbus register maps edutainer-sim can serve");
  list->add_option("--maps-dir", maps_dir, "folder of map files (default: $EDUTAINER_CONFIG_DIR/devices, /etc/edutainer/devices, the source tree's configs/devices)");

  auto* modbus = app.add_subcommand("modbus", "serve an emulated Modbus RGB(W) controller and log its light as JSON lines");
  std::string tcp, rtu, map_name, log_path = "-", parity = "N", response = "linear";
  int unit = 1, baud = 19200, stop_bits = 1, log_interval_ms = 50;
  double duration = 0.0;
  std::vector<std::string> initial;
  auto* tcp_opt = modbus->add_option("--tcp", tcp, "listen on HOST:PORT (PORT 0 = any free port, printed on stderr)");
  auto* rtu_opt = modbus->add_option("--rtu", rtu, "serve RTU on this serial device (e.g. a socat pty)");
  tcp_opt->excludes(rtu_opt);
  modbus->add_option("--map", map_name, "register map: NAME of configs/devices/NAME.toml, or a .toml path")->required();
  modbus->add_option("--maps-dir", maps_dir, "folder of map files");
  modbus->add_option("--unit", unit, "unit (slave) id")->check(CLI::Range(1, 247));
  modbus->add_option("--baud", baud, "RTU baud rate")->check(CLI::Range(1200, 921600));
  modbus->add_option("--parity", parity, "RTU parity")->check(CLI::IsMember({"N", "E", "O"}));
  modbus->add_option("--stop-bits", stop_bits, "RTU stop bits")->check(CLI::Range(1, 2));
  modbus->add_option("--log", log_path, "JSON-lines light log: FILE, or - for stdout (default -)");
  modbus->add_option("--log-interval-ms", log_interval_ms, "log interval while the light changes")->check(CLI::Range(1, 10000));
  modbus->add_option("--response", response, "how register levels become light (gamma22 models the Wiren Board log curve)")
      ->check(CLI::IsMember({"linear", "gamma22"}));
  modbus->add_option("--set", initial, "power-on value of a holding register, ADDRESS=VALUE (repeatable)");
  modbus->add_option("--duration", duration, "stop by itself after this many seconds (0 = run until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  const auto dir = ae::sim::resolve_maps_dir(maps_dir.empty() ? std::nullopt : std::optional<std::filesystem::path>{maps_dir});
  if (!dir) return report(dir.error());

  if (*list) {
    auto maps = ae::sim::list_maps(*dir);
    if (!maps) return report(maps.error());
    for (const auto& m : *maps) {
      if (m.error.empty()) std::printf("%-28s %s\n", m.id.c_str(), m.name.c_str());
      else std::printf("%-28s (invalid: %s)\n", m.id.c_str(), m.error.c_str());
    }
    return 0;
  }

  if (tcp.empty() && rtu.empty()) return report(ae::fail("failed to start: give --tcp HOST:PORT or --rtu DEVICE"));
  auto map = ae::sim::load_map(*dir, map_name);
  if (!map) return report(map.error());

  ae::sim::ModbusDimmerOptions dimmer;
  dimmer.response = response == "gamma22" ? ae::sim::Response::gamma22 : ae::sim::Response::linear;
  for (const std::string& item : initial) {
    unsigned address = 0, value = 0;
    char tail = 0;
    if (std::sscanf(item.c_str(), "%u=%u%c", &address, &value, &tail) != 2 || address > 65535 || value > 65535)
      return report(ae::fail("failed to parse --set \"" + item + "\": expected ADDRESS=VALUE, both 0..65535"));
    if (map->fade && address == map->fade->address) dimmer.fade_default = static_cast<std::uint16_t>(value);
    else dimmer.extra_holding[static_cast<std::uint16_t>(address)] = static_cast<std::uint16_t>(value);
  }

  std::FILE* log = nullptr;
  if (log_path == "-") {
    log = stdout;
  } else if (!log_path.empty()) {
    log = std::fopen(log_path.c_str(), "w");
    if (log == nullptr) return report(ae::fail("failed to open log file " + log_path));
  }

  ae::sim::SteadyClock clock;
  auto device = ae::sim::make_modbus_emulator(*map, clock, dimmer);
  ae::sim::ModbusSimOptions options;
  if (!tcp.empty()) options.tcp = tcp;
  if (!rtu.empty()) options.rtu = ae::sim::SerialLine{rtu, baud, parity[0], stop_bits};
  options.unit = static_cast<std::uint8_t>(unit);
  options.log = log;
  options.log_interval = std::chrono::milliseconds{log_interval_ms};
  if (duration > 0) options.duration = std::chrono::duration_cast<ae::sim::SimTime>(std::chrono::duration<double>(duration));
  options.status = stderr;

  install_signal_handlers();
  const auto status = ae::sim::run_modbus_sim(*device, clock, options, g_stop);
  if (log != nullptr && log != stdout) std::fclose(log);
  if (!status) return report(status.error());
  return 0;
}
