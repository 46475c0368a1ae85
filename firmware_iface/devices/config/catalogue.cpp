// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/config/catalogue.h"

#include <algorithm>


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

bool valid_family_name(std::string_view name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

std::string_view to_string(UsbTransport t) {
  switch (t) {
    case UsbTransport::hid_feature: return "hid_feature";
    case UsbTransport::hid_output: return "hid_output";
    default: return "usb_control";
  }
}

const CatalogueEntry* match(const std::vector<CatalogueEntry>& catalogue, const UsbIdentity& id) {
  const CatalogueEntry* best = nullptr;
  for (const CatalogueEntry& e : catalogue)
    if (claims(e, id) && (best == nullptr || specificity(e) > specificity(*best))) best = &e;
  return best;
}

}  // namespace ae::fw
