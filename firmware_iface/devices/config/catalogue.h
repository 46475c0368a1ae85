// SPDX-License-Identifier: GPL-2.0-or-later
// The USB device catalogue as data (configs/devices/catalogue.toml, house rule R5): which driver
// claims which VID:PID (+ usage page, product/manufacturer string). The controller's probe and
// the udev-rule generator read it (parsed by common/config/devices); nothing here opens a device
// or reads a file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "firmware_iface/devices/config/led_emission.h"

namespace ae::fw {

enum class UsbTransport : std::uint8_t {
  hid_feature,  ///< hidapi feature reports (blink1, blinkstick, delcom, edutainer lamp)
  hid_output,   ///< hidapi output reports (luxafor, kuando, embrava)
  usb_control,  ///< raw libusb control transfers (udmx)
};

struct CatalogueEntry {
  std::string driver;   ///< "blink1", "blinkstick", "luxafor", "kuando", "embrava", "delcom", "udmx", "edutainer_lamp"
  std::string family;   ///< the name a HID address uses (FAMILY[:SERIAL]): the `family` key, else the
                        ///< driver; empty for usb_control devices (addressed by their driver's own form)
  std::string name;     ///< human name for lists and messages
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  UsbTransport transport = UsbTransport::hid_feature;
  std::optional<std::uint16_t> usage_page;    ///< HID only
  std::optional<std::string> product;         ///< the USB product string must start with this
  std::optional<std::string> manufacturer;    ///< the USB manufacturer string must equal this
  bool test_id = false;                       ///< a development-only id (pid.codes test PID)
  int line = 0;                               ///< where the entry starts in its file
  /// The family's LEDs (the catalogue's [emission.FAMILY] table), when the catalogue gives them.
  std::optional<LedEmission> emission;
};

/// What enumeration tells about one device (or one HID interface).
struct UsbIdentity {
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::optional<std::uint16_t> usage_page;  ///< unknown for raw USB
  std::string product;
  std::string manufacturer;
};

/// The first entry that claims `id`, most specific first (entries with a product/manufacturer
/// string or usage page beat bare VID:PID entries); nullptr if none.
[[nodiscard]] const CatalogueEntry* match(const std::vector<CatalogueEntry>& catalogue, const UsbIdentity& id);

[[nodiscard]] std::string_view to_string(UsbTransport t);

/// A family name as the catalogue and addresses write it: a lowercase identifier
/// (`[a-z][a-z0-9_]*`, "blynclight", "edutainer_lamp").
[[nodiscard]] bool valid_family_name(std::string_view name);

}  // namespace ae::fw
