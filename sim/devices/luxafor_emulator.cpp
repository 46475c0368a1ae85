// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/luxafor_emulator.h"

namespace ae::sim {
namespace {
Levels rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return {level8(r), level8(g), level8(b), 0.0}; }
}  // namespace

LuxaforEmulator::LuxaforEmulator(const Clock& clock, LuxaforOptions options)
    : clock_{clock}, options_{std::move(options)} {
  replug();
}

void LuxaforEmulator::replug() {
  plug_.replug();
  leds_ = {};
  strobes_ = {};
  last_mode_ = 0;
  input_.clear();
}

Status LuxaforEmulator::send_feature(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  return fail("failed to handle feature report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": luxafor takes output reports only (devices.md §2)");
}

Result<Bytes> LuxaforEmulator::get_feature(std::uint8_t id, std::size_t /*size*/) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  return fail("failed to get feature report " + std::to_string(id) + " on " + name() + ": luxafor has none");
}

Result<Bytes> LuxaforEmulator::read_input(std::size_t size, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  if (input_.empty()) return Bytes{};
  Bytes out = std::move(input_.front());
  input_.pop_front();
  out.resize(std::min(out.size(), size));
  return out;
}

void LuxaforEmulator::set_button(bool pressed) {
  input_.push_back(Bytes{0x83, static_cast<std::uint8_t>(pressed ? 1 : 0), 0, 0, 0, 0, 0, 0});
}

Result<std::vector<std::size_t>> LuxaforEmulator::select(std::uint8_t s) const {
  std::vector<std::size_t> out;
  if (s == 0xFF) {
    for (std::size_t i = 0; i < kLeds; ++i) out.push_back(i);
  } else if (s == 0x42) {  // front
    out = {0, 1, 2};
  } else if (s == 0x41) {  // back
    out = {3, 4, 5};
  } else if (s >= 1 && s <= kLeds) {
    out = {std::size_t{s} - 1};
  } else {
    return fail("failed to parse luxafor led selector " + std::to_string(s) + ": expected ff, 41, 42 or 1..6");
  }
  return out;
}

void LuxaforEmulator::settle(ClockTime now) {
  // A finished strobe hands the LED back to its fade state.
  for (auto& s : strobes_)
    if (s && now >= s->start + 2 * s->half_period * s->repeat) s.reset();
}

Status LuxaforEmulator::send_output(std::span<const std::uint8_t> r) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  if (r.size() != kBufferSize)
    return fail("failed to parse luxafor output report: " + std::to_string(r.size()) + " bytes, expected 9 (00 + 8)");
  if (r[0] != 0x00) return fail("failed to parse luxafor output report: report id " + std::to_string(r[0]) + ", expected 0");
  const ClockTime now = clock_.now();
  settle(now);
  const std::uint8_t mode = r[1];
  switch (mode) {
    case 0x01:    // static: 00 01 led R G B
    case 0x02: {  // fade:   00 02 led R G B time
      auto sel = select(r[2]);
      if (!sel) return sel.error().context("luxafor mode " + std::to_string(mode));
      const ClockTime length = mode == 0x02 ? options_.unit * r[6] : ClockTime{0};
      for (std::size_t i : *sel) {
        strobes_[i].reset();
        leds_[i].start_fade(now, rgb(r[3], r[4], r[5]), length);
      }
      break;
    }
    case 0x03: {  // strobe: 00 03 led R G B speed 00 repeat
      auto sel = select(r[2]);
      if (!sel) return sel.error().context("luxafor strobe");
      for (std::size_t i : *sel) strobes_[i] = Strobe{now, options_.unit * std::max<int>(1, r[6]), r[8], rgb(r[3], r[4], r[5])};
      break;
    }
    case 0x04:  // wave: 00 04 type R G B 00 repeat speed; the wave shape is not modelled, its colour is shown
      if (r[2] < 1 || r[2] > 5) return fail("failed to parse luxafor wave type " + std::to_string(r[2]) + ": expected 1..5");
      for (auto& led : leds_) led.set(now, rgb(r[3], r[4], r[5]));
      break;
    case 0x06:  // built-in pattern 1..8: colours unknown to us; the LEDs keep their state
      if (r[2] < 1 || r[2] > 8) return fail("failed to parse luxafor pattern " + std::to_string(r[2]) + ": expected 1..8");
      break;
    default:
      return fail("failed to parse luxafor output report: unknown mode " + std::to_string(mode) + " (" + to_hex(r) + ")");
  }
  last_mode_ = mode;
  return ok();
}

Levels LuxaforEmulator::led_at(std::size_t index, ClockTime t) const {
  const auto& s = strobes_.at(index);
  if (s && t >= s->start && t < s->start + 2 * s->half_period * s->repeat) {
    const auto phase = ((t - s->start) / s->half_period) % 2;
    return phase == 0 ? s->colour : Levels{};
  }
  return leds_.at(index).at(t);
}

LightState LuxaforEmulator::light_at(ClockTime t) const {
  if (!plug_.plugged()) return {};
  std::vector<Levels> levels;
  for (std::size_t i = 0; i < kLeds; ++i) levels.push_back(led_at(i, t));
  return mean_light(levels, Response::linear);
}

}  // namespace ae::sim
