// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/blynclight_emulator.h"

namespace ae::sim {

BlynclightEmulator::BlynclightEmulator(const Clock& clock, BlynclightOptions options)
    : clock_{clock}, options_{std::move(options)} {
  replug();
}

void BlynclightEmulator::replug() {
  plug_.replug();
  rgb_ = {};
  flags_ = 0x80;
  music_ = 0;
  volume_ = 0;
}

Status BlynclightEmulator::send_feature(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  return fail("failed to handle feature report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": blynclight takes output reports only (devices.md §2)");
}

Result<Bytes> BlynclightEmulator::get_feature(std::uint8_t id, std::size_t /*size*/) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  return fail("failed to get feature report " + std::to_string(id) + " on " + name() + ": blynclight is write-only");
}

Result<Bytes> BlynclightEmulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};
}

Status BlynclightEmulator::send_output(std::span<const std::uint8_t> r) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  if (r.size() != kBufferSize)
    return fail("failed to parse blynclight output report: " + std::to_string(r.size()) + " bytes, expected 9");
  if (r[0] != 0x00) return fail("failed to parse blynclight output report: report id " + std::to_string(r[0]) + ", expected 0");
  if (r[7] != 0xFF || r[8] != 0x22)
    return fail("failed to parse blynclight output report: footer " + to_hex(r.subspan(7, 2)) + ", expected ff 22");
  const unsigned speed = (r[4] >> 2) & 0x7;
  if ((r[4] & 0x20) != 0 && speed != 1 && speed != 2 && speed != 4)
    return fail("failed to parse blynclight flags " + to_hex(r.subspan(4, 1)) + ": flash speed " + std::to_string(speed) +
                ", expected 1, 2 or 4");
  rgb_ = {r[1], r[3], r[2]};  // wire R, B, G
  flags_ = r[4];
  music_ = r[5];
  volume_ = r[6];
  since_ = clock_.now();
  return ok();
}

LightState BlynclightEmulator::light_at(ClockTime t) const {
  if (!plug_.plugged() || (flags_ & 0x80) != 0) return {};
  double k = (flags_ & 0x40) != 0 ? options_.dim_factor : 1.0;
  if ((flags_ & 0x20) != 0) {
    const unsigned speed = (flags_ >> 2) & 0x7;
    const ClockTime half = speed == 4 ? options_.fast : speed == 2 ? options_.medium : options_.slow;
    if (t >= since_ && ((t - since_) / half) % 2 == 1) k = 0.0;
  }
  return {k * level8(rgb_[0]), k * level8(rgb_[1]), k * level8(rgb_[2]), 0.0};
}

}  // namespace ae::sim
