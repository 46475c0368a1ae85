// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/registry.h"

#include <array>

#include "common/config/devices/device_configs.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"

namespace ae::controller {

namespace {

Result<HidDriverSpec> hid_spec(const DeviceAddress& a, const DriverContext& ctx, std::string_view driver) {
  HidDriverSpec spec;
  spec.name = display_name(a);
  spec.target.serial = a.serial;
  if (a.usb_id) {
    spec.target.ids = {*a.usb_id};
  } else {
    spec.target.ids = ctx.catalogue.ids_for(driver);
    if (spec.target.ids.empty())
      return fail("failed to set up " + spec.name + ": " + ctx.catalogue.source.string() + " lists no device for driver " +
                  std::string(driver));
  }
  if (const auto* e = ctx.catalogue.first_of(driver)) spec.target.usage_page = e->usage_page;
  return spec;
}

template <auto Make>
Result<std::unique_ptr<Driver>> hid_with_options(const DeviceAddress& a, const DriverContext& ctx) {
  auto spec = hid_spec(a, ctx, driver_for(a));
  if (!spec) return spec.error();
  return Make(ctx.links, std::move(*spec), ctx.options);
}

template <auto Make>
Result<std::unique_ptr<Driver>> hid_plain(const DeviceAddress& a, const DriverContext& ctx) {
  auto spec = hid_spec(a, ctx, driver_for(a));
  if (!spec) return spec.error();
  return Make(ctx.links, std::move(*spec));
}

Result<std::unique_ptr<Driver>> lamp_hid(const DeviceAddress& a, const DriverContext& ctx) {
  auto spec = hid_spec(a, ctx, "edutainer_lamp");
  if (!spec) return spec.error();
  if (!spec->target.usage_page) spec->target.usage_page = fw::edutainer_lamp::kUsagePage;
  return make_lamp_hid_driver(ctx.links, std::move(*spec));
}

Result<std::unique_ptr<Driver>> udmx(const DeviceAddress& a, const DriverContext& ctx) {
  UsbTarget target;
  target.ids = ctx.catalogue.ids_for("udmx");
  target.serial = a.serial;
  if (target.ids.empty())
    return fail("failed to set up " + display_name(a) + ": " + ctx.catalogue.source.string() + " lists no udmx");
  return make_udmx_driver(ctx.links, display_name(a), std::move(target), a.channel);
}

Result<std::unique_ptr<Driver>> modbus_map(const DeviceAddress& a, const DriverContext& ctx) {
  const auto path = ctx.devices_dir / (a.map + ".toml");
  const std::string what = "failed to set up " + display_name(a);
  auto doc = config::read_file(path);
  if (!doc) return doc.error().context(what + ": unknown map \"" + a.map + "\"");
  auto map = config::parse_modbus_map(*doc);
  if (!map) return map.error().context(what);
  ModbusEndpoint endpoint = a.modbus;
  return make_modbus_map_driver(ctx.links, display_name(a), endpoint, std::move(*map), ctx.options);
}

Result<std::unique_ptr<Driver>> lamp_modbus(const DeviceAddress& a, const DriverContext& ctx) {
  return make_lamp_modbus_driver(ctx.links, display_name(a), a.modbus);
}

Result<std::unique_ptr<Driver>> sim(const DeviceAddress& a, const DriverContext& /*ctx*/) {
  return make_sim_driver(display_name(a));
}

constexpr std::array kRegistry{
    RegistryEntry{"blink1", "ThingM blink(1) (feature reports, device fades)", &hid_with_options<make_blink1_driver>},
    RegistryEntry{"blinkstick", "Agile Innovative BlinkStick (feature reports)", &hid_with_options<make_blinkstick_driver>},
    RegistryEntry{"luxafor", "Luxafor Flag/Orb/Mute (output report)", &hid_plain<make_luxafor_driver>},
    RegistryEntry{"kuando", "Kuando Busylight (output report, keep-alive)", &hid_with_options<make_kuando_driver>},
    RegistryEntry{"embrava", "Embrava Blynclight (output report, RBG)", &hid_plain<make_embrava_driver>},
    RegistryEntry{"delcom", "Delcom USB visual indicator (feature reports)", &hid_plain<make_delcom_driver>},
    RegistryEntry{"edutainer_lamp", "Edutainer lamp over USB HID", &lamp_hid},
    RegistryEntry{"udmx", "Anyma uDMX (control transfers)", &udmx},
    RegistryEntry{"modbus_map", "Modbus dimmer described by a register map", &modbus_map},
    RegistryEntry{"edutainer_lamp_modbus", "Edutainer lamp over Modbus", &lamp_modbus},
    RegistryEntry{"sim", "virtual light kept in memory", &sim},
};

}  // namespace

std::span<const RegistryEntry> default_registry() { return kRegistry; }

std::string_view driver_for(const DeviceAddress& a) {
  switch (a.kind) {
    case DeviceAddress::Kind::hid_family: return driver_of_family(a.family);
    case DeviceAddress::Kind::hid_lamp: return "edutainer_lamp";
    case DeviceAddress::Kind::udmx: return "udmx";
    case DeviceAddress::Kind::modbus_tcp:
    case DeviceAddress::Kind::modbus_rtu: return a.map == kLampMapName ? "edutainer_lamp_modbus" : "modbus_map";
    case DeviceAddress::Kind::sim: return "sim";
  }
  return "";
}

Result<std::unique_ptr<Driver>> make_driver(std::span<const RegistryEntry> registry, const DeviceAddress& address,
                                            const DriverContext& context) {
  const std::string_view driver = driver_for(address);
  for (const auto& entry : registry)
    if (entry.driver == driver) return entry.make(address, context);
  return fail("failed to set up " + display_name(address) + ": no driver \"" + std::string(driver) + "\" registered");
}

}  // namespace ae::controller
