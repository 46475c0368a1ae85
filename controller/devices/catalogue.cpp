// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/catalogue.h"

#include <algorithm>

#include "common/config/config.h"
#include "common/config/config_dir.h"
#include "common/config/devices/device_configs.h"
#include "controller/devices/address.h"

namespace ae::controller {

namespace {

// The USB ids of the entries `keep` accepts, in file order, without duplicates.
template <typename Keep>
std::vector<UsbId> ids_where(const std::vector<fw::CatalogueEntry>& entries, Keep keep) {
  std::vector<UsbId> out;
  for (const auto& e : entries) {
    const UsbId id{e.vendor_id, e.product_id};
    if (keep(e) && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  return out;
}

}  // namespace

std::vector<UsbId> Catalogue::ids_for(std::string_view driver) const {
  return ids_where(entries, [&](const fw::CatalogueEntry& e) { return e.driver == driver; });
}

std::vector<UsbId> Catalogue::all_ids() const {
  return ids_where(entries, [](const fw::CatalogueEntry& /*e*/) { return true; });
}

const fw::CatalogueEntry* Catalogue::first_of(std::string_view driver) const {
  for (const auto& e : entries)
    if (e.driver == driver) return &e;
  return nullptr;
}

std::vector<std::string> Catalogue::families() const {
  std::vector<std::string> out;
  for (const auto& e : entries)
    if (!e.family.empty() && std::find(out.begin(), out.end(), e.family) == out.end()) out.push_back(e.family);
  return out;
}

std::string Catalogue::family_list() const {
  std::string out;
  for (const auto& f : families()) out += (out.empty() ? "" : ", ") + f;
  return out.empty() ? "none" : out;
}

std::vector<UsbId> Catalogue::ids_of_family(std::string_view family) const {
  return ids_where(entries, [&](const fw::CatalogueEntry& e) { return e.family == family; });
}

const fw::CatalogueEntry* Catalogue::first_of_family(std::string_view family) const {
  if (family.empty()) return nullptr;
  for (const auto& e : entries)
    if (e.family == family) return &e;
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
  // Each family must read back as itself: "udmx2" or "modbus_x" would parse as another form.
  for (const auto& e : *entries) {
    if (e.family.empty()) continue;
    auto address = parse_address(e.family);
    if (!address || address->kind != DeviceAddress::Kind::hid_family || address->family != e.family)
      return fail(ErrorKind::invalid_input, file.string() + ":" + std::to_string(e.line) + ": family \"" + e.family +
                                                "\" cannot be an address: it reads as another address form")
          .context("failed to load the device catalogue");
  }
  return Catalogue{std::move(*entries), file};
}

}  // namespace ae::controller
