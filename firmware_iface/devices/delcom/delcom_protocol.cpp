// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/delcom/delcom_protocol.h"

#include <algorithm>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::delcom {
namespace {

Report write_report(std::uint8_t minor, std::uint8_t lsb, std::uint8_t msb) {
  ByteWriter w{kReportSize};
  w.u8(kMajorWrite).u8(minor).u8(lsb).u8(msb);
  const Bytes b = w.take();
  Report out{};
  std::copy_n(b.begin(), kReportSize, out.begin());
  return out;
}

}  // namespace

Report encode(const WritePort1& cmd) {
  return write_report(kMinorPort1, static_cast<std::uint8_t>(~cmd.on_pins), 0x00);  // active low
}

Report encode(const SetResetPins& cmd) { return write_report(kMinorSetReset, cmd.on_pins, cmd.off_pins); }

Report encode(const SetPwm& cmd) {
  return write_report(kMinorPwm, cmd.pin, std::min(cmd.percent, kMaxPercent));
}

Report encode(const Command& cmd) {
  return std::visit([](const auto& c) { return encode(c); }, cmd);
}

Report encode_firmware_info_request() {
  Report r{};
  r[0] = kMajorFirmwareInfo;
  return r;
}

Result<Command> decode_command(std::span<const std::uint8_t> r) {
  if (r.size() != kReportSize)
    return fail("failed to decode delcom report: expected 8 bytes, got " + std::to_string(r.size()));
  if (r[0] != kMajorWrite)
    return fail("failed to decode delcom report: major command " + to_hex(r.first(1)) + ", expected 65 (write)");
  if (std::any_of(r.begin() + 4, r.end(), [](std::uint8_t b) { return b != 0; }))
    return fail("failed to decode delcom report: bytes 4-7 must be 00, got " + to_hex(r.subspan(4)));
  switch (r[1]) {
    case kMinorPort1:
      if (r[3] != 0) return fail("failed to decode delcom port write: byte 3 must be 00");
      return Command{WritePort1{static_cast<std::uint8_t>(~r[2])}};
    case kMinorSetReset:
      return Command{SetResetPins{r[2], r[3]}};
    case kMinorPwm:
      if (r[2] > 3) return fail("failed to decode delcom pwm: pin " + std::to_string(r[2]) + ", expected 0-3");
      if (r[3] > kMaxPercent) return fail("failed to decode delcom pwm: duty " + std::to_string(r[3]) + " %, above 100");
      return Command{SetPwm{r[2], r[3]}};
    default:
      return fail("failed to decode delcom report: unsupported minor command " + to_hex(r.subspan(1, 1)));
  }
}

std::array<Report, 4> colour_reports(Rgb8 percent) {
  const auto pct = [](std::uint8_t v) { return std::min(v, kMaxPercent); };
  std::uint8_t on = 0;
  if (percent.g > 0) on |= mask(Pin::green);
  if (percent.r > 0) on |= mask(Pin::red);
  if (percent.b > 0) on |= mask(Pin::blue);
  const auto all = static_cast<std::uint8_t>(mask(Pin::green) | mask(Pin::red) | mask(Pin::blue) | mask(Pin::buzzer));
  return {encode(SetPwm{static_cast<std::uint8_t>(Pin::green), pct(percent.g)}),
          encode(SetPwm{static_cast<std::uint8_t>(Pin::red), pct(percent.r)}),
          encode(SetPwm{static_cast<std::uint8_t>(Pin::blue), pct(percent.b)}),
          encode(SetResetPins{on, static_cast<std::uint8_t>(all & ~on)})};
}

Result<FirmwareInfo> decode_firmware_info(std::span<const std::uint8_t> reply) {
  if (reply.size() != kReportSize)
    return fail("failed to read delcom firmware info: expected 8 bytes, got " + std::to_string(reply.size()));
  ByteReader r{reply};
  FirmwareInfo info;
  info.serial = r.u32le().value();
  info.version = r.u8().value();
  info.day = r.u8().value();
  info.month = r.u8().value();
  info.year = r.u8().value();
  if (info.day < 1 || info.day > 31 || info.month < 1 || info.month > 12)
    return fail("failed to read delcom firmware info: implausible date " + to_hex(reply.subspan(5, 3)));
  return info;
}

Report encode_firmware_info(const FirmwareInfo& info) {
  ByteWriter w{kReportSize};
  w.u32le(info.serial).u8(info.version).u8(info.day).u8(info.month).u8(info.year);
  const Bytes b = w.take();
  Report out{};
  std::copy_n(b.begin(), kReportSize, out.begin());
  return out;
}

}  // namespace ae::fw::delcom
