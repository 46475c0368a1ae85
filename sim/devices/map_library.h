// SPDX-License-Identifier: GPL-2.0-or-later
// Where edutainer-sim finds Modbus register maps (configs/devices/NAME.toml) and how it loads
// them (the firmware_iface parser).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "firmware_iface/modbus_map.h"

namespace ae::sim {

/// The maps folder, first match wins:
///  1. `explicit_dir` (--maps-dir) when given;
///  2. $AE_CONFIG_DIR/devices, or $AE_CONFIG_DIR itself when it has no devices/ folder;
///  3. next to the executable: <exe>/../configs/devices, <exe>/../../configs/devices,
///     <exe>/../share/edutainer/configs/devices (a build tree's bin/ or an install);
///  4. the source tree the binary was built from (compiled in).
/// @param[in] explicit_dir  --maps-dir value, or empty
[[nodiscard]] Result<std::filesystem::path> resolve_maps_dir(const std::optional<std::filesystem::path>& explicit_dir);

/// Load map `name` (NAME.toml in `dir`, or a path to a .toml file).
[[nodiscard]] Result<fw::modbus::ModbusMap> load_map(const std::filesystem::path& dir, const std::string& name);

struct MapEntry {
  std::string id;    ///< file stem, what --map takes
  std::string name;  ///< product name from the file
  std::string error; ///< non-empty when the file is not a valid Modbus map
};

/// Every *.toml in `dir` that parses as a Modbus map (others are skipped), sorted by id.
[[nodiscard]] Result<std::vector<MapEntry>> list_maps(const std::filesystem::path& dir);

}  // namespace ae::sim
