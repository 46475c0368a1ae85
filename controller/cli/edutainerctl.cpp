// SPDX-License-Identifier: GPL-2.0-or-later
// edutainerctl: bring-up tool for the exhibition lights, without the daemon. Thin main: parse
// arguments with CLI11, call the subcommand, return its exit code.
// CLI11 2.1's inlined string splitting trips GCC 12's -Wnull-dereference (a false positive in
// the library header, not in this file).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <iostream>

#include "controller/cli/commands.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/udev_rules.h"

int main(int argc, char** argv) {
  using namespace ae::controller;
  CLI::App app{"edutainerctl: list, set, read and encode Edutainer exhibition lights"};
  app.require_subcommand(1);
  cli::Common common;
  std::string devices_dir = default_devices_dir().string();
  app.add_option("--devices-dir", devices_dir, "folder with catalogue.toml and the Modbus maps")
      ->capture_default_str();

  auto* devices = app.add_subcommand("devices", "list the connected lights the catalogue recognises");

  std::string set_device;
  cli::ColourArgs set_colour;
  auto* set = app.add_subcommand("set", "show a colour on a light");
  set->add_option("DEVICE", set_device,
                  "blink1[:SERIAL], blinkstick, luxafor, kuando, blynclight, delcom, hid:VID:PID[:SERIAL], "
                  "udmx[:SERIAL]/CHANNEL, modbus-tcp://HOST:PORT/UNIT?map=NAME, "
                  "modbus-rtu:///dev/ttyX?baud=19200&parity=N&unit=1&map=NAME, sim:NAME")
      ->required();
  set->add_option("--rgb", set_colour.rgb, "R,G,B, 0-255 each")->required();
  set->add_option("--white", set_colour.white, "white level 0-255 (lamps with a white channel)");
  set->add_option("--fade", set_colour.fade_ms, "transition time in ms (in the device where it can)");

  std::string get_device;
  auto* get = app.add_subcommand("get", "read the colour a light shows");
  get->add_option("DEVICE", get_device, "a device address, as for set")->required();

  cli::EncodeArgs enc;
  auto* encode = app.add_subcommand("encode", "print the exact bytes `set` would send (report id included); sends nothing");
  encode->add_option("KIND", enc.kind, "a device address as for set, or modbus:MAP for a register map")->required();
  encode->add_option("--rgb", enc.colour.rgb, "R,G,B, 0-255 each")->required();
  encode->add_option("--white", enc.colour.white, "white level 0-255");
  encode->add_option("--fade", enc.colour.fade_ms, "transition time in ms");
  encode->add_flag("--keepalive", enc.keepalive, "also the keep-alive / watchdog command (kuando, blink1)");
  encode->add_option("--tickle", enc.tickle_ms, "blink1 server-tickle timeout in ms for --keepalive");
  encode->add_flag("--version", enc.version, "also the version request (blink1)");
  encode->add_flag("--read", enc.read, "also the request `get` sends");

  cli::UdevArgs udev;
  udev.group = kDefaultLightsGroup;
  auto* rules = app.add_subcommand("udev-rules", "print udev rules for every catalogue device (usb and hidraw)");
  rules->add_option("--group", udev.group, "group owning the device nodes (plugdev for a desktop user)")
      ->capture_default_str();
  rules->add_option("--output", udev.output, "write to this file instead of stdout");
  rules->add_option("--check", udev.check, "exit 1 if this file is not what would be generated");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  common.devices_dir = devices_dir;
  if (*devices) return cli::run_devices(common, std::cout, std::cerr);
  if (*set) return cli::run_set(common, set_device, set_colour, std::cout, std::cerr);
  if (*get) return cli::run_get(common, get_device, std::cout, std::cerr);
  if (*encode) return cli::run_encode(common, enc, std::cout, std::cerr);
  if (*rules) return cli::run_udev_rules(common, udev, std::cout, std::cerr);
  return 2;
}
