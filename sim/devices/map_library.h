// SPDX-License-Identifier: GPL-2.0-or-later
// Where edutainer-sim finds Modbus register maps (configs/devices/NAME.toml) and how it loads
// them (common/config/devices, the one config reader).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "firmware_iface/modbus_map.h"

namespace ae::sim {

/// The maps folder: `explicit_dir` (--maps-dir) when given, else the devices folder every
/// executable finds the same way (common/config/config_dir.h: $EDUTAINER_CONFIG_DIR/devices,
/// /etc/edutainer/devices, the source tree's configs/devices).
/// @param[in] explicit_dir  --maps-dir value, or empty
[[nodiscard]] Result<std::filesystem::path> resolve_maps_dir(const std::optional<std::filesystem::path>& explicit_dir);

/// Load map `name` (NAME.toml in `dir`, or a path to a .toml file).
[[nodiscard]] Result<fw::modbus::ModbusMap> load_map(const std::filesystem::path& dir, const std::string& name);

struct MapEntry {
  std::string id;    ///< file stem, what --map takes
  std::string name;  ///< product name from the file
  std::string error; ///< non-empty when the file is not a valid Modbus map
};

/// Every *.toml in `dir` whose parsed top level makes it a Modbus map (a `driver` key; the
/// catalogue and DMX fixtures are skipped), sorted by id. A file that is not valid TOML is
/// listed with its error.
[[nodiscard]] Result<std::vector<MapEntry>> list_maps(const std::filesystem::path& dir);

}  // namespace ae::sim
