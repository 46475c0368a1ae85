// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/state_json.h"

namespace ae::daemon {

const char* role_name(show::Role role) { return role == show::Role::internal ? "internal" : "external"; }

namespace {

nlohmann::json device_json(const DeviceState& d) {
  return {{"address", d.address},
          {"role", role_name(d.role)},
          {"health", controller::to_string(d.health.state)},
          {"last_error", d.health.last_error},
          {"writes", d.stats.written},
          {"errors", d.stats.errors}};
}

nlohmann::json station_json(const show::StationView& v, double lux_hours, const std::vector<DeviceState>& devices) {
  nlohmann::json j = {{"name", v.name},
                      {"program", v.program},
                      {"step", v.step},
                      {"steps", v.steps},
                      {"light", v.light},
                      {"rgb", v.rgb},
                      {"reveals", v.reveals},
                      {"source", show::to_string(v.source)},
                      {"open", v.open},
                      {"hold_left_s", nullptr},
                      {"lux_hours_per_year", lux_hours},
                      {"devices", nlohmann::json::array()}};
  if (v.hold_left_s) j["hold_left_s"] = *v.hold_left_s;
  for (const auto& d : devices) j["devices"].push_back(device_json(d));
  return j;
}

}  // namespace

nlohmann::json state_json(const DaemonState& state) {
  nlohmann::json j = {
      {"show", state.show_file},
      {"uptime_s", state.uptime_s},
      {"blackout", state.blackout},
      {"reload", {{"ok", state.reload.ok}, {"message", state.reload.message}, {"at_s", state.reload.at_s}}},
      {"frames",
       {{"hz", state.frames.hz},
        {"count", state.frames.count},
        {"missed", state.frames.missed},
        {"late_max_ms", state.frames.late_max_ms}}},
      {"stations", nlohmann::json::array()}};
  for (std::size_t i = 0; i < state.stations.size(); ++i) {
    const double lux = i < state.lux_hours_per_year.size() ? state.lux_hours_per_year[i] : 0.0;
    static const std::vector<DeviceState> kNone;
    const auto& devices = i < state.devices.size() ? state.devices[i] : kNone;
    j["stations"].push_back(station_json(state.stations[i], lux, devices));
  }
  return j;
}

}  // namespace ae::daemon
