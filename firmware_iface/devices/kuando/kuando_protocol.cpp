// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/kuando/kuando_protocol.h"

#include <algorithm>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::kuando {
namespace {

constexpr std::uint8_t kOpJump = 0x1;
constexpr std::uint8_t kOpReset = 0x2;
constexpr std::uint8_t kOpBootloader = 0x4;
constexpr std::uint8_t kOpKeepAlive = 0x8;
constexpr std::size_t kChecksumOffset = 62;

std::uint8_t pct(std::uint8_t v) { return std::min(v, kMaxPercent); }

std::uint64_t word_of(const Nop&) { return 0; }
std::uint64_t word_of(const Reset&) { return std::uint64_t{kOpReset} << 60; }
std::uint64_t word_of(const KeepAlive& k) {
  return (std::uint64_t{kOpKeepAlive} << 60) | (std::uint64_t{std::min(k.timeout_s, kMaxKeepAliveSeconds)} << 56);
}
std::uint64_t word_of(const Jump& j) {
  const auto flags = static_cast<std::uint8_t>((j.update ? 0x80 : 0) | ((j.ringtone & 0x0F) << 3) | (j.volume & 0x07));
  const std::uint8_t b0 = static_cast<std::uint8_t>((kOpJump << 4) | (j.target & 0x0F));
  const std::uint8_t bytes[8] = {b0, j.repeat, pct(j.colour.r), pct(j.colour.g), pct(j.colour.b),
                                 j.on_tenths, j.off_tenths, flags};
  std::uint64_t w = 0;
  for (std::uint8_t b : bytes) w = (w << 8) | b;
  return w;
}

Result<Step> decode_step(std::span<const std::uint8_t> s, std::size_t index) {
  const std::uint8_t op = s[0] >> 4;
  const std::string where = "step " + std::to_string(index) + " (" + to_hex(s) + ")";
  const bool tail_zero = std::all_of(s.begin() + 1, s.end(), [](std::uint8_t b) { return b == 0; });
  switch (op) {
    case 0:
      if (s[0] != 0 || !tail_zero) return fail(where + ": opcode 0 with data");
      return Step{Nop{}};
    case kOpJump: {
      if (s[2] > kMaxPercent || s[3] > kMaxPercent || s[4] > kMaxPercent)
        return fail(where + ": colour above 100 %");
      Jump j;
      j.target = s[0] & 0x0F;
      if (j.target > 7) return fail(where + ": jump target above 7");
      j.repeat = s[1];
      j.colour = {s[2], s[3], s[4]};
      j.on_tenths = s[5];
      j.off_tenths = s[6];
      j.update = (s[7] & 0x80) != 0;
      j.ringtone = (s[7] >> 3) & 0x0F;
      j.volume = s[7] & 0x07;
      return Step{j};
    }
    case kOpReset:
      if ((s[0] & 0x0F) != 0 || !tail_zero) return fail(where + ": reset with data");
      return Step{Reset{}};
    case kOpKeepAlive:
      if (!tail_zero) return fail(where + ": keep-alive with data");
      return Step{KeepAlive{static_cast<std::uint8_t>(s[0] & 0x0F)}};
    case kOpBootloader:
      return fail(where + ": bootloader opcode refused");
    default:
      return fail(where + ": unknown opcode " + std::to_string(op));
  }
}

}  // namespace

std::uint64_t step_word(const Step& step) {
  return std::visit([](const auto& s) { return word_of(s); }, step);
}

std::uint16_t checksum(std::span<const std::uint8_t> report62) {
  std::uint32_t sum = 0;
  for (std::uint8_t b : report62) sum += b;
  return static_cast<std::uint16_t>(sum);
}

Buffer encode(const Report& report) {
  ByteWriter w{kBufferSize};
  w.u8(0x00);  // hidapi: no report id
  for (const Step& s : report.steps) w.u64be(step_word(s));
  w.u8(report.sensitivity).u8(report.timeout).u8(report.trigger).u8(0xFF).u8(0xFF).u8(0xFF);
  w.u16be(checksum(w.view().subspan(1, kChecksumOffset)));
  const Bytes b = w.take();
  Buffer out{};
  std::copy_n(b.begin(), kBufferSize, out.begin());
  return out;
}

Result<Report> decode_report(std::span<const std::uint8_t> buffer) {
  std::span<const std::uint8_t> r = buffer;
  if (r.size() == kBufferSize) {
    if (r[0] != 0x00) return fail("failed to decode kuando report: report id " + to_hex(r.first(1)) + ", expected 00");
    r = r.subspan(1);
  }
  if (r.size() != kReportSize)
    return fail("failed to decode kuando report: expected 64 or 65 bytes, got " + std::to_string(buffer.size()));
  const std::uint16_t want = checksum(r.first(kChecksumOffset));
  const auto got = static_cast<std::uint16_t>((r[62] << 8) | r[63]);
  if (got != want)
    return fail("failed to decode kuando report: checksum " + to_hex(r.subspan(62, 2)) + ", computed " +
                to_hex(std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(want >> 8), static_cast<std::uint8_t>(want)}));
  if (r[59] != 0xFF || r[60] != 0xFF || r[61] != 0xFF)
    return fail("failed to decode kuando report: padding bytes 59-61 are " + to_hex(r.subspan(59, 3)) + ", expected ff ff ff");
  Report out;
  for (std::size_t i = 0; i < kStepCount; ++i) {
    auto step = decode_step(r.subspan(8 * i, 8), i);
    if (!step) return step.error().context("failed to decode kuando report");
    out.steps[i] = std::move(step.value());
  }
  out.sensitivity = r[56];
  out.timeout = r[57];
  out.trigger = r[58];
  return out;
}

Report steady_colour(Rgb8 percent) {
  Report r;
  Jump j;
  j.target = 0;
  j.colour = {pct(percent.r), pct(percent.g), pct(percent.b)};
  j.update = true;
  r.steps[0] = j;
  return r;
}

Report keep_alive(std::uint8_t timeout_s) {
  Report r;
  r.steps[0] = KeepAlive{std::min(timeout_s, kMaxKeepAliveSeconds)};
  return r;
}

}  // namespace ae::fw::kuando
