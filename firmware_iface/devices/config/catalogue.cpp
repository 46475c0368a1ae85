// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/config/catalogue.h"

#include <algorithm>
#include <tuple>

#include "firmware_iface/devices/config/toml_subset.h"

namespace ae::fw {
namespace {

int specificity(const CatalogueEntry& e) {
  return (e.product ? 2 : 0) + (e.manufacturer ? 2 : 0) + (e.usage_page ? 1 : 0);
}

bool claims(const CatalogueEntry& e, const UsbIdentity& id) {
  if (e.vendor_id != id.vendor_id || e.product_id != id.product_id) return false;
  if (e.usage_page && id.usage_page && *e.usage_page != *id.usage_page) return false;
  if (e.product && id.product.compare(0, e.product->size(), *e.product) != 0) return false;
  if (e.manufacturer && id.manufacturer != *e.manufacturer) return false;
  return true;
}

}  // namespace

std::string_view to_string(UsbTransport t) {
  switch (t) {
    case UsbTransport::hid_feature: return "hid_feature";
    case UsbTransport::hid_output: return "hid_output";
    default: return "usb_control";
  }
}

Result<std::vector<CatalogueEntry>> parse_catalogue(std::string_view toml_text, const std::string& source_name) {
  const std::string what = "failed to load device catalogue " + source_name;
  auto doc = toml::parse(toml_text, source_name);
  if (!doc) return doc.error().context(what);
  toml::Reader root{*doc, source_name, 1};
  auto devices = root.tables("device");
  if (!devices) return devices.error().context(what);
  if (auto st = root.finish(); !st) return st.error().context(what);
  if (devices->empty()) return fail(what + ": no [[device]] tables");
  std::vector<CatalogueEntry> out;
  for (toml::Reader& t : *devices) {
    CatalogueEntry e;
    e.line = t.line();
    auto driver = t.string("driver");
    if (!driver) return driver.error().context(what);
    e.driver = *driver;
    auto name = t.string("name");
    if (!name) return name.error().context(what);
    e.name = *name;
    auto vid = t.integer("vendor_id", 0, 0xFFFF);
    if (!vid) return vid.error().context(what);
    e.vendor_id = static_cast<std::uint16_t>(*vid);
    auto pid = t.integer("product_id", 0, 0xFFFF);
    if (!pid) return pid.error().context(what);
    e.product_id = static_cast<std::uint16_t>(*pid);
    auto transport = t.string("transport");
    if (!transport) return transport.error().context(what);
    if (*transport == "hid_feature") {
      e.transport = UsbTransport::hid_feature;
    } else if (*transport == "hid_output") {
      e.transport = UsbTransport::hid_output;
    } else if (*transport == "usb_control") {
      e.transport = UsbTransport::usb_control;
    } else {
      return t.error_at(t.line(), "transport \"" + *transport + "\" must be hid_feature, hid_output or usb_control")
          .context(what);
    }
    auto page = t.optional_integer("usage_page", 0, 0xFFFF);
    if (!page) return page.error().context(what);
    if (page->has_value()) e.usage_page = static_cast<std::uint16_t>(**page);
    if (e.usage_page && e.transport == UsbTransport::usb_control)
      return t.error_at(t.line(), "usage_page given for a usb_control device").context(what);
    auto product = t.optional_string("product");
    if (!product) return product.error().context(what);
    e.product = *product;
    auto manufacturer = t.optional_string("manufacturer");
    if (!manufacturer) return manufacturer.error().context(what);
    e.manufacturer = *manufacturer;
    auto test_id = t.boolean("test_id", false);
    if (!test_id) return test_id.error().context(what);
    e.test_id = *test_id;
    if (auto st = t.finish(); !st) return st.error().context(what);
    const auto key = [](const CatalogueEntry& c) {
      return std::tie(c.vendor_id, c.product_id, c.usage_page, c.product, c.manufacturer);
    };
    for (const CatalogueEntry& o : out)
      if (key(o) == key(e))
        return t.error_at(e.line, "device \"" + e.name + "\" has the same match as \"" + o.name + "\" (line " +
                                      std::to_string(o.line) + ")")
            .context(what);
    out.push_back(std::move(e));
  }
  return out;
}

const CatalogueEntry* match(const std::vector<CatalogueEntry>& catalogue, const UsbIdentity& id) {
  const CatalogueEntry* best = nullptr;
  for (const CatalogueEntry& e : catalogue)
    if (claims(e, id) && (best == nullptr || specificity(e) > specificity(*best))) best = &e;
  return best;
}

}  // namespace ae::fw
