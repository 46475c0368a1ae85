// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/address.h"

#include <array>
#include <charconv>
#include <map>

#include "firmware_iface/devices/config/catalogue.h"

namespace ae::controller {

namespace {

using Options = ModbusAddressParts::Options;

// Every form but the first (FAMILY[:SERIAL], whose names are the catalogue's).
constexpr std::array<std::string_view, 6> kOtherForms{"hid:VID:PID[:SERIAL]",
                                                      "udmx[:SERIAL]/CHANNEL",
                                                      "modbus-tcp://HOST:PORT/UNIT?map=NAME",
                                                      "modbus-rtu:///dev/ttyX?baud=19200&parity=N&unit=1&map=NAME",
                                                      "ola:UNIVERSE/CHANNEL[?port=RPC_PORT]",
                                                      "sim:NAME"};
constexpr std::uint16_t kOlaDefaultPort = 9010;

std::string expected_forms() { return "expected one of " + address_forms(); }

template <typename Int>
std::optional<Int> parse_int(std::string_view s, int base = 10) {
  if (s.empty()) return std::nullopt;
  Int v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

bool valid_serial(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (c <= ' ' || c > '~' || c == ':' || c == '/' || c == '?' || c == '&') return false;
  return true;
}

bool valid_name(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
          c == '.'))
      return false;
  return true;
}

std::optional<std::uint16_t> parse_hex16(std::string_view s) {
  if (s.starts_with("0x") || s.starts_with("0X")) s.remove_prefix(2);
  if (s.empty() || s.size() > 4) return std::nullopt;
  return parse_int<std::uint16_t>(s, 16);
}

// "a=1&b=2" -> map; duplicate or empty keys are errors.
std::optional<std::string> take_option(Options& opts, std::string_view key) {
  auto it = opts.find(key);
  if (it == opts.end()) return std::nullopt;
  std::string v = it->second;
  opts.erase(it);
  return v;
}

Result<Options> parse_query(std::string_view q) {
  Options out;
  while (!q.empty()) {
    const auto amp = q.find('&');
    const std::string_view item = q.substr(0, amp);
    q = amp == std::string_view::npos ? std::string_view{} : q.substr(amp + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) return fail("option \"" + std::string(item) + "\" is not KEY=VALUE");
    const std::string key(item.substr(0, eq));
    if (!out.emplace(key, std::string(item.substr(eq + 1))).second) return fail("option " + key + " given twice");
  }
  return out;
}

// The transport keys of a Modbus address (timeout; RTU: unit, baud, parity, data, stop) are read
// into `e` and removed from `opts`; the keys of what sits on the unit (map=, discrete=...) stay.
Status take_transport_options(Options& opts, ModbusEndpoint& e) {
  auto take = [&](const char* key) { return take_option(opts, key); };
  if (const auto t = take("timeout")) {
    const auto ms = parse_int<int>(*t);
    if (!ms || *ms < 10 || *ms > 10000) return fail("timeout=" + *t + " must be 10-10000 (milliseconds)");
    e.response_timeout = std::chrono::milliseconds(*ms);
  }
  if (e.kind != ModbusEndpoint::Kind::rtu) return ok();
  if (const auto u = take("unit")) {
    const auto unit = parse_int<int>(*u);
    if (!unit || *unit < 1 || *unit > 247) return fail("unit=" + *u + " must be 1-247");
    e.unit = *unit;
  }
  if (const auto b = take("baud")) {
    const auto baud = parse_int<int>(*b);
    if (!baud || *baud < 300 || *baud > 4000000) return fail("baud=" + *b + " is not a baud rate");
    e.baud = *baud;
  }
  if (const auto p = take("parity")) {
    if (*p != "N" && *p != "E" && *p != "O") return fail("parity=" + *p + " must be N, E or O");
    e.parity = (*p)[0];
  }
  if (const auto d = take("data")) {
    const auto bits = parse_int<int>(*d);
    if (!bits || *bits < 5 || *bits > 8) return fail("data=" + *d + " must be 5-8");
    e.data_bits = *bits;
  }
  if (const auto st = take("stop")) {
    const auto bits = parse_int<int>(*st);
    if (!bits || *bits < 1 || *bits > 2) return fail("stop=" + *st + " must be 1 or 2");
    e.stop_bits = *bits;
  }
  return ok();
}

Result<ModbusAddressParts> split_modbus_tcp(std::string_view rest) {
  // HOST:PORT/UNIT?opts, HOST may be [v6]
  const auto qpos = rest.find('?');
  const std::string_view query = qpos == std::string_view::npos ? std::string_view{} : rest.substr(qpos + 1);
  std::string_view hostport = rest.substr(0, qpos);
  const auto slash = hostport.find('/');
  if (slash == std::string_view::npos) return fail("missing /UNIT (modbus-tcp://HOST:PORT/UNIT?...)");
  const std::string_view unit_text = hostport.substr(slash + 1);
  hostport = hostport.substr(0, slash);
  std::string_view host;
  std::string_view port_text;
  if (hostport.starts_with('[')) {
    const auto close = hostport.find(']');
    if (close == std::string_view::npos) return fail("unclosed [ in host");
    host = hostport.substr(1, close - 1);
    const std::string_view after = hostport.substr(close + 1);
    if (!after.starts_with(':')) return fail("missing :PORT after the host");
    port_text = after.substr(1);
  } else {
    const auto colon = hostport.rfind(':');
    if (colon == std::string_view::npos) return fail("missing :PORT after the host (Modbus TCP uses 502)");
    host = hostport.substr(0, colon);
    port_text = hostport.substr(colon + 1);
  }
  if (host.empty()) return fail("missing host");
  const auto port = parse_int<int>(port_text);
  if (!port || *port < 1 || *port > 65535) return fail("port \"" + std::string(port_text) + "\" must be 1-65535");
  const auto unit = parse_int<int>(unit_text);
  if (!unit || *unit < 0 || *unit > 255) return fail("unit \"" + std::string(unit_text) + "\" must be 0-255");
  ModbusAddressParts parts;
  parts.endpoint.kind = ModbusEndpoint::Kind::tcp;
  parts.endpoint.host = std::string(host);
  parts.endpoint.port = std::uint16_t(*port);
  parts.endpoint.unit = *unit;
  auto opts = parse_query(query);
  if (!opts) return opts.error();
  parts.options = std::move(*opts);
  return parts;
}

Result<ModbusAddressParts> split_modbus_rtu(std::string_view rest) {
  // /dev/ttyX?opts (the URL has an empty authority: modbus-rtu:///dev/ttyX)
  const auto qpos = rest.find('?');
  const std::string_view device = rest.substr(0, qpos);
  const std::string_view query = qpos == std::string_view::npos ? std::string_view{} : rest.substr(qpos + 1);
  if (!device.starts_with('/') || device.size() < 2)
    return fail("the serial port must be an absolute path (modbus-rtu:///dev/ttyUSB0?...)");
  ModbusAddressParts parts;
  parts.endpoint.kind = ModbusEndpoint::Kind::rtu;
  parts.endpoint.device = std::string(device);
  parts.endpoint.parity = 'N';
  auto opts = parse_query(query);
  if (!opts) return opts.error();
  parts.options = std::move(*opts);
  return parts;
}

Result<DeviceAddress> parse_modbus_light(std::string_view text, DeviceAddress a) {
  auto parts = parse_modbus_parts(text);
  if (!parts) return parts.error();
  a.kind = parts->endpoint.kind == ModbusEndpoint::Kind::tcp ? DeviceAddress::Kind::modbus_tcp
                                                             : DeviceAddress::Kind::modbus_rtu;
  a.family = "modbus";
  a.modbus = parts->endpoint;
  const auto map = take_option(parts->options, "map");
  if (!map) return fail("bad option: missing ?map=NAME (the register map in configs/devices/NAME.toml)");
  if (!valid_name(*map))
    return fail("bad option: map name \"" + *map + "\" may hold only letters, digits, '-', '_' and '.'");
  a.map = *map;
  if (!parts->options.empty()) return fail("bad option: unknown option " + parts->options.begin()->first);
  return a;
}

// ola:UNIVERSE/CHANNEL[?port=RPC_PORT]
Result<DeviceAddress> parse_ola(std::string_view rest, DeviceAddress a) {
  const auto qpos = rest.find('?');
  const std::string_view query = qpos == std::string_view::npos ? std::string_view{} : rest.substr(qpos + 1);
  const std::string_view head = rest.substr(0, qpos);
  const auto slash = head.find('/');
  if (slash == std::string_view::npos) return fail("missing /CHANNEL (ola:UNIVERSE/CHANNEL[?port=RPC_PORT])");
  const std::string_view universe_text = head.substr(0, slash);
  const std::string_view channel_text = head.substr(slash + 1);
  const auto universe = parse_int<std::uint32_t>(universe_text);
  if (!universe) return fail("universe \"" + std::string(universe_text) + "\" must be an OLA universe id 0-4294967295");
  const auto channel = parse_int<int>(channel_text);
  if (!channel || *channel < 1 || *channel > 510)
    return fail("channel \"" + std::string(channel_text) + "\" must be 1-510 (R, G, B take CHANNEL..CHANNEL+2)");
  a.kind = DeviceAddress::Kind::ola;
  a.family = "ola";
  a.universe = *universe;
  a.channel = *channel;
  auto opts = parse_query(query);
  if (!opts) return opts.error();
  if (const auto p = take_option(*opts, "port")) {
    const auto port = parse_int<int>(*p);
    if (!port || *port < 1 || *port > 65535) return fail("port=" + *p + " must be 1-65535 (olad's --rpc-port)");
    a.ola_port = static_cast<std::uint16_t>(*port);
  }
  if (!opts->empty()) return fail("unknown option " + opts->begin()->first + " (ola: takes only port=)");
  return a;
}

Result<DeviceAddress> parse_inner(std::string_view text) {
  DeviceAddress a;
  a.text = std::string(text);
  if (text.starts_with("modbus")) return parse_modbus_light(text, std::move(a));
  if (text.starts_with("ola:")) return parse_ola(text.substr(4), std::move(a));
  if (text.starts_with("sim:")) {
    const std::string_view name = text.substr(4);
    if (!valid_name(name)) return fail("sim:NAME needs a name of letters, digits, '-', '_' and '.'");
    a.kind = DeviceAddress::Kind::sim;
    a.family = "sim";
    a.sim_name = std::string(name);
    return a;
  }
  if (text.starts_with("hid:")) {
    std::string_view rest = text.substr(4);
    const auto c1 = rest.find(':');
    if (c1 == std::string_view::npos) return fail("expected hid:VID:PID[:SERIAL] with VID and PID in hex");
    const auto vid = parse_hex16(rest.substr(0, c1));
    rest = rest.substr(c1 + 1);
    const auto c2 = rest.find(':');
    const auto pid = parse_hex16(rest.substr(0, c2));
    if (!vid || !pid) return fail("VID and PID must be 1-4 hex digits (hid:1209:0001)");
    a.kind = DeviceAddress::Kind::hid_lamp;
    a.family = "edutainer_lamp";
    a.usb_id = UsbId{*vid, *pid};
    if (c2 != std::string_view::npos) {
      const std::string_view serial = rest.substr(c2 + 1);
      if (!valid_serial(serial)) return fail("bad serial \"" + std::string(serial) + "\"");
      a.serial = std::string(serial);
    }
    return a;
  }
  if (text.starts_with("udmx")) {
    std::string_view rest = text.substr(4);
    const auto slash = rest.find('/');
    if (slash == std::string_view::npos) return fail("missing /CHANNEL (udmx[:SERIAL]/CHANNEL)");
    const std::string_view head = rest.substr(0, slash);
    const std::string_view chan = rest.substr(slash + 1);
    if (!head.empty()) {
      if (!head.starts_with(':')) return fail("expected udmx[:SERIAL]/CHANNEL");
      if (!valid_serial(head.substr(1))) return fail("bad serial \"" + std::string(head.substr(1)) + "\"");
      a.serial = std::string(head.substr(1));
    }
    const auto channel = parse_int<int>(chan);
    if (!channel || *channel < 1 || *channel > 510)
      return fail("channel \"" + std::string(chan) + "\" must be 1-510 (R, G, B take CHANNEL..CHANNEL+2)");
    a.kind = DeviceAddress::Kind::udmx;
    a.family = "udmx";
    a.channel = *channel;
    return a;
  }
  const auto colon = text.find(':');
  const std::string_view family = text.substr(0, colon);
  if (!fw::valid_family_name(family))
    return fail("unknown device kind \"" + std::string(family) + "\" (" + expected_forms() + ")");
  a.kind = DeviceAddress::Kind::hid_family;
  a.family = std::string(family);
  if (colon != std::string_view::npos) {
    const std::string_view serial = text.substr(colon + 1);
    if (!valid_serial(serial)) return fail("bad serial \"" + std::string(serial) + "\" (" + a.family + "[:SERIAL])");
    a.serial = std::string(serial);
  }
  return a;
}

}  // namespace

Result<ModbusAddressParts> parse_modbus_parts(std::string_view text) {
  Result<ModbusAddressParts> parts = text.starts_with("modbus-tcp://") ? split_modbus_tcp(text.substr(13))
                                     : text.starts_with("modbus-rtu://")
                                         ? split_modbus_rtu(text.substr(13))
                                         : fail("modbus addresses start with modbus-tcp:// or modbus-rtu://");
  if (!parts) return parts;
  AE_TRY(take_transport_options(parts->options, parts->endpoint), "bad option");
  return parts;
}

std::string address_forms(std::span<const std::string> families) {
  std::string out = "FAMILY[:SERIAL]";
  for (std::size_t i = 0; i < families.size(); ++i) out += (i ? ", " : " (") + families[i];
  if (!families.empty()) out += ")";
  for (const auto form : kOtherForms) out += ", " + std::string(form);
  return out;
}

Result<DeviceAddress> parse_address(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\n')) text.remove_suffix(1);
  const std::string what = "failed to parse device address \"" + std::string(text) + "\"";
  if (text.empty()) return fail(ErrorKind::invalid_input, what + ": empty (" + expected_forms() + ")");
  auto parsed = parse_inner(text);
  // Every failure here is the user's text: exit 2, whatever the inner step said.
  if (!parsed) return Error{ErrorKind::invalid_input, parsed.error().message()}.context(what);
  return parsed;
}

std::string display_name(const DeviceAddress& a) {
  switch (a.kind) {
    case DeviceAddress::Kind::hid_family: return a.serial ? a.family + " " + *a.serial : a.family;
    case DeviceAddress::Kind::hid_lamp:
      return "hid " + to_string(a.usb_id.value_or(UsbId{})) + (a.serial ? " " + *a.serial : "");
    case DeviceAddress::Kind::udmx:
      return "udmx" + (a.serial ? " " + *a.serial : std::string{}) + "/" + std::to_string(a.channel);
    case DeviceAddress::Kind::modbus_tcp: {
      const bool v6 = a.modbus.host.find(':') != std::string::npos;
      return "modbus-tcp://" + (v6 ? "[" + a.modbus.host + "]" : a.modbus.host) + ":" + std::to_string(a.modbus.port) +
             "/" + std::to_string(a.modbus.unit);
    }
    case DeviceAddress::Kind::modbus_rtu:
      return "modbus-rtu://" + a.modbus.device + "/" + std::to_string(a.modbus.unit);
    case DeviceAddress::Kind::sim: return "sim:" + a.sim_name;
    case DeviceAddress::Kind::ola:
      return "ola:" + std::to_string(a.universe) + "/" + std::to_string(a.channel) +
             (a.ola_port == kOlaDefaultPort ? "" : "?port=" + std::to_string(a.ola_port));
  }
  return a.text;
}

}  // namespace ae::controller
