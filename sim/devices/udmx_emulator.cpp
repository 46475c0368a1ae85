// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/udmx_emulator.h"

#include <algorithm>

namespace ae::sim {

UdmxEmulator::UdmxEmulator(const Clock& clock, UdmxOptions options) : clock_{clock}, options_{std::move(options)} {
  replug();
}

void UdmxEmulator::unplug() {
  if (plug_.plugged()) unplugged_at_ = clock_.now();
  plug_.unplug();
}

void UdmxEmulator::replug() {
  plug_.replug();
  universe_.fill(0);  // power-on: a dark universe
  last_write_ = clock_.now();
  unplugged_at_.reset();
}

Status UdmxEmulator::control_out(const ControlSetup& s, std::span<const std::uint8_t> data) {
  AE_TRY(plug_.check(name(), "send control transfer"), "usb control out");
  if (s.request_type != kRequestType)
    return fail("failed to parse udmx control request: bmRequestType " + std::to_string(s.request_type) +
                ", expected 0x40 (vendor, out, device)");
  if (s.request == kSetSingleChannel) {
    if (s.index >= kUniverse) return fail("failed to set udmx channel " + std::to_string(s.index) + ": universe has 512");
    if (s.value > 255) return fail("failed to set udmx channel: value " + std::to_string(s.value) + " above 255");
    if (!data.empty()) return fail("failed to parse udmx SetSingleChannel: unexpected data stage");
    universe_[s.index] = static_cast<std::uint8_t>(s.value);
  } else if (s.request == kSetChannelRange) {
    if (s.value == 0 || data.size() != s.value)
      return fail("failed to parse udmx SetChannelRange: wValue says " + std::to_string(s.value) + " channels, data has " +
                  std::to_string(data.size()));
    if (std::size_t{s.index} + s.value > kUniverse)
      return fail("failed to set udmx channels " + std::to_string(s.index) + "+" + std::to_string(s.value) +
                  ": past the 512-slot universe");
    std::copy(data.begin(), data.end(), universe_.begin() + s.index);
  } else {
    return fail("failed to parse udmx control request: unknown bRequest " + std::to_string(s.request));
  }
  last_write_ = clock_.now();
  return ok();
}

Result<Bytes> UdmxEmulator::control_in(const ControlSetup& s, std::uint16_t /*length*/) {
  AE_TRY(plug_.check(name(), "send control transfer"), "usb control in");
  return fail("failed to handle udmx control-in request " + std::to_string(s.request) + ": the udmx has no readable requests");
}

bool UdmxEmulator::signal_at(ClockTime t) const {
  ClockTime last_packet = t;  // a retransmitting, plugged interface sends all the time
  if (unplugged_at_) last_packet = *unplugged_at_;
  else if (!options_.retransmits) last_packet = last_write_;
  return t < last_packet + options_.loss_after;
}

LightState UdmxEmulator::fixture_light_at(std::size_t index, ClockTime t) const {
  const DmxFixture& f = options_.fixtures.at(index);
  if (!signal_at(t) && f.on_loss == DmxFixture::OnLoss::blackout) return {};
  // Roles R, G, B, W, D: coarse slot value and, for 16-bit channels, the fine slot.
  static constexpr char kRoles[] = "RGBWD";
  std::array<unsigned, 5> coarse{}, fine{};
  std::array<bool, 5> present{}, has_fine{};
  for (std::size_t i = 0; i < f.layout.size(); ++i) {
    const std::size_t slot = f.address - 1U + i;
    if (slot >= kUniverse) break;
    for (std::size_t r = 0; r < 5; ++r) {
      if (f.layout[i] == kRoles[r]) {
        coarse[r] = universe_[slot];
        present[r] = true;
      } else if (f.layout[i] == kRoles[r] - 'A' + 'a') {
        fine[r] = universe_[slot];
        has_fine[r] = true;
      }
    }
  }
  auto level = [&](std::size_t r) {
    if (!present[r]) return r == 4 ? 1.0 : 0.0;  // no dimmer slot: full
    return has_fine[r] ? (coarse[r] * 256.0 + fine[r]) / 65535.0 : coarse[r] / 255.0;
  };
  const double master = level(4);
  return {level(0) * master, level(1) * master, level(2) * master, level(3) * master};
}

DmxFixture fixture_from_profile(const fw::dmx::FixtureProfile& profile, std::uint16_t address, DmxFixture::OnLoss on_loss) {
  DmxFixture f;
  f.name = profile.name;
  f.address = address;
  f.on_loss = on_loss;
  f.layout.assign(profile.footprint, '-');
  for (const auto& c : profile.channels) {
    const char letter = "RGBWD"[static_cast<std::size_t>(c.role)];
    if (c.offset < f.layout.size()) f.layout[c.offset] = letter;
    if (profile.resolution == 16 && c.offset + 1U < f.layout.size()) f.layout[c.offset + 1U] = static_cast<char>(letter - 'A' + 'a');
  }
  return f;
}

LightState UdmxEmulator::light_at(ClockTime t) const {
  if (options_.fixtures.empty()) return {};
  LightState sum;
  for (std::size_t i = 0; i < options_.fixtures.size(); ++i) {
    const LightState f = fixture_light_at(i, t);
    sum.r += f.r; sum.g += f.g; sum.b += f.b; sum.w += f.w;
  }
  const auto n = static_cast<double>(options_.fixtures.size());
  return {sum.r / n, sum.g / n, sum.b / n, sum.w / n};
}

}  // namespace ae::sim
