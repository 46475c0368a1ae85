// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/udmx/dmx_fixture.h"

#include <algorithm>
#include <array>
#include <set>


namespace ae::fw::dmx {
namespace {

std::uint16_t level_of(const Rgbw16& c, std::uint16_t dimmer, Role role) {
  switch (role) {
    case Role::r: return c.r;
    case Role::g: return c.g;
    case Role::b: return c.b;
    case Role::w: return c.w;
    default: return dimmer;
  }
}

std::uint16_t times(std::uint16_t level, std::uint16_t dimmer) {
  return static_cast<std::uint16_t>((std::uint32_t{level} * dimmer + kLevelMax / 2) / kLevelMax);
}

std::size_t width(const FixtureProfile& p) { return p.resolution == 16 ? 2 : 1; }

}  // namespace

Status validate(const FixtureProfile& p) {
  const std::string who = "dmx fixture \"" + p.name + "\"";
  if (p.footprint < 1 || p.footprint > 512) return fail(who + ": footprint must be 1..512");
  if (p.resolution != 8 && p.resolution != 16) return fail(who + ": resolution must be 8 or 16");
  if (p.channels.empty()) return fail(who + ": no channels");
  std::set<std::uint16_t> slots;
  std::set<Role> roles;
  const auto claim = [&](std::uint16_t slot) -> Status {
    if (slot >= p.footprint) return fail(who + ": slot " + std::to_string(slot) + " is outside the footprint");
    if (!slots.insert(slot).second) return fail(who + ": slot " + std::to_string(slot) + " is used twice");
    return ok();
  };
  for (const FixtureChannel& c : p.channels) {
    if (!roles.insert(c.role).second) return fail(who + ": a channel role appears twice");
    for (std::size_t i = 0; i < width(p); ++i)
      if (auto st = claim(static_cast<std::uint16_t>(c.offset + i)); !st) return st;
  }
  for (const FixedSlot& f : p.fixed)
    if (auto st = claim(f.offset); !st) return st;
  return ok();
}

Bytes render(const FixtureProfile& p, Rgbw16 colour, std::uint16_t dimmer) {
  Bytes slots(p.footprint, 0);
  const bool has_dimmer =
      std::any_of(p.channels.begin(), p.channels.end(), [](const FixtureChannel& c) { return c.role == Role::dimmer; });
  if (!has_dimmer) colour = {times(colour.r, dimmer), times(colour.g, dimmer), times(colour.b, dimmer), times(colour.w, dimmer)};
  for (const FixedSlot& f : p.fixed)
    if (f.offset < slots.size()) slots[f.offset] = f.value;
  for (const FixtureChannel& c : p.channels) {
    const std::uint16_t level = level_of(colour, dimmer, c.role);
    if (p.resolution == 16) {
      if (c.offset + 1U < slots.size()) {
        slots[c.offset] = static_cast<std::uint8_t>(level >> 8);  // coarse
        slots[c.offset + 1U] = static_cast<std::uint8_t>(level);  // fine
      }
    } else if (c.offset < slots.size()) {
      slots[c.offset] = u8_from_level(level);
    }
  }
  return slots;
}

Result<FixtureState> decode(const FixtureProfile& p, std::span<const std::uint8_t> slots) {
  if (slots.size() < p.footprint)
    return fail("failed to decode dmx fixture \"" + p.name + "\": " + std::to_string(slots.size()) +
                " slots, footprint is " + std::to_string(p.footprint));
  FixtureState s;
  for (const FixtureChannel& c : p.channels) {
    if (c.offset + width(p) > slots.size())
      return fail("failed to decode dmx fixture \"" + p.name + "\": channel outside the slots");
    const std::uint16_t level = p.resolution == 16
                                    ? static_cast<std::uint16_t>((slots[c.offset] << 8) | slots[c.offset + 1U])
                                    : level_from_u8(slots[c.offset]);
    switch (c.role) {
      case Role::r: s.colour.r = level; break;
      case Role::g: s.colour.g = level; break;
      case Role::b: s.colour.b = level; break;
      case Role::w: s.colour.w = level; break;
      case Role::dimmer: s.dimmer = level; break;
    }
  }
  return s;
}

Status place(std::span<std::uint8_t> universe, std::uint16_t address, std::span<const std::uint8_t> slots) {
  if (address < 1 || std::size_t{address} - 1 + slots.size() > universe.size())
    return fail("failed to place a fixture at dmx address " + std::to_string(address) + ": " +
                std::to_string(slots.size()) + " slots do not fit in " + std::to_string(universe.size()));
  std::copy(slots.begin(), slots.end(), universe.begin() + (address - 1));
  return ok();
}

}  // namespace ae::fw::dmx
