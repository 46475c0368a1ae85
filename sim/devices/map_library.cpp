// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/map_library.h"

#include <algorithm>

#include "common/config/config.h"
#include "common/config/config_dir.h"
#include "common/config/devices/device_configs.h"

namespace ae::sim {
namespace fs = std::filesystem;

Result<fs::path> resolve_maps_dir(const std::optional<fs::path>& explicit_dir) {
  auto dir = config::find_devices_dir(explicit_dir);
  if (!dir) return dir.error().context("failed to find the modbus maps folder (--maps-dir)");
  return dir;
}

Result<fw::modbus::ModbusMap> load_map(const fs::path& dir, const std::string& name) {
  fs::path path = name;
  if (path.extension() != ".toml") path = dir / (name + ".toml");
  auto doc = config::read_file(path);
  if (!doc) {
    std::string known;
    if (auto maps = list_maps(dir); maps)
      for (const auto& m : *maps)
        if (m.error.empty()) known += (known.empty() ? "" : ", ") + m.id;
    return doc.error().context("failed to load map \"" + name + "\"" + (known.empty() ? "" : " (known: " + known + ")"));
  }
  auto map = config::parse_modbus_map(*doc);
  if (!map) return map.error().context("failed to load map \"" + name + "\"");
  return map;
}

Result<std::vector<MapEntry>> list_maps(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it{dir, ec};
  if (ec) return fail(ErrorKind::not_found, "failed to list " + dir.string() + ": " + ec.message());
  std::vector<MapEntry> out;
  for (const auto& e : it) {
    if (e.path().extension() != ".toml") continue;
    const std::string id = e.path().stem().string();
    auto doc = config::read_file(e.path());
    if (!doc) {
      out.push_back({id, "", doc.error().message()});
      continue;
    }
    if (config::kind_of(*doc) != config::DeviceFileKind::modbus_map) continue;
    auto map = config::parse_modbus_map(*doc);
    out.push_back({id, map ? map->name : "", map ? "" : map.error().message()});
  }
  std::sort(out.begin(), out.end(), [](const MapEntry& a, const MapEntry& b) { return a.id < b.id; });
  return out;
}

}  // namespace ae::sim
