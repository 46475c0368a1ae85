// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerctl: bring-up tool for the exhibition lights (devices, set, get, encode, udev-rules,
// without the daemon) and a client of a running edutainerd (status, reveal, cycle, blackout,
// through its HTTP API: daemon_commands.h). Thin main, the
// shape of every executable here: parse arguments with CLI11 (a parse error exits 2), call the
// subcommand's run_*() (commands.h), catch at the edge. Exit codes: common/exit_codes.h.
// CLI11 2.1's inlined string splitting trips GCC 12's -Wnull-dereference (a false positive in
// the library header, not in this file).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "common/exit_codes.h"
#include "controller/cli/commands.h"
#include "controller/cli/daemon_commands.h"
#include "controller/devices/address.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/udev_rules.h"

namespace {

constexpr const char* kWhiteHelp =
    "white level 0-255; a light without a white channel shows it added into R, G and B (each capped at full)";
std::string fade_help() {
  return "transition time in ms, 0-" + std::to_string(ae::controller::cli::kMaxFadeMs) +
         "; run in the device, refused when longer than the device can run; a light without fades of "
         "its own shows the colour at once (`set` says so)";
}

/// The address forms for help, with the HID families of the catalogue the run will read
/// (--devices-dir if given, else the default folder); the bare forms when it does not load.
std::string device_help(int argc, char** argv, const std::string& devices_dir) {
  std::string dir = devices_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--devices-dir" && i + 1 < argc) dir = argv[i + 1];
    if (arg.starts_with("--devices-dir=")) dir = std::string(arg.substr(14));
  }
  const auto catalogue = ae::controller::load_catalogue(dir);
  if (!catalogue) return ae::controller::address_forms();
  return ae::controller::address_forms(catalogue->families());
}

/// --api and --token-file, on each daemon command.
void add_daemon_options(CLI::App* cmd, ae::controller::cli::DaemonArgs& args) {
  cmd->add_option("--api", args.api, "edutainerd's API, http://HOST:PORT (its [api] listen)")->capture_default_str();
  cmd->add_option("--token-file", args.token_file,
                  "file holding the bearer token, for a daemon listening beyond 127.0.0.1 ([api] token_file)");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ae::controller;
  CLI::App app{"edutainerctl: list, set, read and encode Edutainer exhibition lights; command a running edutainerd"};
  app.require_subcommand(1);
  cli::Common common;
  std::string devices_dir = default_devices_dir().string();
  app.add_option("--devices-dir", devices_dir, "folder with catalogue.toml and the Modbus maps")
      ->capture_default_str();

  auto* devices = app.add_subcommand("devices", "list the connected lights the catalogue recognises");

  std::string set_device;
  cli::ColourArgs set_colour;
  auto* set = app.add_subcommand("set", "show a colour on a light");
  set->add_option("DEVICE", set_device, device_help(argc, argv, devices_dir))->required();
  set->add_option("--rgb", set_colour.rgb, "R,G,B, 0-255 each")->required();
  set->add_option("--white", set_colour.white, kWhiteHelp);
  set->add_option("--fade", set_colour.fade_ms, fade_help());

  std::string get_device;
  auto* get = app.add_subcommand("get", "read the colour a light shows");
  get->add_option("DEVICE", get_device, "a device address, as for set")->required();

  cli::EncodeArgs enc;
  auto* encode = app.add_subcommand("encode", "print the exact bytes `set` would send (report id included); sends nothing");
  encode->add_option("KIND", enc.kind, "a device address as for set, or modbus:MAP for a register map")->required();
  encode->add_option("--rgb", enc.colour.rgb, "R,G,B, 0-255 each")->required();
  encode->add_option("--white", enc.colour.white, kWhiteHelp);
  encode->add_option("--fade", enc.colour.fade_ms, fade_help());
  encode->add_flag("--keepalive", enc.keepalive, "also the keep-alive / watchdog command (kuando, blink1)");
  encode->add_option("--tickle", enc.tickle_ms, "blink1 server-tickle timeout in ms for --keepalive");
  encode->add_flag("--version", enc.version, "also the version request (blink1)");
  encode->add_flag("--read", enc.read, "also the request `get` sends");

  cli::UdevArgs udev;
  udev.group = kDefaultLightsGroup;
  auto* rules = app.add_subcommand("udev-rules", "print udev rules for every catalogue device (usb and hidraw)");
  rules->add_option("--group", udev.group,
                    std::string("group owning the device nodes (plugdev for a desktop user): ") + kGroupNameForm)
      ->capture_default_str();
  rules->add_option("--output", udev.output, "write to this file instead of stdout");
  rules->add_option("--check", udev.check, "exit 3 if this file is not what would be generated");

  cli::DaemonArgs daemon;
  auto* status = app.add_subcommand("status", "edutainerd's stations: light, what it reveals, source, device health");
  add_daemon_options(status, daemon);

  cli::RevealArgs reveal;
  auto* reveal_cmd =
      app.add_subcommand("reveal", "show one light or structure on a station now, then back to its program");
  reveal_cmd->add_option("STATION", reveal.station, "the station's name in the show file")->required();
  auto* light_opt = reveal_cmd->add_option("--light", reveal.light, "red, green, blue, white or off");
  auto* rgb_opt = reveal_cmd->add_option("--rgb", reveal.rgb, "R,G,B, 0-255 each");
  auto* structure_opt =
      reveal_cmd->add_option("--structure", reveal.structure, "a structure of the station's print, e.g. vessels");
  light_opt->excludes(rgb_opt)->excludes(structure_opt);
  rgb_opt->excludes(structure_opt);
  reveal_cmd->add_option(
      "--hold-ms", reveal.hold_ms,
      "how long before the program resumes, 1-" + std::to_string(cli::kMaxHoldMs) + " ms (default: the show's hold)");
  add_daemon_options(reveal_cmd, daemon);

  std::string cycle_station;
  auto* cycle = app.add_subcommand("cycle", "a station back to its program (ends a reveal or blackout there)");
  cycle->add_option("STATION", cycle_station, "the station's name in the show file")->required();
  add_daemon_options(cycle, daemon);

  auto* blackout = app.add_subcommand("blackout", "every station off until cycle or reveal");
  add_daemon_options(blackout, daemon);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0; every other parse error is a usage error.
    return app.exit(e) == 0 ? ae::kExitOk : ae::kExitUsage;
  }
  common.devices_dir = devices_dir;
  try {
    if (*devices) return cli::run_devices(common, std::cout, std::cerr);
    if (*set) return cli::run_set(common, set_device, set_colour, std::cout, std::cerr);
    if (*get) return cli::run_get(common, get_device, std::cout, std::cerr);
    if (*encode) return cli::run_encode(common, enc, std::cout, std::cerr);
    if (*rules) return cli::run_udev_rules(common, udev, std::cout, std::cerr);
    if (*status) return cli::run_status(daemon, std::cout, std::cerr);
    if (*reveal_cmd) return cli::run_reveal(daemon, reveal, std::cout, std::cerr);
    if (*cycle) return cli::run_cycle(daemon, cycle_station, std::cout, std::cerr);
    if (*blackout) return cli::run_blackout(daemon, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "edutainerctl: unexpected error: " << e.what() << "\n";
    return ae::kExitFailure;
  }
  return ae::kExitUsage;
}
