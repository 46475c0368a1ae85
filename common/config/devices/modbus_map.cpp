// SPDX-License-Identifier: GPL-2.0-or-later
// Modbus register map files -> fw::modbus::ModbusMap (the consistency checks are fw::modbus::validate).
#include <algorithm>
#include <array>

#include "common/config/devices/device_configs.h"

namespace ae::config {
namespace {

using fw::modbus::Channel;
using fw::modbus::ModbusMap;

constexpr std::array<std::pair<std::string_view, Channel>, 4> kChannelNames{
    {{"r", Channel::r}, {"g", Channel::g}, {"b", Channel::b}, {"w", Channel::w}}};

// A register address as written (0- or 1-based), returned 0-based.
Result<std::uint16_t> address(Table& t, std::string_view key, std::int64_t base) {
  auto v = t.integer(key, base, 65535 + base);
  if (!v) return v.error();
  return static_cast<std::uint16_t>(*v - base);
}

Result<fw::modbus::FadeRegister> parse_fade(Table t, std::int64_t base) {
  fw::modbus::FadeRegister f;
  auto a = address(t, "register", base);
  if (!a) return a.error();
  f.address = *a;
  auto unit = t.integer("unit_ms", 1, 60000);
  if (!unit) return unit.error();
  f.unit_ms = static_cast<std::uint32_t>(*unit);
  auto mn = t.optional_integer("min", 0, 65535);
  if (!mn) return mn.error();
  auto mx = t.optional_integer("max", 0, 65535);
  if (!mx) return mx.error();
  f.min = static_cast<std::uint16_t>(mn->value_or(0));
  f.max = static_cast<std::uint16_t>(mx->value_or(65535));
  if (f.min > f.max) return t.error_at("min", "fade min is above fade max");
  AE_TRY(t.finish(), "in fade");
  return f;
}

Result<fw::modbus::LatchRegister> parse_latch(Table t, std::int64_t base) {
  fw::modbus::LatchRegister l;
  auto a = address(t, "register", base);
  if (!a) return a.error();
  l.address = *a;
  auto v = t.integer("value", 0, 65535);
  if (!v) return v.error();
  l.value = static_cast<std::uint16_t>(*v);
  auto arm = t.optional_integer("arm", 0, 65535);
  if (!arm) return arm.error();
  if (arm->has_value()) l.arm = static_cast<std::uint16_t>(**arm);
  auto in_frame = t.boolean("in_frame", false);
  if (!in_frame) return in_frame.error();
  l.in_frame = *in_frame;
  AE_TRY(t.finish(), "in latch");
  return l;
}

Result<fw::modbus::Signature> parse_signature(Table t, std::int64_t base) {
  fw::modbus::Signature s;
  auto a = address(t, "input_register", base);
  if (!a) return a.error();
  s.address = *a;
  auto text = t.string("text");
  if (!text) return text.error();
  s.text = *text;
  auto cpr = t.optional_integer("chars_per_register", 1, 2);
  if (!cpr) return cpr.error();
  s.chars_per_register = static_cast<std::uint8_t>(cpr->value_or(1));
  AE_TRY(t.finish(), "in signature");
  return s;
}

Result<fw::modbus::SerialDefaults> parse_serial(Table t) {
  fw::modbus::SerialDefaults s;
  auto baud = t.integer("baud", 1200, 1000000);
  if (!baud) return baud.error();
  s.baud = static_cast<std::uint32_t>(*baud);
  auto parity = t.string("parity");
  if (!parity) return parity.error();
  if (*parity != "N" && *parity != "E" && *parity != "O")
    return t.error_at("parity", "serial parity \"" + *parity + "\" must be \"N\", \"E\" or \"O\"");
  s.parity = (*parity)[0];
  auto stop = t.integer("stop_bits", 1, 2);
  if (!stop) return stop.error();
  s.stop_bits = static_cast<std::uint8_t>(*stop);
  AE_TRY(t.finish(), "in serial");
  return s;
}

template <typename T, typename Parse>
Status optional_section(Table& t, std::string_view key, std::optional<T>& out, Parse parse) {
  auto sub = t.optional_table(key);
  if (!sub) return sub.error();
  if (!sub->has_value()) return ok();
  auto value = parse(std::move(**sub));
  if (!value) return value.error();
  out = std::move(*value);
  return ok();
}

Result<ModbusMap> parse_root(Table& t) {
  ModbusMap m;
  auto name = t.string("name");
  if (!name) return name.error();
  m.name = *name;
  auto driver = t.string("driver");
  if (!driver) return driver.error();
  m.driver = *driver;
  auto base = t.optional_integer("address_base", 0, 1);
  if (!base) return base.error();
  const std::int64_t b = base->value_or(0);
  auto unit = t.optional_integer("unit", 0, 247);
  if (!unit) return unit.error();
  m.unit = static_cast<std::uint8_t>(unit->value_or(1));
  auto scale = t.integer("scale", 1, 65535);
  if (!scale) return scale.error();
  m.scale = static_cast<std::uint32_t>(*scale);
  auto write = t.optional_string("write");
  if (!write) return write.error();
  const std::string w = write->value_or("fc16");
  if (w == "fc16") {
    m.write = fw::modbus::WriteFunction::fc16;
  } else if (w == "fc06") {
    m.write = fw::modbus::WriteFunction::fc06;
  } else {
    return t.error_at("write", "write = \"" + w + "\" must be \"fc06\" or \"fc16\"");
  }

  auto channels = t.table("channels");
  if (!channels) return channels.error();
  for (const std::string& key : channels->keys()) {
    const auto it = std::find_if(kChannelNames.begin(), kChannelNames.end(), [&](const auto& p) { return p.first == key; });
    if (it == kChannelNames.end()) return channels->error_at(key, "unknown channel \"" + key + "\" (use r, g, b, w)");
    auto a = address(*channels, key, b);
    if (!a) return a.error();
    m.channels.push_back({it->second, *a});
  }

  AE_TRY(optional_section(t, "fade", m.fade, [&](Table s) { return parse_fade(std::move(s), b); }), "failed to read fade");
  AE_TRY(optional_section(t, "latch", m.latch, [&](Table s) { return parse_latch(std::move(s), b); }),
         "failed to read latch");
  auto constants = t.tables("constants");
  if (!constants) return constants.error();
  for (Table& c : *constants) {
    auto a = address(c, "register", b);
    if (!a) return a.error();
    auto v = c.integer("value", 0, 65535);
    if (!v) return v.error();
    AE_TRY(c.finish(), "in constants");
    m.constants.push_back({*a, static_cast<std::uint16_t>(*v)});
  }
  AE_TRY(optional_section(t, "signature", m.signature, [&](Table s) { return parse_signature(std::move(s), b); }),
         "failed to read signature");
  AE_TRY(optional_section(t, "serial", m.serial, [](Table s) { return parse_serial(std::move(s)); }),
         "failed to read serial");
  AE_TRY(optional_section(t, "emission", m.emission, [](Table s) { return parse_led_emission(std::move(s)); }),
         "failed to read emission");
  AE_TRY(t.finish(), "failed to read the map");
  return m;
}

}  // namespace

Result<ModbusMap> parse_modbus_map(const Document& doc) {
  const std::string what = "failed to load modbus map " + doc.source;
  Table root = Table::root(doc);
  auto map = parse_root(root);
  if (!map) return map.error().context(what);
  if (auto st = fw::modbus::validate(*map); !st)
    return fail(ErrorKind::invalid_input, st.error().message()).context(what);
  return map;
}

Result<ModbusMap> parse_modbus_map(std::string_view toml_text, const std::string& source) {
  auto doc = parse(toml_text, source);
  if (!doc) return doc.error().context("failed to load modbus map " + source);
  return parse_modbus_map(*doc);
}

}  // namespace ae::config
