// SPDX-License-Identifier: GPL-2.0-or-later
// edutainer-sim: emulated lights that real masters and the daemon can talk to.
//   edutainer-sim modbus --tcp 127.0.0.1:1502 --map wirenboard-mrgb [--unit 1] [--log FILE|-]
//   edutainer-sim modbus --rtu /dev/pts/3 --baud 19200 --parity N --map ledsc-rgbw
//   edutainer-sim list-maps
// Thin main: parse arguments with CLI11, install the signal handlers, call the command
// (sim/cli/commands.h), return its exit code (common/exit_codes.h: usage errors are 2).
// CLI11 2.1 trips gcc 12's -Wnull-dereference inside its own string helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "common/exit_codes.h"
#include "sim/cli/commands.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int /*sig*/) { g_stop = 1; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll() returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a client that vanishes mid-reply must not kill the slave
}

std::vector<std::string> strings(std::span<const std::string_view> values) { return {values.begin(), values.end()}; }

CLI::Range range(ae::sim::cli::IntRange r) { return CLI::Range(r.min, r.max); }

}  // namespace

int main(int argc, char** argv) {
  namespace cli = ae::sim::cli;
  CLI::App app{"edutainer-sim: emulated exhibition lights (a Modbus RGB controller slave) for tests and people"};
  app.require_subcommand(1);

  cli::ListMapsArgs list_args;
  auto* list = app.add_subcommand("list-maps", "list the Modbus register maps edutainer-sim can serve");
  list->add_option("--maps-dir", list_args.maps_dir,
                   "folder of map files (default: $EDUTAINER_CONFIG_DIR/devices, /etc/edutainer/devices, the source "
                   "tree's configs/devices)");

  cli::ModbusArgs m;
  auto* modbus =
      app.add_subcommand("modbus", "serve an emulated Modbus RGB(W) controller and log its light as JSON lines");
  auto* tcp_opt = modbus->add_option("--tcp", m.tcp,
                                     "listen on HOST:PORT, [IPV6]:PORT (PORT 0 = any free port; the "
                                     "bound address is printed on stderr)");
  auto* rtu_opt = modbus->add_option("--rtu", m.rtu, "serve RTU on this serial device (e.g. a socat pty)");
  tcp_opt->excludes(rtu_opt);
  modbus->add_option("--map", m.map, "register map: NAME of configs/devices/NAME.toml, or a .toml path")->required();
  modbus->add_option("--maps-dir", m.maps_dir, "folder of map files");
  modbus->add_option("--unit", m.unit, "unit (slave) id")->check(range(cli::kUnits));
  modbus->add_option("--baud", m.baud, "RTU baud rate")->check(range(cli::kBauds));
  modbus->add_option("--parity", m.parity, "RTU parity: " + cli::join(cli::kParities))
      ->check(CLI::IsMember(strings(cli::kParities)));
  modbus->add_option("--stop-bits", m.stop_bits, "RTU stop bits")->check(range(cli::kStopBits));
  modbus->add_option("--log", m.log, "JSON-lines light log: FILE, or - for stdout (default -)");
  modbus->add_option("--log-interval-ms", m.log_interval_ms, "log interval while the light changes")
      ->check(range(cli::kLogIntervalsMs));
  modbus
      ->add_option("--response", m.response,
                   "how register levels become light: " + cli::join(cli::kResponses) +
                       " (gamma22 models the Wiren Board log curve)")
      ->check(CLI::IsMember(strings(cli::kResponses)));
  modbus->add_option("--set", m.set,
                     "power-on value of a holding register the map has, ADDRESS=VALUE (repeatable; refused like a "
                     "master's write if the unit would refuse it)");
  modbus
      ->add_option("--press", m.press,
                   "discrete input N (0-based) reads 1, a held visitor button (repeatable; the dimmer has input 0)")
      ->check(range(cli::kBitAddresses));
  modbus->add_option("--duration", m.duration_s,
                     "stop by itself after this many seconds (0 = run until SIGINT/SIGTERM; at most a year)");
  modbus->add_flag("-q,--quiet", m.quiet, "no \"listening\" line on stderr (errors only)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // prints the message and the usage hint
    return ae::kExitUsage;
  }

  if (*list) return cli::run_list_maps(list_args, std::cout, std::cerr);
  install_signal_handlers();
  return cli::run_modbus(m, g_stop, std::cerr);
}
