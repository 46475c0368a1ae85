// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/delcom_emulator.h"

namespace ae::sim {
namespace {
constexpr std::uint8_t kWrite = 101;         // 0x65
constexpr std::uint8_t kReadFirmware = 10;   // 0x0A
constexpr std::uint8_t kReadPorts = 100;     // 0x64
constexpr std::uint8_t kDefaultPwm = 80;
}  // namespace

DelcomEmulator::DelcomEmulator(const Clock& /*clock*/, DelcomOptions options) : options_{options} { replug(); }

void DelcomEmulator::replug() {
  plug_.replug();
  port1_ = 0xFF;
  pwm_.fill(kDefaultPwm);
  recorded_.clear();
}

Status DelcomEmulator::send_output(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  return fail("failed to handle output report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": delcom takes feature reports only (devices.md §2)");
}

Result<Bytes> DelcomEmulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};
}

Status DelcomEmulator::send_feature(std::span<const std::uint8_t> r) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  if (r.size() != kReportSize)
    return fail("failed to parse delcom feature report: " + std::to_string(r.size()) + " bytes, expected 8");
  if (r[0] == kReadFirmware || r[0] == kReadPorts) {
    // Hosts may announce a read by sending the major command first (`0A 00 ...`); harmless.
    for (std::size_t i = 1; i < r.size(); ++i)
      if (r[i] != 0) return fail("failed to parse delcom read request: byte " + std::to_string(i) + " is not 0 (" + to_hex(r) + ")");
    return ok();
  }
  if (r[0] != kWrite)
    return fail("failed to parse delcom feature report: major command " + std::to_string(r[0]) + ", expected 101 (write)");
  const std::uint8_t minor = r[1], lsb = r[2], msb = r[3];
  switch (minor) {
    case 0x02:  // port 1 = LSB, active low
      port1_ = lsb;
      return ok();
    case 0x0C:  // LSB = pins to reset (on), MSB = pins to set (off); reset wins
      port1_ = static_cast<std::uint8_t>((port1_ | msb) & ~lsb);
      return ok();
    case 0x22:  // PWM: LSB = pin 0..3, MSB = 0..100 %
      if (lsb > 3) return fail("failed to parse delcom pwm report: pin " + std::to_string(lsb) + ", expected 0..3");
      if (msb > 100) return fail("failed to parse delcom pwm report: duty " + std::to_string(msb) + " %, expected 0..100");
      pwm_[lsb] = msb;
      return ok();
    case 0x13: case 0x14: case 0x15: case 0x16: case 0x17: case 0x19: case 0x46:
      recorded_[minor] = {lsb, msb};
      return ok();
    default:
      return fail("failed to parse delcom write: unknown minor command " + std::to_string(minor) + " (" + to_hex(r) + ")");
  }
}

Result<Bytes> DelcomEmulator::get_feature(std::uint8_t id, std::size_t size) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  if (size < kReportSize) return fail("failed to get delcom feature report: buffer of " + std::to_string(size) + " bytes, need 8");
  Bytes out;
  if (id == kReadFirmware) {
    // serial LE32, version, date, month, year
    out = {static_cast<std::uint8_t>(options_.serial), static_cast<std::uint8_t>(options_.serial >> 8),
           static_cast<std::uint8_t>(options_.serial >> 16), static_cast<std::uint8_t>(options_.serial >> 24),
           options_.version, options_.day, options_.month, options_.year};
  } else if (id == kReadPorts) {
    out = {0xFF, port1_, 0, 0, 0, 0, 0, 0};  // port 0 (inputs, pulled up), port 1
  } else {
    return fail("failed to get delcom feature report " + std::to_string(id) + ": expected 10 (firmware) or 100 (ports)");
  }
  out.resize(size, 0);
  return out;
}

LightState DelcomEmulator::light_at(ClockTime /*t*/) const {
  if (!plug_.plugged()) return {};
  auto pin = [&](std::size_t p) { return pin_on(p) ? pwm_[p] / 100.0 : 0.0; };
  return {pin(1), pin(0), pin(2), 0.0};  // P1.1 red, P1.0 green, P1.2 blue
}

}  // namespace ae::sim
