// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/map_library.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ae::sim {
namespace fs = std::filesystem;

namespace {

Result<std::string> read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("failed to open " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// True when a line starts with `key =` before any [table] header.
bool has_top_level_key(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line[first] == '[') return false;
    if (line.compare(first, key.size(), key) == 0) {
      const auto rest = line.find_first_not_of(" \t", first + key.size());
      if (rest != std::string::npos && line[rest] == '=') return true;
    }
  }
  return false;
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

}  // namespace

Result<fs::path> resolve_maps_dir(const std::optional<fs::path>& explicit_dir) {
  if (explicit_dir) {
    if (!is_dir(*explicit_dir)) return fail("failed to find maps folder " + explicit_dir->string() + ": not a directory");
    return *explicit_dir;
  }
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("AE_CONFIG_DIR"); env != nullptr && *env != '\0') {
    const fs::path base{env};
    if (is_dir(base / "devices")) return base / "devices";
    if (is_dir(base)) return base;
    tried.push_back(base);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    for (const fs::path& p : {bin / ".." / "configs" / "devices", bin / ".." / ".." / "configs" / "devices",
                              bin / ".." / "share" / "edutainer" / "configs" / "devices"}) {
      if (is_dir(p)) return fs::weakly_canonical(p);
      tried.push_back(p);
    }
  }
#ifdef AE_SOURCE_CONFIG_DIR
  if (is_dir(AE_SOURCE_CONFIG_DIR)) return fs::path{AE_SOURCE_CONFIG_DIR};
  tried.emplace_back(AE_SOURCE_CONFIG_DIR);
#endif
  std::string list;
  for (const auto& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  return fail("failed to find the modbus maps folder (tried " + list + "); pass --maps-dir or set AE_CONFIG_DIR");
}

Result<fw::modbus::ModbusMap> load_map(const fs::path& dir, const std::string& name) {
  fs::path path = name;
  if (path.extension() != ".toml") path = dir / (name + ".toml");
  auto text = read_text(path);
  if (!text) {
    std::string known;
    if (auto maps = list_maps(dir); maps)
      for (const auto& m : *maps)
        if (m.error.empty()) known += (known.empty() ? "" : ", ") + m.id;
    return text.error().context("failed to load map \"" + name + "\"" + (known.empty() ? "" : " (known: " + known + ")"));
  }
  auto map = fw::modbus::parse_modbus_map(*text, path.string());
  if (!map) return map.error().context("failed to load map \"" + name + "\"");
  return map;
}

Result<std::vector<MapEntry>> list_maps(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it{dir, ec};
  if (ec) return fail("failed to list " + dir.string() + ": " + ec.message());
  std::vector<MapEntry> out;
  for (const auto& e : it) {
    if (e.path().extension() != ".toml") continue;
    auto text = read_text(e.path());
    if (!text) continue;
    // The folder also holds the device catalogue and DMX fixture profiles: only files with the
    // top-level keys every register map has (driver and scale) count as maps.
    if (!has_top_level_key(*text, "driver") || !has_top_level_key(*text, "scale")) continue;
    auto map = fw::modbus::parse_modbus_map(*text, e.path().string());
    out.push_back({e.path().stem().string(), map ? map->name : "", map ? "" : map.error().message()});
  }
  std::sort(out.begin(), out.end(), [](const MapEntry& a, const MapEntry& b) { return a.id < b.id; });
  return out;
}

}  // namespace ae::sim
