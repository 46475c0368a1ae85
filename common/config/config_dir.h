// SPDX-License-Identifier: GPL-2.0-or-later
// Where every executable finds its config folder (the one holding devices/catalogue.toml, the
// Modbus maps and the DMX fixtures). One order, first match wins:
//   1. the folder given on the command line (--config-dir; an error if it is not a folder);
//   2. $EDUTAINER_CONFIG_DIR (an error if set but not a folder);
//   3. /etc/edutainer (an installed system), when it holds devices/;
//   4. the configs/ folder of the source tree the binary was built from (a build tree).
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::config {

/// The environment variable of step 2.
inline constexpr std::string_view kConfigDirEnv = "EDUTAINER_CONFIG_DIR";
/// The system folder of step 3.
inline constexpr std::string_view kSystemConfigDir = "/etc/edutainer";

/// Inputs of the search, so tests need neither the environment nor /etc.
struct ConfigDirSearch {
  std::optional<std::filesystem::path> flag;        ///< step 1
  std::optional<std::filesystem::path> env;         ///< step 2 (the variable's value when set and non-empty)
  std::filesystem::path system{kSystemConfigDir};   ///< step 3
  std::filesystem::path source_tree;                ///< step 4 (empty: none)
};

/// The search with the real environment, /etc/edutainer and the compiled-in source tree.
[[nodiscard]] ConfigDirSearch default_search(std::optional<std::filesystem::path> flag = std::nullopt);

/// The config folder; an error (not_found or invalid_input) lists what was tried.
[[nodiscard]] Result<std::filesystem::path> find_config_dir(const ConfigDirSearch& search);
/// find_config_dir(default_search(flag)).
[[nodiscard]] Result<std::filesystem::path> find_config_dir(std::optional<std::filesystem::path> flag = std::nullopt);

/// The device data folder: `devices_flag` (an executable's --devices-dir / --maps-dir, naming the
/// devices folder itself) when given, else <find_config_dir()>/devices.
[[nodiscard]] Result<std::filesystem::path> find_devices_dir(std::optional<std::filesystem::path> devices_flag = std::nullopt);
[[nodiscard]] Result<std::filesystem::path> find_devices_dir(std::optional<std::filesystem::path> devices_flag,
                                                             const ConfigDirSearch& search);

}  // namespace ae::config
