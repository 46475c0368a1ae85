// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/registry.h"

#include <array>

#include "common/config/devices/device_configs.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"

namespace ae::controller {

namespace {

// What to open: a family address takes its family's ids and usage page from the catalogue;
// hid:VID:PID takes its own id and the usage page of `driver`'s first entry.
Result<HidDriverSpec> hid_spec(const DeviceAddress& a, const DriverContext& ctx, std::string_view driver) {
  HidDriverSpec spec;
  spec.name = display_name(a);
  spec.target.serial = a.serial;
  const fw::CatalogueEntry* first = nullptr;
  if (a.usb_id) {
    spec.target.ids = {*a.usb_id};
    first = ctx.catalogue.first_of(driver);
  } else {
    spec.target.ids = ctx.catalogue.ids_of_family(a.family);
    first = ctx.catalogue.first_of_family(a.family);
    if (spec.target.ids.empty())
      return fail(ErrorKind::not_found, "failed to set up " + spec.name + ": " + ctx.catalogue.source.string() +
                                            " lists no device of family " + a.family);
  }
  if (first != nullptr) spec.target.usage_page = first->usage_page;
  return spec;
}

template <auto Make>
Result<std::unique_ptr<Driver>> hid_with_options(const DeviceAddress& a, const DriverContext& ctx) {
  auto spec = hid_spec(a, ctx, {});
  if (!spec) return spec.error();
  return Make(ctx.links, std::move(*spec), ctx.options);
}

template <auto Make>
Result<std::unique_ptr<Driver>> hid_plain(const DeviceAddress& a, const DriverContext& ctx) {
  auto spec = hid_spec(a, ctx, {});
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

Result<std::unique_ptr<Driver>> ola(const DeviceAddress& a, const DriverContext& ctx) {
  return make_ola_driver(ctx.links, display_name(a), OlaTarget{a.ola_port, a.universe}, a.channel);
}

Result<std::unique_ptr<Driver>> sim(const DeviceAddress& a, const DriverContext& /*ctx*/) {
  return make_sim_driver(display_name(a));
}

constexpr std::array kRegistry{
    RegistryEntry{"blink1", "ThingM blink(1) (feature reports, device fades)", &hid_with_options<make_blink1_driver>},
    RegistryEntry{"blinkstick", "Agile Innovative BlinkStick (feature reports)",
                  &hid_with_options<make_blinkstick_driver>},
    RegistryEntry{"luxafor", "Luxafor Flag/Orb/Mute (output report)", &hid_plain<make_luxafor_driver>},
    RegistryEntry{"kuando", "Kuando Busylight (output report, keep-alive)", &hid_with_options<make_kuando_driver>},
    RegistryEntry{"embrava", "Embrava Blynclight (output report, RBG)", &hid_plain<make_embrava_driver>},
    RegistryEntry{"delcom", "Delcom USB visual indicator (feature reports)", &hid_plain<make_delcom_driver>},
    RegistryEntry{"edutainer_lamp", "Edutainer lamp over USB HID", &lamp_hid},
    RegistryEntry{"udmx", "Anyma uDMX (control transfers)", &udmx},
    RegistryEntry{"modbus_map", "Modbus dimmer described by a register map", &modbus_map},
    RegistryEntry{"edutainer_lamp_modbus", "Edutainer lamp over Modbus", &lamp_modbus},
    RegistryEntry{"ola", "DMX universe of the local olad (Open Lighting Architecture)", &ola},
    RegistryEntry{"sim", "virtual light kept in memory", &sim},
};

}  // namespace

std::span<const RegistryEntry> default_registry() { return kRegistry; }

Result<std::string> driver_for(const DeviceAddress& a, const Catalogue& catalogue) {
  switch (a.kind) {
    case DeviceAddress::Kind::hid_family: {
      if (const auto* e = catalogue.first_of_family(a.family)) return e->driver;
      const std::string source = catalogue.source.empty() ? "the catalogue" : catalogue.source.string();
      return fail(ErrorKind::not_found, "failed to set up " + display_name(a) + ": unknown device family \"" +
                                            a.family + "\" (" + source + " lists " + catalogue.family_list() + ")");
    }
    case DeviceAddress::Kind::hid_lamp: return std::string("edutainer_lamp");
    case DeviceAddress::Kind::udmx: return std::string("udmx");
    case DeviceAddress::Kind::modbus_tcp:
    case DeviceAddress::Kind::modbus_rtu:
      return std::string(a.map == kLampMapName ? "edutainer_lamp_modbus" : "modbus_map");
    case DeviceAddress::Kind::sim: return std::string("sim");
    case DeviceAddress::Kind::ola: return std::string("ola");
  }
  return std::string();
}

Result<std::unique_ptr<Driver>> make_driver(std::span<const RegistryEntry> registry, const DeviceAddress& address,
                                            const DriverContext& context) {
  auto driver = driver_for(address, context.catalogue);
  if (!driver) return driver.error();
  for (const auto& entry : registry)
    if (entry.driver == *driver) return entry.make(address, context);
  return fail("failed to set up " + display_name(address) + ": no driver \"" + *driver + "\" registered");
}

}  // namespace ae::controller
