// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainerctl subcommands as plain functions (options in, text out, exit code back), so
// main() only parses arguments. Output goes to `out`, errors (naming the device) to `err`.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "firmware_iface/colour.h"

namespace ae::controller::cli {

struct Common {
  std::filesystem::path devices_dir;  // configs/devices
};

struct ColourArgs {
  std::string rgb;           // "R,G,B", 0-255 each
  std::optional<int> white;  // 0-255, lamps with a white channel
  int fade_ms = 0;
};

struct EncodeArgs {
  std::string kind;          // a device address, or modbus:MAP
  ColourArgs colour;
  bool keepalive = false;    // also the family's keep-alive / watchdog command
  int tickle_ms = 0;         // blink(1) server tickle timeout for --keepalive
  bool version = false;      // blink(1): the version request
  bool read = false;         // the read request `get` sends
};

struct UdevArgs {
  std::string group;
  std::optional<std::filesystem::path> output;  // write here instead of stdout
  std::optional<std::filesystem::path> check;   // exit 1 if this file differs
};

[[nodiscard]] int run_devices(const Common& common, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_set(const Common& common, const std::string& device, const ColourArgs& colour, std::ostream& out,
                          std::ostream& err);
[[nodiscard]] int run_get(const Common& common, const std::string& device, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_encode(const Common& common, const EncodeArgs& args, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_udev_rules(const Common& common, const UdevArgs& args, std::ostream& out, std::ostream& err);

}  // namespace ae::controller::cli
