// SPDX-License-Identifier: GPL-2.0-or-later
// The body of GET /api/v1/state (contract §2), built from plain values so it is tested without a
// running daemon: the engine's station views, each light's health and counters, the last reload.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controller/devices/writer.h"
#include "daemon/show/engine.h"

namespace ae::daemon {

struct DeviceState {
  std::string address;
  show::Role role = show::Role::external;
  controller::Health health;
  controller::WriterStats stats;
};

struct ReloadState {
  bool ok = true;
  std::string message;  // why the last reload failed (file:line), "" when it worked
  double at_s = 0.0;    // seconds since the daemon started (0: never reloaded)
};

/// The frame loop's timing: how many frames ran, how many slots were skipped because the loop
/// woke more than a period late, and the latest wake-up over the recent frames.
struct FrameState {
  int hz = 0;
  std::uint64_t count = 0;
  std::uint64_t missed = 0;
  double late_max_ms = 0.0;  // over the last Service::kLatenessSamples frames
};

struct DaemonState {
  std::string show_file;
  double uptime_s = 0.0;
  bool blackout = false;
  ReloadState reload;
  FrameState frames;
  std::vector<show::StationView> stations;
  std::vector<double> lux_hours_per_year;         // per station
  std::vector<std::vector<DeviceState>> devices;  // per station, lights in config order
};

[[nodiscard]] const char* role_name(show::Role role);
[[nodiscard]] nlohmann::json state_json(const DaemonState& state);

}  // namespace ae::daemon
