// SPDX-License-Identifier: GPL-2.0-or-later
// The driver registry: one explicit array (no static self-registration), so a test can build
// a registry with one driver. An address picks its entry by driver name.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string_view>

#include "controller/devices/address.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/drivers.h"

namespace ae::controller {

struct DriverContext {
  LinkProvider& links;
  const Catalogue& catalogue;
  std::filesystem::path devices_dir;  // where modbus maps (NAME.toml) live
  DriverOptions options{};
};

struct RegistryEntry {
  std::string_view driver;  // "blink1", "modbus_map", ...
  std::string_view summary;
  Result<std::unique_ptr<Driver>> (*make)(const DeviceAddress& address, const DriverContext& context);
};

/// Every driver we ship.
[[nodiscard]] std::span<const RegistryEntry> default_registry();

/// Which registry entry an address needs: a HID family's driver from the catalogue ("blynclight"
/// -> "embrava"), hid:... -> "edutainer_lamp", modbus with map=edutainer-lamp ->
/// "edutainer_lamp_modbus", other maps -> "modbus_map". A family the catalogue does not list is
/// ErrorKind::not_found, naming the catalogue and its families.
[[nodiscard]] Result<std::string> driver_for(const DeviceAddress& address, const Catalogue& catalogue);

/// Build the driver for an address (nothing is opened).
[[nodiscard]] Result<std::unique_ptr<Driver>> make_driver(std::span<const RegistryEntry> registry,
                                                          const DeviceAddress& address, const DriverContext& context);

/// The map name that selects the Edutainer lamp's own register set.
inline constexpr std::string_view kLampMapName = "edutainer-lamp";

}  // namespace ae::controller
