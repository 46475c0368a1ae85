// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/modbus_map.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "firmware_iface/devices/config/toml_subset.h"

namespace ae::fw::modbus {
namespace {

constexpr std::array<std::pair<char, Channel>, 4> kChannelNames{
    {{'r', Channel::r}, {'g', Channel::g}, {'b', Channel::b}, {'w', Channel::w}}};

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::r: return "r";
    case Channel::g: return "g";
    case Channel::b: return "b";
    default: return "w";
  }
}

std::uint16_t level_of(const Rgbw16& c, Channel ch) {
  switch (ch) {
    case Channel::r: return c.r;
    case Channel::g: return c.g;
    case Channel::b: return c.b;
    default: return c.w;
  }
}

// ---- parsing helpers ----

Result<std::uint16_t> address(toml::Reader& t, std::string_view key, std::int64_t base) {
  auto v = t.integer(key, base, 65535 + base);
  if (!v) return v.error();
  return static_cast<std::uint16_t>(*v - base);
}

Result<FadeRegister> parse_fade(toml::Reader t, std::int64_t base) {
  FadeRegister f;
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
  if (f.min > f.max) return t.error_at(t.line(), "fade min is above fade max");
  AE_TRY(t.finish(), "in fade");
  return f;
}

Result<LatchRegister> parse_latch(toml::Reader t, std::int64_t base) {
  LatchRegister l;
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

Result<Signature> parse_signature(toml::Reader t, std::int64_t base) {
  Signature s;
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

Result<SerialDefaults> parse_serial(toml::Reader t) {
  SerialDefaults s;
  auto baud = t.integer("baud", 1200, 1000000);
  if (!baud) return baud.error();
  s.baud = static_cast<std::uint32_t>(*baud);
  auto parity = t.string("parity");
  if (!parity) return parity.error();
  if (*parity != "N" && *parity != "E" && *parity != "O")
    return t.error_at(t.line(), "serial parity \"" + *parity + "\" must be \"N\", \"E\" or \"O\"");
  s.parity = (*parity)[0];
  auto stop = t.integer("stop_bits", 1, 2);
  if (!stop) return stop.error();
  s.stop_bits = static_cast<std::uint8_t>(*stop);
  AE_TRY(t.finish(), "in serial");
  return s;
}

Result<ModbusMap> parse_root(toml::Reader& t) {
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
    m.write = WriteFunction::fc16;
  } else if (w == "fc06") {
    m.write = WriteFunction::fc06;
  } else {
    return t.error_at(t.find("write")->line, "write = \"" + w + "\" must be \"fc06\" or \"fc16\"");
  }

  auto channels = t.table("channels");
  if (!channels) return channels.error();
  for (const toml::Entry& e : channels->entries()) {
    const auto it = std::find_if(kChannelNames.begin(), kChannelNames.end(),
                                 [&](const auto& p) { return e.key.size() == 1 && e.key[0] == p.first; });
    if (it == kChannelNames.end())
      return channels->error_at(e.value.line, "unknown channel \"" + e.key + "\" (use r, g, b, w)");
    auto a = address(*channels, e.key, b);
    if (!a) return a.error();
    m.channels.push_back({it->second, *a});
  }

  if (auto f = t.optional_table("fade"); !f) {
    return f.error();
  } else if (f->has_value()) {
    auto fade = parse_fade(std::move(**f), b);
    if (!fade) return fade.error();
    m.fade = *fade;
  }
  if (auto l = t.optional_table("latch"); !l) {
    return l.error();
  } else if (l->has_value()) {
    auto latch = parse_latch(std::move(**l), b);
    if (!latch) return latch.error();
    m.latch = *latch;
  }
  auto constants = t.tables("constants");
  if (!constants) return constants.error();
  for (toml::Reader& c : *constants) {
    auto a = address(c, "register", b);
    if (!a) return a.error();
    auto v = c.integer("value", 0, 65535);
    if (!v) return v.error();
    AE_TRY(c.finish(), "in constants");
    m.constants.push_back({*a, static_cast<std::uint16_t>(*v)});
  }
  if (auto s = t.optional_table("signature"); !s) {
    return s.error();
  } else if (s->has_value()) {
    auto sig = parse_signature(std::move(**s), b);
    if (!sig) return sig.error();
    m.signature = *sig;
  }
  if (auto s = t.optional_table("serial"); !s) {
    return s.error();
  } else if (s->has_value()) {
    auto serial = parse_serial(std::move(**s));
    if (!serial) return serial.error();
    m.serial = *serial;
  }
  if (auto st = t.finish(); !st) return st.error();
  return m;
}

// FC16 frames: runs of consecutive addresses.
std::vector<RegisterWrite> runs(std::vector<std::pair<std::uint16_t, std::uint16_t>> regs) {
  std::sort(regs.begin(), regs.end());
  std::vector<RegisterWrite> out;
  for (const auto& [a, v] : regs) {
    if (!out.empty() && out.back().address + out.back().values.size() == a) {
      out.back().values.push_back(v);
    } else {
      out.push_back({WriteFunction::fc16, a, {v}});
    }
  }
  return out;
}

}  // namespace

Status validate(const ModbusMap& m) {
  const std::string who = "modbus map \"" + m.name + "\"";
  if (m.channels.empty() || m.channels.size() > 4) return fail(who + ": needs 1 to 4 channels");
  if (m.scale < 1 || m.scale > 65535) return fail(who + ": scale must be 1..65535");
  if (m.unit > 247) return fail(who + ": unit must be 0..247");
  std::set<Channel> seen_channels;
  std::map<std::uint16_t, std::string> used;
  const auto claim = [&](std::uint16_t a, const std::string& what) -> Status {
    const auto [it, fresh] = used.emplace(a, what);
    if (!fresh) return fail(who + ": register " + std::to_string(a) + " is both " + it->second + " and " + what);
    return ok();
  };
  for (const ChannelRegister& c : m.channels) {
    if (!seen_channels.insert(c.channel).second)
      return fail(who + ": channel " + channel_name(c.channel) + " appears twice");
    AE_TRY(claim(c.address, std::string("channel ") + channel_name(c.channel)), "failed to validate");
  }
  if (m.fade) {
    if (m.fade->unit_ms < 1) return fail(who + ": fade unit_ms must be at least 1");
    if (m.fade->min > m.fade->max) return fail(who + ": fade min is above fade max");
    AE_TRY(claim(m.fade->address, "the fade register"), "failed to validate");
  }
  for (const ConstantRegister& c : m.constants) AE_TRY(claim(c.address, "a constant"), "failed to validate");
  if (m.latch) {
    AE_TRY(claim(m.latch->address, "the latch"), "failed to validate");
    if (m.latch->in_frame && m.write != WriteFunction::fc16) return fail(who + ": latch in_frame needs write = fc16");
  }
  if (m.signature) {
    const Signature& s = *m.signature;
    if (s.text.empty()) return fail(who + ": signature text is empty");
    if (s.chars_per_register != 1 && s.chars_per_register != 2) return fail(who + ": chars_per_register must be 1 or 2");
    if (s.register_count() > 125) return fail(who + ": signature longer than one read (125 registers)");
    if (s.address + s.register_count() > 65536) return fail(who + ": signature runs past register 65535");
    for (char ch : s.text)
      if (ch < 0x20 || ch > 0x7E) return fail(who + ": signature text must be printable ASCII");
  }
  return ok();
}

Result<ModbusMap> parse_modbus_map(std::string_view toml_text, const std::string& source_name) {
  const std::string what = "failed to load modbus map " + source_name;
  auto doc = toml::parse(toml_text, source_name);
  if (!doc) return doc.error().context(what);
  toml::Reader root{*doc, source_name, 1};
  auto map = parse_root(root);
  if (!map) return map.error().context(what);
  if (auto st = validate(*map); !st) return st.error().context(what);
  return map;
}

std::uint16_t fade_value(const FadeRegister& reg, std::chrono::milliseconds fade) {
  const std::int64_t ms = std::max<std::int64_t>(fade.count(), 0);
  const std::int64_t unit = std::max<std::uint32_t>(reg.unit_ms, 1);
  const std::int64_t v = (ms + unit / 2) / unit;
  return static_cast<std::uint16_t>(std::clamp<std::int64_t>(v, reg.min, reg.max));
}

std::vector<RegisterWrite> encode_colour(const ModbusMap& m, Rgbw16 colour, std::chrono::milliseconds fade) {
  std::vector<RegisterWrite> out;
  const auto single = [&](std::uint16_t a, std::uint16_t v) { out.push_back({m.write, a, {v}}); };
  if (m.latch && m.latch->arm) single(m.latch->address, *m.latch->arm);

  std::vector<std::pair<std::uint16_t, std::uint16_t>> body;
  if (m.fade) body.emplace_back(m.fade->address, fade_value(*m.fade, fade));
  for (const ConstantRegister& c : m.constants) body.emplace_back(c.address, c.value);
  std::vector<std::pair<std::uint16_t, std::uint16_t>> channels;
  for (const ChannelRegister& c : m.channels)
    channels.emplace_back(c.address, static_cast<std::uint16_t>(scale_level(level_of(colour, c.channel), m.scale)));
  std::sort(channels.begin(), channels.end());

  if (m.write == WriteFunction::fc06) {
    for (const auto& [a, v] : body) single(a, v);
    for (const auto& [a, v] : channels) single(a, v);
    if (m.latch) single(m.latch->address, m.latch->value);
    return out;
  }

  body.insert(body.end(), channels.begin(), channels.end());
  std::vector<RegisterWrite> frames = runs(std::move(body));
  // The frame holding the fade register goes first, so the device uses the new fade time.
  if (m.fade) {
    std::stable_partition(frames.begin(), frames.end(), [&](const RegisterWrite& w) {
      return m.fade->address >= w.address && m.fade->address < w.address + w.values.size();
    });
  }
  if (m.latch) {
    if (m.latch->in_frame && !frames.empty() &&
        frames.back().address + frames.back().values.size() == m.latch->address) {
      frames.back().values.push_back(m.latch->value);
    } else {
      frames.push_back({WriteFunction::fc16, m.latch->address, {m.latch->value}});
    }
  }
  out.insert(out.end(), frames.begin(), frames.end());
  return out;
}

std::pair<std::uint16_t, std::uint16_t> colour_read_range(const ModbusMap& m) {
  if (m.channels.empty()) return {0, 0};
  std::uint16_t lo = 65535;
  std::uint16_t hi = 0;
  for (const ChannelRegister& c : m.channels) {
    lo = std::min(lo, c.address);
    hi = std::max(hi, c.address);
  }
  return {lo, static_cast<std::uint16_t>(hi - lo + 1)};
}

Result<Rgbw16> decode_colour(const ModbusMap& m, std::uint16_t first_address, std::span<const std::uint16_t> regs) {
  Rgbw16 c;
  for (const ChannelRegister& ch : m.channels) {
    if (ch.address < first_address || std::size_t{ch.address} - first_address >= regs.size())
      return fail("failed to decode " + m.name + " colour: register " + std::to_string(ch.address) + " (" +
                  channel_name(ch.channel) + ") not in the " + std::to_string(regs.size()) + " registers read from " +
                  std::to_string(first_address));
    const std::uint16_t raw = regs[ch.address - first_address];
    if (raw > m.scale)
      return fail("failed to decode " + m.name + " colour: register " + std::to_string(ch.address) + " holds " +
                  std::to_string(raw) + ", above the scale " + std::to_string(m.scale));
    const std::uint16_t level = unscale_level(raw, m.scale);
    switch (ch.channel) {
      case Channel::r: c.r = level; break;
      case Channel::g: c.g = level; break;
      case Channel::b: c.b = level; break;
      case Channel::w: c.w = level; break;
    }
  }
  return c;
}

std::vector<std::uint16_t> encode_signature(const Signature& sig) {
  std::vector<std::uint16_t> out;
  const auto ch = [&](std::size_t i) -> std::uint16_t {
    return i < sig.text.size() ? static_cast<std::uint8_t>(sig.text[i]) : 0;
  };
  for (std::size_t i = 0; i < sig.text.size(); i += sig.chars_per_register)
    out.push_back(sig.chars_per_register == 2 ? static_cast<std::uint16_t>((ch(i) << 8) | ch(i + 1)) : ch(i));
  return out;
}

Status check_signature(const Signature& sig, std::span<const std::uint16_t> regs) {
  const std::vector<std::uint16_t> want = encode_signature(sig);
  if (regs.size() >= want.size() && std::equal(want.begin(), want.end(), regs.begin())) return ok();
  std::string got;
  for (std::size_t i = 0; i < std::min(regs.size(), want.size()); ++i) {
    const auto put = [&](unsigned c) { got.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?'); };
    if (sig.chars_per_register == 2) put(regs[i] >> 8U);
    put(regs[i] & 0xFFU);
  }
  return fail("failed to match signature: input registers " + std::to_string(sig.address) + ".. read \"" + got +
              "\", expected \"" + sig.text + "\"");
}

}  // namespace ae::fw::modbus
