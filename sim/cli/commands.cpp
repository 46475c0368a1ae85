// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/cli/commands.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <utility>

#include "common/clock/clock.h"
#include "common/exit_codes.h"
#include "sim/devices/map_library.h"
#include "sim/server/modbus_sim.h"

namespace ae::sim::cli {

namespace {

int report(std::ostream& err, const Error& e) {
  err << "edutainer-sim: " << e.message() << "\n";
  return exit_code_for(e);
}

Status check_range(const char* option, int value, IntRange range) {
  if (range.contains(value)) return ok();
  return fail(ErrorKind::invalid_input, std::string("failed to read ") + option + " " + std::to_string(value) +
                                            ": expected " + std::to_string(range.min) + ".." +
                                            std::to_string(range.max));
}

Status check_member(const char* option, const std::string& value, std::span<const std::string_view> accepted) {
  if (std::find(accepted.begin(), accepted.end(), value) != accepted.end()) return ok();
  return fail(ErrorKind::invalid_input,
              std::string("failed to read ") + option + " \"" + value + "\": expected " + join(accepted, ", "));
}

/// The light log's stream: stdout, a file opened for writing, or none. Closes a file it opened.
class LogFile {
 public:
  [[nodiscard]] Status open(const std::string& path) {
    path_ = path;
    if (path == "-") {
      file_ = stdout;
      name_ = "stdout";
    } else if (!path.empty()) {
      file_ = std::fopen(path.c_str(), "w");
      if (file_ == nullptr) return fail(ErrorKind::io, "failed to open log file " + path + ": " + std::strerror(errno));
      owned_ = true;
      name_ = "log file " + path;
    }
    return ok();
  }
  /// Close a file it opened; a failed close (the last buffered bytes lost) is an error.
  [[nodiscard]] Status close() {
    if (!owned_) return ok();
    owned_ = false;
    if (std::fclose(std::exchange(file_, nullptr)) != 0)
      return fail(ErrorKind::io, "failed to write log file " + path_ + ": " + std::strerror(errno));
    return ok();
  }
  ~LogFile() {
    if (owned_) std::fclose(file_);
  }
  [[nodiscard]] std::FILE* file() const { return file_; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string path_;
  std::string name_ = "the light log";
  std::FILE* file_ = nullptr;
  bool owned_ = false;
};

}  // namespace

std::string join(std::span<const std::string_view> values, std::string_view separator) {
  std::string out;
  for (std::string_view v : values) {
    if (!out.empty()) out += separator;
    out += v;
  }
  return out;
}

Status validate(const ModbusArgs& a) {
  if (a.tcp.empty() == a.rtu.empty())
    return fail(ErrorKind::invalid_input, "failed to start: give one of --tcp HOST:PORT or --rtu DEVICE");
  if (a.map.empty()) return fail(ErrorKind::invalid_input, "failed to start: give --map NAME");
  AE_TRY(check_range("--unit", a.unit, kUnits), "failed to start");
  AE_TRY(check_range("--baud", a.baud, kBauds), "failed to start");
  AE_TRY(check_range("--stop-bits", a.stop_bits, kStopBits), "failed to start");
  AE_TRY(check_range("--log-interval-ms", a.log_interval_ms, kLogIntervalsMs), "failed to start");
  AE_TRY(check_member("--parity", a.parity, kParities), "failed to start");
  AE_TRY(check_member("--response", a.response, kResponses), "failed to start");
  if (!std::isfinite(a.duration_s) || a.duration_s < 0 || a.duration_s > kMaxDurationS) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", a.duration_s);
    return fail(ErrorKind::invalid_input, std::string("failed to start: failed to read --duration ") + text +
                                              ": expected 0 (until stopped) up to " +
                                              std::to_string(static_cast<long>(kMaxDurationS)) + " seconds");
  }
  for (const std::string& item : a.set) AE_TRY(parse_register_setting(item), "failed to start");
  for (const int input : a.press) AE_TRY(check_range("--press", input, kBitAddresses), "failed to start");
  return ok();
}

int run_list_maps(const ListMapsArgs& args, std::ostream& out, std::ostream& err) {
  const auto dir = resolve_maps_dir(args.maps_dir);
  if (!dir) return report(err, dir.error());
  auto maps = list_maps(*dir);
  if (!maps) return report(err, maps.error());
  for (const auto& m : *maps) {
    char line[512];
    if (m.error.empty())
      std::snprintf(line, sizeof line, "%-28s %s\n", m.id.c_str(), m.name.c_str());
    else
      std::snprintf(line, sizeof line, "%-28s (invalid: %s)\n", m.id.c_str(), m.error.c_str());
    out << line;
  }
  return out ? kExitOk : kExitFailure;
}

int run_modbus(const ModbusArgs& args, const volatile std::sig_atomic_t& stop, std::ostream& err) {
  if (Status valid = validate(args); !valid) return report(err, valid.error());
  const auto dir = resolve_maps_dir(args.maps_dir);
  if (!dir) return report(err, dir.error());
  auto map = load_map(*dir, args.map);
  if (!map) return report(err, map.error());

  std::vector<RegisterSetting> settings;
  for (const std::string& item : args.set) settings.push_back(*parse_register_setting(item));

  ModbusDimmerOptions dimmer;
  dimmer.response = args.response == "gamma22" ? Response::gamma22 : Response::linear;
  SteadyClock clock;
  auto device = make_modbus_emulator(*map, clock, dimmer);
  if (Status applied = apply_register_settings(*device, *map, settings); !applied) return report(err, applied.error());
  for (const int input : args.press)
    if (const ModbusException e = device->set_discrete_input(static_cast<std::uint16_t>(input), true);
        e != ModbusException::none)
      return report(err, Error{ErrorKind::invalid_input, "failed to apply --press " + std::to_string(input) + ": " +
                                                             device->name() + " has no such discrete input (" +
                                                             to_string(e) + ")"});

  LogFile log;
  if (Status opened = log.open(args.log); !opened) return report(err, opened.error());

  ModbusSimOptions options;
  if (!args.tcp.empty()) options.tcp = args.tcp;
  if (!args.rtu.empty()) options.rtu = SerialLine{args.rtu, args.baud, args.parity[0], args.stop_bits};
  options.unit = static_cast<std::uint8_t>(args.unit);
  options.log = log.file();
  options.log_name = log.name();
  options.log_interval = std::chrono::milliseconds{args.log_interval_ms};
  if (args.duration_s > 0)
    options.duration = std::chrono::duration_cast<ClockTime>(std::chrono::duration<double>(args.duration_s));
  options.status = args.quiet ? nullptr : &err;

  const Status served = run_modbus_sim(*device, clock, options, stop);
  const Status closed = log.close();
  if (!served) return report(err, served.error());
  if (!closed) return report(err, closed.error());
  return kExitOk;
}

}  // namespace ae::sim::cli
