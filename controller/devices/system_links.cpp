// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/system_links.h"

#include "controller/transport/hidapi_link.h"
#include "controller/transport/libmodbus_link.h"
#include "controller/transport/ola_link.h"

namespace ae::controller {

Result<Opened<HidLink>> SystemLinks::open_hid(const HidTarget& target, const std::string& name) {
  std::optional<Error> first_error;
  for (const UsbId id : target.ids) {
    auto link = HidapiLink::open({id, target.serial, target.usage_page, std::nullopt}, name);
    if (link) return Opened<HidLink>{std::move(*link)};
    // Keep the most useful error: a device that is there but refuses beats "not connected".
    if (!first_error || first_error->kind() == ErrorKind::not_found) first_error = link.error();
  }
  if (!first_error)
    return fail(ErrorKind::not_found, "failed to open " + name + ": the catalogue lists no usb ids for it");
  return *first_error;
}

Result<Opened<UsbLink>> SystemLinks::open_usb(const UsbTarget& target, const std::string& name) {
  if (!usb_) {
    auto ctx = UsbContext::create();
    if (!ctx) return ctx.error().context("failed to open " + name);
    usb_ = std::move(*ctx);
  }
  std::optional<Error> first_error;
  for (const UsbId id : target.ids) {
    UsbOpenSpec spec;
    spec.id = id;
    spec.serial = target.serial;
    spec.claim_interface = target.claim_interface;
    auto link = LibusbLink::open(usb_, spec, name);
    if (link) return Opened<UsbLink>{std::move(*link)};
    if (!first_error) first_error = link.error();
  }
  if (!first_error)
    return fail(ErrorKind::not_found, "failed to open " + name + ": the catalogue lists no usb ids for it");
  return *first_error;
}

Result<Opened<ModbusLink>> SystemLinks::open_modbus(const ModbusEndpoint& endpoint, const std::string& name) {
  auto link = LibmodbusLink::create(endpoint, name);
  if (!link) return link.error();
  AE_TRY((*link)->connect(), "failed to open " + name);
  return Opened<ModbusLink>{std::move(*link)};
}

Result<Opened<DmxLink>> SystemLinks::open_ola(const OlaTarget& target, const std::string& name) {
  return OlaUniverses::process().open(target.rpc_port, target.universe, name);
}

}  // namespace ae::controller
