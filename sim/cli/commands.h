// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainer-sim subcommands as plain functions (options in, text out, exit code back, the
// codes of common/exit_codes.h), so main() only parses arguments. The accepted values are
// written here once: main() builds its help and CLI11 checks from them, and run_modbus()
// checks them again, so a caller that skips the parser gets the same answers.
#pragma once

#include <array>
#include <csignal>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::sim::cli {

struct IntRange {
  int min = 0;
  int max = 0;
  [[nodiscard]] constexpr bool contains(int v) const { return v >= min && v <= max; }
};

inline constexpr std::array<std::string_view, 3> kParities{"N", "E", "O"};
inline constexpr std::array<std::string_view, 2> kResponses{"linear", "gamma22"};
inline constexpr IntRange kUnits{1, 247};
inline constexpr IntRange kBauds{1200, 921600};
inline constexpr IntRange kStopBits{1, 2};
inline constexpr IntRange kLogIntervalsMs{1, 10000};
inline constexpr IntRange kBitAddresses{0, 65535};
/// --duration: 0 (run until SIGINT/SIGTERM) up to a year, in seconds.
inline constexpr double kMaxDurationS = 366.0 * 24 * 3600;

/// "N|E|O": the accepted values of a list, for help texts and messages.
[[nodiscard]] std::string join(std::span<const std::string_view> values, std::string_view separator = "|");

struct ListMapsArgs {
  std::optional<std::filesystem::path> maps_dir;
};

struct ModbusArgs {
  std::string tcp;  // HOST:PORT, or
  std::string rtu;  // a serial device
  std::string map;  // NAME of configs/devices/NAME.toml, or a .toml path
  std::optional<std::filesystem::path> maps_dir;
  int unit = 1;
  int baud = 19200;
  std::string parity = "N";
  int stop_bits = 1;
  std::string log = "-";  // FILE, "-" = stdout, "" = no log
  int log_interval_ms = 50;
  std::string response = "linear";
  std::vector<std::string> set;  // ADDRESS=VALUE, power-on register values
  std::vector<int> press;        // discrete inputs that read 1 (held visitor buttons)
  double duration_s = 0.0;       // 0 = until SIGINT/SIGTERM
  bool quiet = false;            // no "listening" line on `err`
};

/// Every value of `args` in its accepted range; errors are invalid_input naming the option.
[[nodiscard]] Status validate(const ModbusArgs& args);

[[nodiscard]] int run_list_maps(const ListMapsArgs& args, std::ostream& out, std::ostream& err);
/// Serve until `stop` is set (a signal handler) or the duration ends. The light log goes to
/// stdout or the --log file (a write error ends the run with exit 1); the "listening" line and
/// errors go to `err`.
[[nodiscard]] int run_modbus(const ModbusArgs& args, const volatile std::sig_atomic_t& stop, std::ostream& err);

}  // namespace ae::sim::cli
