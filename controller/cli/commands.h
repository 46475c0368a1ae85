// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainerctl subcommands as plain functions (options in, text out, exit code back), so
// main() only parses arguments and tests call them directly. Output goes to `out`, errors
// (naming the device) to `err`. Exit codes are common/exit_codes.h's: 0 ok, 1 failure (a
// device, the disk), 2 usage or input error (a flag, an address, a value a device cannot
// take), 3 a check failed (udev-rules --check).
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

/// The longest --fade accepted at all (1 h); each light may take less (Capabilities::max_device_fade).
inline constexpr int kMaxFadeMs = 3600000;

struct ColourArgs {
  std::string rgb;           // "R,G,B", 0-255 each
  std::optional<int> white;  // 0-255; lights without a white channel show it added into R, G, B
  int fade_ms = 0;           // 0-kMaxFadeMs; refused when longer than the light's device fade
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
  std::optional<std::filesystem::path> check;   // exit 3 if this file differs
};

[[nodiscard]] int run_devices(const Common& common, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_set(const Common& common, const std::string& device, const ColourArgs& colour, std::ostream& out,
                          std::ostream& err);
[[nodiscard]] int run_get(const Common& common, const std::string& device, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_encode(const Common& common, const EncodeArgs& args, std::ostream& out, std::ostream& err);
[[nodiscard]] int run_udev_rules(const Common& common, const UdevArgs& args, std::ostream& out, std::ostream& err);

}  // namespace ae::controller::cli
