// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/blinkstick_emulator.h"

#include <algorithm>

namespace ae::sim {
namespace {

Error size_error(std::uint8_t id, std::size_t got, std::size_t want) {
  return fail("failed to parse blinkstick feature report " + std::to_string(id) + ": " + std::to_string(got) +
         " bytes, expected " + std::to_string(want));
}

// Frame reports 6..9 carry 8/16/32/64 LEDs.
std::size_t frame_leds(std::uint8_t id) { return std::size_t{8} << (id - 6); }

}  // namespace

BlinkStickEmulator::BlinkStickEmulator(const Clock& /*clock*/, BlinkStickOptions options)
    : options_{std::move(options)} {
  replug();
}

void BlinkStickEmulator::replug() {
  plug_.replug();
  leds_.assign(std::clamp<std::size_t>(options_.leds, 1, 64), {0, 0, 0});
  mode_ = options_.mode;  // EEPROM survives the power cycle
}

Status BlinkStickEmulator::send_output(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  return fail("failed to handle output report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": blinkstick takes feature reports only (devices.md §3.2)");
}

Result<Bytes> BlinkStickEmulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};
}

Status BlinkStickEmulator::send_feature(std::span<const std::uint8_t> r) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  if (r.empty()) return fail("failed to parse blinkstick feature report: empty buffer");
  const std::uint8_t id = r[0];
  switch (id) {
    case 0x01:  // 01 R G B: LED 0
      if (r.size() != 4) return size_error(id, r.size(), 4);
      leds_[0] = {r[1], r[2], r[3]};
      return ok();
    case 0x02:
    case 0x03:  // name / data: id + 32 bytes
      if (r.size() != 33) return size_error(id, r.size(), 33);
      std::copy(r.begin() + 1, r.end(), id == 0x02 ? name_.begin() : data_.begin());
      return ok();
    case 0x04:  // 04 m
      if (r.size() != 2) return size_error(id, r.size(), 2);
      if (r[1] > 2) return fail("failed to parse blinkstick mode " + std::to_string(r[1]) + ": expected 0..2");
      mode_ = r[1];
      ++mode_writes_;
      return ok();
    case 0x05:  // 05 ch idx R G B: one LED (WS2812 mode)
      if (r.size() != 6) return size_error(id, r.size(), 6);
      if (r[1] != 0) return fail("failed to set blinkstick led: channel " + std::to_string(r[1]) + " is not wired");
      if (r[2] >= leds_.size())
        return fail("failed to set blinkstick led " + std::to_string(r[2]) + ": device has " + std::to_string(leds_.size()));
      leds_[r[2]] = {r[3], r[4], r[5]};
      return ok();
    case 0x06:
    case 0x07:
    case 0x08:
    case 0x09: {  // channel + LEDs in G,R,B order
      const std::size_t n = frame_leds(id);
      if (r.size() != 2 + 3 * n) return size_error(id, r.size(), 2 + 3 * n);
      if (r[1] != 0) return fail("failed to set blinkstick frame: channel " + std::to_string(r[1]) + " is not wired");
      for (std::size_t i = 0; i < std::min(n, leds_.size()); ++i) {
        const std::size_t o = 2 + 3 * i;
        leds_[i] = {r[o + 1], r[o], r[o + 2]};  // wire G,R,B -> R,G,B
      }
      return ok();
    }
    default:
      return fail("failed to parse blinkstick feature report: unknown report id " + std::to_string(id));
  }
}

Result<Bytes> BlinkStickEmulator::get_feature(std::uint8_t id, std::size_t size) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  Bytes out{id};
  switch (id) {
    case 0x01: out.insert(out.end(), leds_[0].begin(), leds_[0].end()); break;
    case 0x02: out.insert(out.end(), name_.begin(), name_.end()); break;
    case 0x03: out.insert(out.end(), data_.begin(), data_.end()); break;
    case 0x04: out.push_back(mode_); break;
    case 0x81: out.push_back(static_cast<std::uint8_t>(leds_.size())); break;
    default: return fail("failed to get blinkstick feature report " + std::to_string(id) + ": not readable");
  }
  if (size < out.size())
    return fail("failed to get blinkstick feature report " + std::to_string(id) + ": buffer of " + std::to_string(size) +
                " bytes, need " + std::to_string(out.size()));
  out.resize(size, 0);
  return out;
}

LightState BlinkStickEmulator::light_at(ClockTime /*t*/) const {
  if (!plug_.plugged()) return {};
  std::vector<Levels> levels;
  levels.reserve(leds_.size());
  for (const auto& c : leds_) {
    // Mode 0 inverts the PWM in firmware for common-anode wiring, so light follows the value;
    // mode 1 ("inverse") does not, so a common-anode LED shows 255 - value.
    auto v = [&](std::uint8_t x) { return level8(mode_ == 1 ? 255 - x : x); };
    levels.push_back({v(c[0]), v(c[1]), v(c[2]), 0.0});
  }
  return mean_light(levels, Response::linear);
}

}  // namespace ae::sim
