// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"

#include <algorithm>
#include <string>
#include <type_traits>

namespace ae::fw::blinkstick {
namespace {

template <std::size_t N>
std::array<std::uint8_t, N> fixed(ByteWriter& w) {
  const Bytes b = w.take();
  std::array<std::uint8_t, N> out{};
  std::copy_n(b.begin(), N, out.begin());
  return out;
}

Status check_size(std::span<const std::uint8_t> buf, std::size_t size, const char* what) {
  if (buf.size() != size)
    return fail(std::string("failed to decode blinkstick ") + what + ": expected " + std::to_string(size) +
                " bytes, got " + std::to_string(buf.size()));
  return ok();
}

Status check_id(std::span<const std::uint8_t> buf, std::uint8_t id, std::size_t size, const char* what) {
  if (buf.empty() || buf[0] != id)
    return fail(std::string("failed to decode blinkstick ") + what + ": wrong or missing report id" +
                (buf.empty() ? std::string{} : " " + to_hex(buf.first(1))));
  return check_size(buf, size, what);
}

}  // namespace

Result<FrameReport> frame_report_for(std::size_t led_count) {
  for (const FrameReport& r : kFrameReports)
    if (led_count >= 1 && led_count <= r.leds) return r;
  return fail("failed to choose a blinkstick frame report: " + std::to_string(led_count) +
              " LEDs, supported 1-64");
}

std::array<std::uint8_t, kColourReportSize> encode(const SetColour& cmd) {
  ByteWriter w{kColourReportSize};
  w.u8(kReportColour).u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b);
  return fixed<kColourReportSize>(w);
}

std::array<std::uint8_t, kIndexedReportSize> encode(const SetIndexed& cmd) {
  ByteWriter w{kIndexedReportSize};
  w.u8(kReportIndexed).u8(cmd.channel).u8(cmd.index).u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b);
  return fixed<kIndexedReportSize>(w);
}

std::array<std::uint8_t, kModeReportSize> encode(const SetMode& cmd) {
  ByteWriter w{kModeReportSize};
  w.u8(kReportMode).u8(static_cast<std::uint8_t>(cmd.mode));
  return fixed<kModeReportSize>(w);
}

Result<Bytes> encode(const SetFrame& cmd) {
  auto report = frame_report_for(cmd.leds.size());
  if (!report) return report.error().context("failed to encode blinkstick frame");
  ByteWriter w{report->size()};  // zero padding = unused LEDs off
  w.u8(report->id).u8(cmd.channel);
  for (const Rgb8& c : cmd.leds) w.u8(c.g).u8(c.r).u8(c.b);  // G,R,B on the wire
  return w.take();
}

Result<Bytes> encode(const Command& cmd) {
  return std::visit(
      [](const auto& c) -> Result<Bytes> {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, SetFrame>) {
          return encode(c);
        } else {
          const auto a = encode(c);
          return Bytes(a.begin(), a.end());
        }
      },
      cmd);
}

Result<Command> decode_command(std::span<const std::uint8_t> buf) {
  if (buf.empty()) return fail("failed to decode blinkstick report: empty buffer");
  const std::uint8_t id = buf[0];
  switch (id) {
    case kReportColour:
      AE_TRY(check_size(buf, kColourReportSize, "colour report"), "failed to decode blinkstick report");
      return Command{SetColour{{buf[1], buf[2], buf[3]}}};
    case kReportIndexed:
      AE_TRY(check_size(buf, kIndexedReportSize, "indexed report"), "failed to decode blinkstick report");
      return Command{SetIndexed{buf[1], buf[2], {buf[3], buf[4], buf[5]}}};
    case kReportMode:
      AE_TRY(check_size(buf, kModeReportSize, "mode report"), "failed to decode blinkstick report");
      if (buf[1] > 2) return fail("failed to decode blinkstick mode report: mode " + std::to_string(buf[1]) + ", expected 0-2");
      return Command{SetMode{static_cast<Mode>(buf[1])}};
    default:
      break;
  }
  for (const FrameReport& r : kFrameReports) {
    if (r.id != id) continue;
    AE_TRY(check_size(buf, r.size(), "frame report"), "failed to decode blinkstick report");
    SetFrame frame{buf[1], {}};
    frame.leds.reserve(r.leds);
    for (std::size_t i = 0; i < r.leds; ++i) {
      const std::size_t o = 2 + 3 * i;
      frame.leds.push_back({buf[o + 1], buf[o], buf[o + 2]});  // wire G,R,B
    }
    return Command{std::move(frame)};
  }
  return fail("failed to decode blinkstick report: unsupported report id " + to_hex(buf.first(1)));
}

Result<Rgb8> decode_colour_reply(std::span<const std::uint8_t> reply) {
  AE_TRY(check_id(reply, kReportColour, kColourReportSize, "colour reply"), "failed to read blinkstick colour");
  return Rgb8{reply[1], reply[2], reply[3]};
}

Result<Mode> decode_mode_reply(std::span<const std::uint8_t> reply) {
  AE_TRY(check_id(reply, kReportMode, kModeReportSize, "mode reply"), "failed to read blinkstick mode");
  if (reply[1] > 2) return fail("failed to read blinkstick mode: mode " + std::to_string(reply[1]) + ", expected 0-2");
  return static_cast<Mode>(reply[1]);
}

Result<std::uint8_t> decode_led_count_reply(std::span<const std::uint8_t> reply) {
  AE_TRY(check_id(reply, kReportLedCount, 2, "led count reply"), "failed to read blinkstick led count");
  return reply[1];
}

Variant variant_from(std::string_view serial, std::uint16_t bcd_device) {
  // BSnnnnnn-M.m: the major digit follows the dash.
  const auto dash = serial.rfind('-');
  if (serial.substr(0, 2) != "BS" || dash == std::string_view::npos || dash + 1 >= serial.size())
    return Variant::unknown;
  switch (serial[dash + 1]) {
    case '1': return Variant::original;
    case '2': return Variant::pro;
    case '3':
      switch (bcd_device) {
        case 0x200: return Variant::square;
        case 0x201: return Variant::strip;
        case 0x202: return Variant::nano;
        case 0x203: return Variant::flex;
        default: return Variant::unknown;
      }
    default: return Variant::unknown;
  }
}

std::size_t led_count(Variant v) {
  switch (v) {
    case Variant::square: return 8;
    case Variant::strip: return 8;
    case Variant::nano: return 2;
    case Variant::flex: return 32;
    default: return 1;
  }
}

}  // namespace ae::fw::blinkstick
