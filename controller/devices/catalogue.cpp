// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/catalogue.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#ifndef AE_SOURCE_DEVICES_DIR
#define AE_SOURCE_DEVICES_DIR ""
#endif

namespace ae::controller {

std::vector<UsbId> Catalogue::ids_for(std::string_view driver) const {
  std::vector<UsbId> out;
  for (const auto& e : entries) {
    const UsbId id{e.vendor_id, e.product_id};
    if (e.driver == driver && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  return out;
}

std::vector<UsbId> Catalogue::all_ids() const {
  std::vector<UsbId> out;
  for (const auto& e : entries) {
    const UsbId id{e.vendor_id, e.product_id};
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  return out;
}

const fw::CatalogueEntry* Catalogue::first_of(std::string_view driver) const {
  for (const auto& e : entries)
    if (e.driver == driver) return &e;
  return nullptr;
}

std::filesystem::path default_devices_dir() {
  if (const char* env = std::getenv("EDUTAINER_DEVICES_DIR"); env != nullptr && *env != '\0') return env;
  const std::filesystem::path source{AE_SOURCE_DEVICES_DIR};
  std::error_code ec;
  if (!source.empty() && std::filesystem::exists(source / "catalogue.toml", ec)) return source;
  return "/etc/edutainer/devices";
}

Result<std::string> read_text_file(const std::filesystem::path& path) {
  std::ifstream in{path, std::ios::binary};
  if (!in) return fail("failed to read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail("failed to read " + path.string() + ": read error");
  return text.str();
}

Result<Catalogue> load_catalogue(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "catalogue.toml";
  auto text = read_text_file(file);
  if (!text) return text.error().context("failed to load the device catalogue");
  auto entries = fw::parse_catalogue(*text, file.string());
  if (!entries) return entries.error().context("failed to load the device catalogue");
  return Catalogue{std::move(*entries), file};
}

}  // namespace ae::controller
