// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/catalogue.h"

#include <algorithm>

#include "common/config/config.h"
#include "common/config/config_dir.h"
#include "common/config/devices/device_configs.h"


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
  auto dir = config::find_devices_dir();
  if (dir) return *dir;
  // Nothing found: name the system folder, so loading from it says which file is missing.
  return std::filesystem::path{config::kSystemConfigDir} / "devices";
}

Result<Catalogue> load_catalogue(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "catalogue.toml";
  auto doc = config::read_file(file);
  if (!doc) return doc.error().context("failed to load the device catalogue");
  auto entries = config::parse_catalogue(*doc);
  if (!entries) return entries.error().context("failed to load the device catalogue");
  return Catalogue{std::move(*entries), file};
}

}  // namespace ae::controller
