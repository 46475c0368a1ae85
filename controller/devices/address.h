// SPDX-License-Identifier: GPL-2.0-or-later
// Device addresses as users write them (CLI, show files):
//   FAMILY[:SERIAL] (a HID family of the catalogue: blink1, blynclight, ...)
//   hid:VID:PID[:SERIAL] (an Edutainer lamp)  udmx[:SERIAL]/CHANNEL
//   modbus-tcp://HOST:PORT/UNIT?map=NAME
//   modbus-rtu:///dev/ttyX?baud=19200&parity=N&unit=1&map=NAME   (also data=8&stop=1)
//   ola:UNIVERSE/CHANNEL[?port=RPC_PORT]   (a DMX universe of the local olad)
//   sim:NAME
// Devices are matched by serial, never by a /dev path (which changes on replug). Parsing is pure:
// any well-formed FAMILY is accepted here; the registry resolves it against the catalogue.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"
#include "firmware_iface/link/modbus_endpoint.h"
#include "firmware_iface/link/usb_id.h"

namespace ae::controller {

struct DeviceAddress {
  enum class Kind { hid_family, hid_lamp, udmx, modbus_tcp, modbus_rtu, sim, ola };
  Kind kind = Kind::hid_family;
  std::string family;  // hid_family: the name as written ("blynclight"); else "edutainer_lamp", "udmx", "modbus", "sim"
  std::optional<std::string> serial;  // hid_family, hid_lamp, udmx
  std::optional<UsbId> usb_id;        // hid_lamp
  int channel = 0;                    // udmx, ola: first DMX channel 1..510 (R, G, B follow)
  std::uint32_t universe = 0;         // ola: the OLA universe id
  std::uint16_t ola_port = 9010;      // ola: olad's RPC port (olad --rpc-port)
  ModbusEndpoint modbus;              // modbus_tcp / modbus_rtu (unit included)
  std::string map;                    // modbus: register map name (configs/devices/NAME.toml)
  std::string sim_name;               // sim
  std::string text;                   // the address as given, trimmed
};

/// Every accepted address form, for help texts and errors (the one list both use):
/// "FAMILY[:SERIAL], hid:VID:PID[:SERIAL], udmx[:SERIAL]/CHANNEL, ...". With the catalogue's
/// families (Catalogue::families()) the first form lists them: "FAMILY[:SERIAL] (blink1, ...)".
[[nodiscard]] std::string address_forms(std::span<const std::string> families = {});

/// Parse an address. Errors (ErrorKind::invalid_input) say what is wrong and show the expected form, e.g.
/// "failed to parse device address "udmx:1234": missing /CHANNEL (udmx[:SERIAL]/CHANNEL)".
[[nodiscard]] Result<DeviceAddress> parse_address(std::string_view text);

/// The Modbus part that lights and buttons (button.h) share: "modbus-tcp://HOST:PORT/UNIT?..." or
/// "modbus-rtu:///dev/ttyX?...". The transport keys (timeout; RTU: unit, baud, parity, data,
/// stop) are read into `endpoint`; every other key is left in `options` for the caller, which
/// refuses the ones it does not know. Errors are plain (the caller adds the address as context).
struct ModbusAddressParts {
  using Options = std::map<std::string, std::string, std::less<>>;
  ModbusEndpoint endpoint;
  Options options;
};
[[nodiscard]] Result<ModbusAddressParts> parse_modbus_parts(std::string_view text);

/// The name used in messages: "blink1 2000ab12", "blink1" (first found), "hid 1209:0001 AE0001",
/// "udmx 0042/1", "modbus-tcp://127.0.0.1:1502/1", "modbus-rtu:///dev/ttyUSB0/1", "sim:desk",
/// "ola:1/4" ("ola:1/4?port=9011" off the default RPC port).
[[nodiscard]] std::string display_name(const DeviceAddress& address);

}  // namespace ae::controller
