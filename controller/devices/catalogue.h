// SPDX-License-Identifier: GPL-2.0-or-later
// The device catalogue loaded from configs/devices/catalogue.toml (parsed by the one config
// reader, common/config/devices, so the file has one schema and one error form), with the
// look-ups the drivers, `edutainerctl devices` and the udev generator need.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/link/usb_id.h"
#include "firmware_iface/devices/config/catalogue.h"

namespace ae::controller {

struct Catalogue {
  std::vector<fw::CatalogueEntry> entries;
  std::filesystem::path source;

  /// The USB ids a driver claims ("kuando" has six), in file order, without duplicates.
  [[nodiscard]] std::vector<UsbId> ids_for(std::string_view driver) const;
  /// Every id in the catalogue (the enumeration filter).
  [[nodiscard]] std::vector<UsbId> all_ids() const;
  /// The entry claiming an enumerated device, or nullptr.
  [[nodiscard]] const fw::CatalogueEntry* match(const fw::UsbIdentity& id) const { return fw::match(entries, id); }
  /// The first entry of a driver (its usage page and name), or nullptr.
  [[nodiscard]] const fw::CatalogueEntry* first_of(std::string_view driver) const;

  /// The families a HID address may name (FAMILY[:SERIAL]), in file order without duplicates:
  /// the one list `edutainerctl` help, `devices` and the unknown-family error show.
  [[nodiscard]] std::vector<std::string> families() const;
  /// families() for messages: "blink1, blinkstick, ..." ("none" for an empty catalogue).
  [[nodiscard]] std::string family_list() const;
  /// The USB ids of a family's entries, in file order, without duplicates.
  [[nodiscard]] std::vector<UsbId> ids_of_family(std::string_view family) const;
  /// The first entry of a family (its driver and usage page), or nullptr.
  [[nodiscard]] const fw::CatalogueEntry* first_of_family(std::string_view family) const;
};

/// The folder of device configs, found as every executable finds it (common/config/config_dir.h:
/// $EDUTAINER_CONFIG_DIR/devices, else /etc/edutainer/devices, else the source tree's
/// configs/devices); /etc/edutainer/devices when none exists, so loading names what is missing.
[[nodiscard]] std::filesystem::path default_devices_dir();

/// Read and parse `dir`/catalogue.toml. Errors name the file (and line, from the parser); a
/// family that an address would read as another form (`udmx...`, `modbus...`) is refused.
[[nodiscard]] Result<Catalogue> load_catalogue(const std::filesystem::path& dir);


}  // namespace ae::controller
