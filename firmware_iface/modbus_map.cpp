// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/modbus_map.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>


namespace ae::fw::modbus {
namespace {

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
