// SPDX-License-Identifier: GPL-2.0-or-later
// The device data files of configs/devices/ (house rule R5) read through the one config reader:
// the USB catalogue, Modbus register maps and DMX fixture profiles. The values they produce are
// firmware_iface's (std only, no parsing there); the controller, the simulator and optics all
// read the files through these functions. Errors read "failed to load WHAT SOURCE:
// SOURCE:LINE:COL: KEY: what" (ErrorKind::invalid_input).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/config/config.h"
#include "firmware_iface/core/result.h"
#include "firmware_iface/devices/config/catalogue.h"
#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/modbus_map.h"

namespace ae::config {

/// One Modbus map file: name, driver, optional address_base (0/1), unit, scale, write ("fc06" or
/// "fc16"), channels = { r = .., g = .., b = .., w = .. }, optional fade, latch, constants,
/// signature, serial and emission (parse_led_emission). Unknown keys, duplicate addresses and
/// out-of-range values are errors.
[[nodiscard]] Result<fw::modbus::ModbusMap> parse_modbus_map(const Document& doc);
[[nodiscard]] Result<fw::modbus::ModbusMap> parse_modbus_map(std::string_view toml_text, const std::string& source);

/// An `[emission]` table: what a lamp's LEDs emit. `source` (where the numbers come from; "typical,
/// not measured" where so), optional `gamma` (0.1–10, default 1: power = (level/65535)^gamma), and
/// either red/green/blue/white = { peak_nm (360–830), fwhm_nm (1–150), power (optional, > 0) }
/// or `spectrum = "FILE.csv"` (columns nm,red,green,blue[,white]; relative to the file being read).
[[nodiscard]] Result<fw::LedEmission> parse_led_emission(Table t);

/// `[[device]]` tables: driver, name, vendor_id, product_id, transport ("hid_feature",
/// "hid_output", "usb_control"), optional usage_page, product, manufacturer, test_id and family
/// (the name a HID address uses, a lowercase identifier; default: the driver). Duplicate (VID,
/// PID, usage page, product, manufacturer) keys, a family served by two drivers and a family on a
/// usb_control device are errors. `[emission.FAMILY]` tables (parse_led_emission) give a family's
/// LEDs to each of its entries; one for a family no [[device]] has is an error.
[[nodiscard]] Result<std::vector<fw::CatalogueEntry>> parse_catalogue(const Document& doc);
[[nodiscard]] Result<std::vector<fw::CatalogueEntry>> parse_catalogue(std::string_view toml_text,
                                                                      const std::string& source);

/// `[[fixture]]` tables: name, footprint, resolution (8/16), channels = { r = 0, ..., dimmer = n },
/// optional fixed = [ { offset = n, value = v } ].
[[nodiscard]] Result<std::vector<fw::dmx::FixtureProfile>> parse_fixture_profiles(const Document& doc);
[[nodiscard]] Result<std::vector<fw::dmx::FixtureProfile>> parse_fixture_profiles(std::string_view toml_text,
                                                                                 const std::string& source);

/// What a device data file is, from its parsed top level (never from a line-by-line sniff):
/// `[[device]]` = catalogue, `[[fixture]]` = DMX fixtures, top-level `driver` = Modbus map.
enum class DeviceFileKind { catalogue, dmx_fixtures, modbus_map, unknown };
[[nodiscard]] DeviceFileKind kind_of(const Document& doc);

}  // namespace ae::config
