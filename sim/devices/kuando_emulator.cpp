// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/kuando_emulator.h"

namespace ae::sim {
namespace {

constexpr ClockTime kTenth = std::chrono::milliseconds{100};
constexpr int kMaxWalk = 100000;  // bounded: every blinking step lasts at least 0.1 s

}  // namespace

KuandoEmulator::KuandoEmulator(const Clock& clock, KuandoOptions options) : clock_{clock}, options_{std::move(options)} {
  replug();
}

void KuandoEmulator::replug() {
  plug_.replug();
  program_ = {};
  entry_.reset();
  last_report_ = clock_.now();
  timeout_ = options_.default_keepalive;
  footer_ = {};
}

Status KuandoEmulator::send_feature(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  return fail("failed to handle feature report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": kuando takes output reports only (devices.md §2)");
}

Result<Bytes> KuandoEmulator::get_feature(std::uint8_t id, std::size_t /*size*/) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  return fail("failed to get feature report " + std::to_string(id) + " on " + name() + ": kuando is write-only");
}

Result<Bytes> KuandoEmulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};
}

Status KuandoEmulator::send_output(std::span<const std::uint8_t> buffer) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  if (buffer.size() != kReportSize + 1)
    return fail("failed to parse kuando output report: " + std::to_string(buffer.size()) + " bytes, expected 65 (00 + 64)");
  if (buffer[0] != 0x00) return fail("failed to parse kuando output report: report id " + std::to_string(buffer[0]) + ", expected 0");
  const auto r = buffer.subspan(1);
  unsigned sum = 0;
  for (std::size_t i = 0; i < 62; ++i) sum += r[i];
  const unsigned wire_sum = (unsigned{r[62]} << 8) | r[63];
  if ((sum & 0xFFFF) != wire_sum)
    return fail("failed to parse kuando output report: checksum " + std::to_string(wire_sum) + ", bytes 0..61 sum to " +
                std::to_string(sum & 0xFFFF));
  if (r[59] != 0xFF || r[60] != 0xFF || r[61] != 0xFF)
    return fail("failed to parse kuando output report: bytes 59..61 are " + to_hex(r.subspan(59, 3)) + ", expected ff ff ff");

  std::array<Step, kSteps> steps{};
  for (std::size_t i = 0; i < kSteps; ++i) {
    const auto w = r.subspan(8 * i, 8);
    Step s{static_cast<std::uint8_t>(w[0] >> 4), static_cast<std::uint8_t>(w[0] & 0x0F), w[1], w[2], w[3], w[4], w[5], w[6], w[7]};
    switch (s.opcode) {
      case 0x0:
      case 0x2:
      case 0x8:
        break;
      case 0x1:
        if (s.param >= kSteps + 1) return fail("failed to parse kuando step " + std::to_string(i) + ": jump target " + std::to_string(s.param));
        if (s.r > 100 || s.g > 100 || s.b > 100)
          return fail("failed to parse kuando step " + std::to_string(i) + ": colour " + to_hex(w.subspan(2, 3)) +
                      " outside the pwm percent range 0..100");
        break;
      case 0x4:
        return fail("failed to accept kuando step " + std::to_string(i) + ": bootloader jump refused by the emulator");
      default:
        return fail("failed to parse kuando step " + std::to_string(i) + ": unknown opcode " + std::to_string(s.opcode));
    }
    steps[i] = s;
  }

  const ClockTime now = clock_.now();
  // A report that comes after the timeout finds the light already dark; it starts afresh.
  if (now >= dark_after()) entry_.reset();
  last_report_ = now;
  footer_ = {r[56], r[57], r[58]};
  // Execute from step 0: keep-alive steps set the timeout, the first jump starts a new light
  // program; a report without a jump (a pure keep-alive) leaves the light as it is.
  for (std::size_t i = 0; i < kSteps; ++i) {
    const Step& s = steps[i];
    if (s.opcode == 0x8) {
      timeout_ = s.param == 0 ? options_.default_keepalive : ClockTime{std::chrono::seconds{s.param}};
      continue;
    }
    if (s.opcode == 0x2) {  // reset: dark, default timeout
      entry_.reset();
      timeout_ = options_.default_keepalive;
      break;
    }
    if (s.opcode == 0x1) {
      program_ = steps;
      entry_ = i;
      program_start_ = now;
    }
    break;
  }
  return ok();
}

std::optional<KuandoEmulator::Step> KuandoEmulator::step_at(ClockTime t) const {
  if (!plug_.plugged() || !entry_ || t >= dark_after() || t < program_start_) return std::nullopt;
  ClockTime cursor = program_start_;
  std::size_t i = *entry_;
  for (int guard = 0; guard < kMaxWalk; ++guard) {
    if (i >= kSteps) return std::nullopt;
    const Step& s = program_[i];
    if (s.opcode == 0x8) {  // keep-alive inside the program: zero time, next step
      ++i;
      continue;
    }
    if (s.opcode != 0x1) return std::nullopt;  // end of program: dark
    if (s.on == 0 && s.off == 0) return s;     // steady
    const ClockTime on = s.on * kTenth;
    const ClockTime period = (s.on + s.off) * kTenth;
    if (s.repeat == 0) {  // blink here until the next report
      return (t - cursor) % period < on ? std::optional<Step>{s} : std::optional<Step>{Step{}};
    }
    const ClockTime length = period * s.repeat;
    if (t < cursor + length) return (t - cursor) % period < on ? std::optional<Step>{s} : std::optional<Step>{Step{}};
    cursor += length;
    i = s.param;
  }
  return std::nullopt;
}

LightState KuandoEmulator::light_at(ClockTime t) const {
  const auto s = step_at(t);
  if (!s) return {};
  return {s->r / 100.0, s->g / 100.0, s->b / 100.0, 0.0};
}

}  // namespace ae::sim
