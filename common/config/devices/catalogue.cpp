// SPDX-License-Identifier: GPL-2.0-or-later
// configs/devices/catalogue.toml -> fw::CatalogueEntry (matching is fw::match).
#include <algorithm>
#include <tuple>

#include "common/config/devices/device_configs.h"

namespace ae::config {
namespace {

Result<fw::CatalogueEntry> parse_entry(Table& t) {
  fw::CatalogueEntry e;
  e.line = t.line();
  auto driver = t.string("driver");
  if (!driver) return driver.error();
  e.driver = *driver;
  auto name = t.string("name");
  if (!name) return name.error();
  e.name = *name;
  auto vid = t.integer("vendor_id", 0, 0xFFFF);
  if (!vid) return vid.error();
  e.vendor_id = static_cast<std::uint16_t>(*vid);
  auto pid = t.integer("product_id", 0, 0xFFFF);
  if (!pid) return pid.error();
  e.product_id = static_cast<std::uint16_t>(*pid);
  auto transport = t.string("transport");
  if (!transport) return transport.error();
  if (*transport == "hid_feature") {
    e.transport = fw::UsbTransport::hid_feature;
  } else if (*transport == "hid_output") {
    e.transport = fw::UsbTransport::hid_output;
  } else if (*transport == "usb_control") {
    e.transport = fw::UsbTransport::usb_control;
  } else {
    return t.error_at("transport",
                      "transport \"" + *transport + "\" must be hid_feature, hid_output or usb_control");
  }
  auto page = t.optional_integer("usage_page", 0, 0xFFFF);
  if (!page) return page.error();
  if (page->has_value()) e.usage_page = static_cast<std::uint16_t>(**page);
  if (e.usage_page && e.transport == fw::UsbTransport::usb_control)
    return t.error_at("usage_page", "usage_page given for a usb_control device");
  auto product = t.optional_string("product");
  if (!product) return product.error();
  e.product = *product;
  auto manufacturer = t.optional_string("manufacturer");
  if (!manufacturer) return manufacturer.error();
  e.manufacturer = *manufacturer;
  auto test_id = t.boolean("test_id", false);
  if (!test_id) return test_id.error();
  e.test_id = *test_id;
  auto family = t.optional_string("family");
  if (!family) return family.error();
  if (family->has_value()) {
    if (e.transport == fw::UsbTransport::usb_control)
      return t.error_at("family", "family given for a usb_control device (only HID lights are addressed by family)");
    if (!fw::valid_family_name(**family))
      return t.error_at("family", "family \"" + **family + "\" must be a lowercase identifier ([a-z][a-z0-9_]*)");
    e.family = **family;
  } else if (e.transport != fw::UsbTransport::usb_control) {
    e.family = e.driver;
  }
  if (auto st = t.finish(); !st) return st.error();
  return e;
}

}  // namespace

Result<std::vector<fw::CatalogueEntry>> parse_catalogue(const Document& doc) {
  const std::string what = "failed to load device catalogue " + doc.source;
  Table root = Table::root(doc);
  auto devices = root.tables("device");
  if (!devices) return devices.error().context(what);
  auto emissions = root.optional_table("emission");
  if (!emissions) return emissions.error().context(what);
  if (auto st = root.finish(); !st) return st.error().context(what);
  if (devices->empty()) return root.error_here("no [[device]] tables").context(what);
  std::vector<fw::CatalogueEntry> out;
  const auto key = [](const fw::CatalogueEntry& c) {
    return std::tie(c.vendor_id, c.product_id, c.usage_page, c.product, c.manufacturer);
  };
  for (Table& t : *devices) {
    auto e = parse_entry(t);
    if (!e) return e.error().context(what);
    for (const fw::CatalogueEntry& o : out) {
      // One family, one driver: an address names the family, the driver serves it.
      if (!e->family.empty() && o.family == e->family && o.driver != e->driver)
        return t
            .error_at("family", "family \"" + e->family + "\" is served by driver \"" + o.driver + "\" (line " +
                                    std::to_string(o.line) + "), not \"" + e->driver + "\"")
            .context(what);
      if (key(o) == key(*e))
        return t.error_here("device \"" + e->name + "\" has the same match as \"" + o.name + "\" (line " +
                            std::to_string(o.line) + ")")
            .context(what);
    }
    out.push_back(std::move(*e));
  }
  if (emissions->has_value()) {
    Table& table = **emissions;
    for (const std::string& family : table.keys()) {
      const bool known = std::any_of(out.begin(), out.end(), [&](const auto& e) { return e.family == family; });
      if (!known) return table.error_at(family, "no [[device]] has family \"" + family + "\"").context(what);
      auto section = table.table(family);
      if (!section) return section.error().context(what);
      auto emission = parse_led_emission(std::move(section).value());
      if (!emission) return emission.error().context(what);
      for (fw::CatalogueEntry& e : out)
        if (e.family == family) e.emission = *emission;
    }
  }
  return out;
}

Result<std::vector<fw::CatalogueEntry>> parse_catalogue(std::string_view toml_text, const std::string& source) {
  auto doc = parse(toml_text, source);
  if (!doc) return doc.error().context("failed to load device catalogue " + source);
  return parse_catalogue(*doc);
}

DeviceFileKind kind_of(const Document& doc) {
  if (doc.table->contains("device")) return DeviceFileKind::catalogue;
  if (doc.table->contains("fixture")) return DeviceFileKind::dmx_fixtures;
  if (doc.table->contains("driver")) return DeviceFileKind::modbus_map;
  return DeviceFileKind::unknown;
}

}  // namespace ae::config
