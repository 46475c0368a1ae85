// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/blink1/blink1_protocol.h"

#include <algorithm>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::blink1 {
namespace {

// Times travel in 10 ms units (devices.md §3.1: T = ms / 10).
std::uint16_t to_ticks(std::chrono::milliseconds t) {
  const auto ms = std::clamp<std::int64_t>(t.count(), 0, kMaxTime.count());
  return static_cast<std::uint16_t>(ms / 10);
}

std::chrono::milliseconds from_ticks(std::uint16_t ticks) { return std::chrono::milliseconds{ticks * 10}; }

Report to_report(ByteWriter& w) {
  const Bytes b = w.take();
  Report r{};
  std::copy_n(b.begin(), kReportSize, r.begin());
  return r;
}

ByteWriter header(std::uint8_t command) {
  ByteWriter w{kReportSize};
  w.u8(kReportId).u8(command);
  return w;
}

Status check_header(std::span<const std::uint8_t> buf, std::uint8_t command, const char* what) {
  if (buf.size() < kReportSize - 1 || buf.size() > kReportSize)
    return fail(std::string("failed to decode blink1 ") + what + ": expected 8 or 9 bytes, got " +
                std::to_string(buf.size()));
  if (buf[0] != kReportId)
    return fail(std::string("failed to decode blink1 ") + what + ": report id " + to_hex(buf.first(1)) +
                ", expected 01");
  if (command != 0 && buf[1] != command)
    return fail(std::string("failed to decode blink1 ") + what + ": command " + to_hex(buf.subspan(1, 1)) +
                ", expected " + to_hex(std::span<const std::uint8_t>(&command, 1)));
  return ok();
}

}  // namespace

Report encode(const FadeTo& cmd) {
  ByteWriter w = header(kCmdFadeTo);
  w.u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b).u16be(to_ticks(cmd.time)).u8(cmd.led);
  return to_report(w);
}

Report encode(const SetNow& cmd) {
  ByteWriter w = header(kCmdSetNow);
  w.u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b);
  return to_report(w);
}

Report encode(const ReadColour& cmd) {
  ByteWriter w = header(kCmdReadColour);
  w.pad_to(7).u8(cmd.led);
  return to_report(w);
}

Report encode(const ServerTickle& cmd) {
  ByteWriter w = header(kCmdServerTickle);
  w.u8(cmd.enable ? 1 : 0).u16be(to_ticks(cmd.timeout)).u8(cmd.keep_state ? 1 : 0).u8(cmd.start).u8(cmd.end);
  return to_report(w);
}

Report encode(const GetVersion&) {
  ByteWriter w = header(kCmdVersion);
  return to_report(w);
}

Report encode(const Command& cmd) {
  return std::visit([](const auto& c) { return encode(c); }, cmd);
}

Result<Command> decode_command(std::span<const std::uint8_t> buf) {
  AE_TRY(check_header(buf, 0, "command"), "failed to decode blink1 command");
  // Indices below are < 8, valid for both accepted sizes.
  const Rgb8 colour{buf[2], buf[3], buf[4]};
  const auto ticks = static_cast<std::uint16_t>((buf[5] << 8) | buf[6]);
  switch (buf[1]) {
    case kCmdFadeTo:
      return Command{FadeTo{colour, from_ticks(ticks), buf[7]}};
    case kCmdSetNow:
      return Command{SetNow{colour}};
    case kCmdReadColour:
      return Command{ReadColour{buf[7]}};
    case kCmdServerTickle: {
      if (buf[2] > 1 || buf[5] > 1)
        return fail("failed to decode blink1 server tickle: on/keep-state flags must be 0 or 1");
      const auto timeout = static_cast<std::uint16_t>((buf[3] << 8) | buf[4]);
      return Command{ServerTickle{buf[2] == 1, from_ticks(timeout), buf[5] == 1, buf[6], buf[7]}};
    }
    case kCmdVersion:
      return Command{GetVersion{}};
    default:
      return fail("failed to decode blink1 command: unsupported command byte " + to_hex(buf.subspan(1, 1)));
  }
}

Result<ColourReply> decode_colour_reply(std::span<const std::uint8_t> reply) {
  AE_TRY(check_header(reply, kCmdReadColour, "colour reply"), "failed to read blink1 colour");
  const auto ticks = static_cast<std::uint16_t>((reply[5] << 8) | reply[6]);
  return ColourReply{{reply[2], reply[3], reply[4]}, from_ticks(ticks), reply[7]};
}

Report encode_colour_reply(const ColourReply& reply) {
  ByteWriter w = header(kCmdReadColour);
  w.u8(reply.colour.r).u8(reply.colour.g).u8(reply.colour.b).u16be(to_ticks(reply.time)).u8(reply.led);
  return to_report(w);
}

Result<std::uint16_t> decode_version_reply(std::span<const std::uint8_t> reply) {
  AE_TRY(check_header(reply, kCmdVersion, "version reply"), "failed to read blink1 version");
  const auto digit = [](std::uint8_t c) { return c >= '0' && c <= '9'; };
  if (!digit(reply[3]) || !digit(reply[4]))
    return fail("failed to read blink1 version: bytes 3-4 are " + to_hex(reply.subspan(3, 2)) +
                ", expected two ASCII digits");
  return static_cast<std::uint16_t>((reply[3] - '0') * 100 + (reply[4] - '0'));
}

Report encode_version_reply(std::uint8_t major, std::uint8_t minor) {
  ByteWriter w = header(kCmdVersion);
  w.u8(0)
      .u8(static_cast<std::uint8_t>('0' + std::min<std::uint8_t>(major, 9)))
      .u8(static_cast<std::uint8_t>('0' + std::min<std::uint8_t>(minor, 9)));
  return to_report(w);
}

int generation_from_serial(std::string_view serial) {
  if (serial.empty()) return 1;
  switch (serial.front()) {
    case '2': return 2;
    case '3': return 3;
    case '4': return 4;
    default: return 1;
  }
}

}  // namespace ae::fw::blink1
