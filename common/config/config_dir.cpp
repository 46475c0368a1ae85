// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/config/config_dir.h"

#include <fmt/format.h>

#include <cstdlib>
#include <string>
#include <system_error>

#ifndef AE_SOURCE_CONFIG_DIR
#define AE_SOURCE_CONFIG_DIR ""
#endif

namespace ae::config {
namespace fs = std::filesystem;

namespace {

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_directory(p, ec);
}

}  // namespace

ConfigDirSearch default_search(std::optional<fs::path> flag) {
  ConfigDirSearch s;
  s.flag = std::move(flag);
  if (const char* env = std::getenv(std::string{kConfigDirEnv}.c_str()); env != nullptr && *env != '\0') s.env = env;
  s.source_tree = AE_SOURCE_CONFIG_DIR;
  return s;
}

Result<fs::path> find_config_dir(const ConfigDirSearch& s) {
  if (s.flag) {
    if (!is_dir(*s.flag))
      return fail(ErrorKind::invalid_input, fmt::format("failed to use config folder {}: not a folder", s.flag->string()));
    return *s.flag;
  }
  if (s.env) {
    if (!is_dir(*s.env))
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to use config folder {} (from {}): not a folder", s.env->string(), kConfigDirEnv));
    return *s.env;
  }
  if (is_dir(s.system / "devices")) return s.system;
  if (is_dir(s.source_tree)) return s.source_tree;
  std::string tried = (s.system / "devices").string();
  if (!s.source_tree.empty()) tried += ", " + s.source_tree.string();
  return fail(ErrorKind::not_found, fmt::format("failed to find the config folder (tried {}): pass --config-dir or set {}",
                                                tried, kConfigDirEnv));
}

Result<fs::path> find_config_dir(std::optional<fs::path> flag) { return find_config_dir(default_search(std::move(flag))); }

Result<fs::path> find_devices_dir(std::optional<fs::path> devices_flag, const ConfigDirSearch& search) {
  if (devices_flag) {
    if (!is_dir(*devices_flag))
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to use devices folder {}: not a folder", devices_flag->string()));
    return *devices_flag;
  }
  auto dir = find_config_dir(search);
  if (!dir) return dir.error();
  const fs::path devices = *dir / "devices";
  if (!is_dir(devices))
    return fail(ErrorKind::not_found, fmt::format("failed to find the devices folder: {} is not a folder", devices.string()));
  return devices;
}

Result<fs::path> find_devices_dir(std::optional<fs::path> devices_flag) {
  return find_devices_dir(std::move(devices_flag), default_search());
}

}  // namespace ae::config
