// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"

#include <algorithm>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::edutainer_lamp {
namespace {

std::uint16_t fade_ms(std::chrono::milliseconds t) {
  return static_cast<std::uint16_t>(std::clamp<std::int64_t>(t.count(), 0, kMaxFade.count()));
}

// Rounded UP so that a short non-zero timeout never becomes 0 (= disarmed).
std::uint16_t watchdog_units(std::chrono::milliseconds t) {
  const auto ms = std::clamp<std::int64_t>(t.count(), 0, kMaxWatchdog.count());
  return static_cast<std::uint16_t>((ms + kWatchdogUnit.count() - 1) / kWatchdogUnit.count());
}

std::chrono::milliseconds from_units(std::uint16_t units) { return kWatchdogUnit * units; }

Result<Mode> mode_from(std::uint32_t v) {
  if (v > 1) return fail("mode " + std::to_string(v) + ", expected 0 (external) or 1 (internal)");
  return static_cast<Mode>(v);
}

template <std::size_t N>
std::array<std::uint8_t, N> fixed(ByteWriter& w) {
  const Bytes b = w.take();
  std::array<std::uint8_t, N> out{};
  std::copy_n(b.begin(), N, out.begin());
  return out;
}

void put_levels(ByteWriter& w, const Rgbw16& c) { w.u16le(c.r).u16le(c.g).u16le(c.b).u16le(c.w); }

// Reads four little-endian levels; the caller has checked the size.
Rgbw16 get_levels(ByteReader& r) {
  Rgbw16 c;
  c.r = r.u16le().value();
  c.g = r.u16le().value();
  c.b = r.u16le().value();
  c.w = r.u16le().value();
  return c;
}

Status check_report(std::span<const std::uint8_t> report, std::uint8_t id, std::size_t size, bool longer_ok,
                    const char* what) {
  const bool size_ok = longer_ok ? report.size() >= size : report.size() == size;
  if (!size_ok)
    return fail(std::string("failed to decode edutainer lamp ") + what + ": expected " +
                (longer_ok ? "at least " : "") + std::to_string(size) + " bytes, got " + std::to_string(report.size()));
  if (report[0] != id)
    return fail(std::string("failed to decode edutainer lamp ") + what + ": report id " + to_hex(report.first(1)) +
                ", expected " + to_hex(std::span<const std::uint8_t>(&id, 1)));
  return ok();
}

// The report descriptor of docs/protocols/edutainer-lamp.md §3.4: vendor page FF00, usage 01,
// one application collection with three 8-bit-array feature reports.
constexpr std::uint8_t kReportDescriptor[] = {
    0x06, 0x00, 0xFF,  // Usage Page (Vendor 0xFF00)
    0x09, 0x01,        // Usage (0x01)
    0xA1, 0x01,        // Collection (Application)
    0x15, 0x00,        //   Logical Minimum (0)
    0x26, 0xFF, 0x00,  //   Logical Maximum (255)
    0x75, 0x08,        //   Report Size (8)
    0x85, 0x01,        //   Report ID (1) Set levels
    0x95, 0x0B,        //   Report Count (11)
    0x09, 0x02,        //   Usage (0x02)
    0xB1, 0x02,        //   Feature (Data, Var, Abs)
    0x85, 0x02,        //   Report ID (2) Watchdog
    0x95, 0x0C,        //   Report Count (12)
    0x09, 0x03,        //   Usage (0x03)
    0xB1, 0x02,        //   Feature (Data, Var, Abs)
    0x85, 0x03,        //   Report ID (3) Status
    0x95, 0x14,        //   Report Count (20)
    0x09, 0x04,        //   Usage (0x04)
    0xB1, 0x02,        //   Feature (Data, Var, Abs); the lamp refuses SET_REPORT 3
    0xC0,              // End Collection
};

}  // namespace

// ---- HID --------------------------------------------------------------------------------------

std::array<std::uint8_t, kSetLevelsSize> encode(const SetLevels& cmd) {
  ByteWriter w{kSetLevelsSize};
  w.u8(kReportSetLevels).u8(static_cast<std::uint8_t>(cmd.mode));
  put_levels(w, cmd.levels);
  w.u16le(fade_ms(cmd.fade));
  return fixed<kSetLevelsSize>(w);
}

std::array<std::uint8_t, kWatchdogSize> encode(const Watchdog& cmd) {
  ByteWriter w{kWatchdogSize};
  w.u8(kReportWatchdog).u16le(watchdog_units(cmd.timeout));
  put_levels(w, cmd.safe);
  w.u16le(fade_ms(cmd.safe_fade));
  return fixed<kWatchdogSize>(w);
}

std::array<std::uint8_t, kStatusSize> encode(const StatusReport& s) {
  ByteWriter w{kStatusSize};
  w.u8(kReportStatus).u8(s.protocol_major).u8(s.protocol_minor);
  w.u8(s.firmware.major).u8(s.firmware.minor).u8(s.firmware.patch);
  w.u8(s.channel_mask).u8(static_cast<std::uint8_t>(s.mode)).u8(s.status_bits).u16le(s.fault_bits);
  put_levels(w, s.levels);
  w.u16le(watchdog_units(s.watchdog_remaining));
  return fixed<kStatusSize>(w);
}

Result<SetLevels> decode_set_levels(std::span<const std::uint8_t> report) {
  AE_TRY(check_report(report, kReportSetLevels, kSetLevelsSize, false, "set levels report"),
         "failed to decode edutainer lamp set levels");
  ByteReader r{report.subspan(1)};
  auto mode = mode_from(r.u8().value());
  if (!mode) return mode.error().context("failed to decode edutainer lamp set levels");
  SetLevels out;
  out.mode = *mode;
  out.levels = get_levels(r);
  out.fade = std::chrono::milliseconds{r.u16le().value()};
  return out;
}

Result<Watchdog> decode_watchdog(std::span<const std::uint8_t> report) {
  AE_TRY(check_report(report, kReportWatchdog, kWatchdogSize, false, "watchdog report"),
         "failed to decode edutainer lamp watchdog");
  ByteReader r{report.subspan(1)};
  Watchdog out;
  out.timeout = from_units(r.u16le().value());
  out.safe = get_levels(r);
  out.safe_fade = std::chrono::milliseconds{r.u16le().value()};
  return out;
}

Result<StatusReport> decode_status(std::span<const std::uint8_t> report) {
  AE_TRY(check_report(report, kReportStatus, kStatusSize, true, "status report"),
         "failed to decode edutainer lamp status");
  ByteReader r{report.subspan(1)};
  StatusReport s;
  s.protocol_major = r.u8().value();
  s.protocol_minor = r.u8().value();
  if (s.protocol_major != kProtocolMajor)
    return fail("failed to decode edutainer lamp status: protocol version " + std::to_string(s.protocol_major) + "." +
                std::to_string(s.protocol_minor) + ", this host speaks major " + std::to_string(kProtocolMajor));
  s.firmware.major = r.u8().value();
  s.firmware.minor = r.u8().value();
  s.firmware.patch = r.u8().value();
  s.channel_mask = r.u8().value();
  auto mode = mode_from(r.u8().value());
  if (!mode) return mode.error().context("failed to decode edutainer lamp status");
  s.mode = *mode;
  s.status_bits = r.u8().value();
  s.fault_bits = r.u16le().value();
  s.levels = get_levels(r);
  s.watchdog_remaining = from_units(r.u16le().value());
  return s;
}

std::span<const std::uint8_t> report_descriptor() { return kReportDescriptor; }

// ---- Modbus -----------------------------------------------------------------------------------

HoldingWrite modbus_encode(const SetLevels& cmd) {
  return {holding::kRed,
          {cmd.levels.r, cmd.levels.g, cmd.levels.b, cmd.levels.w, fade_ms(cmd.fade),
           static_cast<std::uint16_t>(cmd.mode), holding::kCommitValue}};
}

HoldingWrite modbus_encode(const Watchdog& cmd) {
  return {holding::kWatchdog,
          {watchdog_units(cmd.timeout), cmd.safe.r, cmd.safe.g, cmd.safe.b, cmd.safe.w, fade_ms(cmd.safe_fade)}};
}

std::vector<std::uint16_t> modbus_encode_status(const StatusReport& s) {
  return {static_cast<std::uint16_t>((s.protocol_major << 8) | s.protocol_minor),
          static_cast<std::uint16_t>((s.firmware.major << 8) | s.firmware.minor),
          s.firmware.patch,
          s.channel_mask,
          static_cast<std::uint16_t>(s.mode),
          s.status_bits,
          s.fault_bits,
          s.levels.r,
          s.levels.g,
          s.levels.b,
          s.levels.w,
          watchdog_units(s.watchdog_remaining)};
}

Result<SetLevels> modbus_decode_set_levels(std::span<const std::uint16_t> regs) {
  if (regs.size() != holding::kCommit + 1U)
    return fail("failed to decode edutainer lamp levels: expected holding registers 0-6 (7), got " +
                std::to_string(regs.size()));
  if (regs[holding::kCommit] != holding::kCommitValue)
    return fail("failed to decode edutainer lamp levels: commit register holds " +
                std::to_string(regs[holding::kCommit]) + ", expected 1");
  auto mode = mode_from(regs[holding::kMode]);
  if (!mode) return mode.error().context("failed to decode edutainer lamp levels");
  return SetLevels{{regs[0], regs[1], regs[2], regs[3]}, std::chrono::milliseconds{regs[holding::kFadeMs]}, *mode};
}

Result<Watchdog> modbus_decode_watchdog(std::span<const std::uint16_t> regs) {
  if (regs.size() != holding::kCount - holding::kWatchdog)
    return fail("failed to decode edutainer lamp watchdog: expected holding registers 7-12 (6), got " +
                std::to_string(regs.size()));
  return Watchdog{from_units(regs[0]), {regs[1], regs[2], regs[3], regs[4]}, std::chrono::milliseconds{regs[5]}};
}

Result<StatusReport> modbus_decode_status(std::span<const std::uint16_t> regs) {
  if (regs.size() < input::kCount)
    return fail("failed to decode edutainer lamp status: expected input registers 0-11 (12), got " +
                std::to_string(regs.size()));
  StatusReport s;
  s.protocol_major = static_cast<std::uint8_t>(regs[input::kProtocolVersion] >> 8);
  s.protocol_minor = static_cast<std::uint8_t>(regs[input::kProtocolVersion]);
  if (s.protocol_major != kProtocolMajor)
    return fail("failed to decode edutainer lamp status: protocol version " + std::to_string(s.protocol_major) + "." +
                std::to_string(s.protocol_minor) + ", this host speaks major " + std::to_string(kProtocolMajor));
  s.firmware = {static_cast<std::uint8_t>(regs[input::kFirmwareVersion] >> 8),
                static_cast<std::uint8_t>(regs[input::kFirmwareVersion]),
                static_cast<std::uint8_t>(regs[input::kFirmwarePatch])};
  if (regs[input::kFirmwarePatch] > 0xFF || regs[input::kChannelMask] > 0xFF || regs[input::kStatusBits] > 0xFF)
    return fail("failed to decode edutainer lamp status: an 8-bit register (2, 3 or 5) is above 255");
  s.channel_mask = static_cast<std::uint8_t>(regs[input::kChannelMask]);
  auto mode = mode_from(regs[input::kMode]);
  if (!mode) return mode.error().context("failed to decode edutainer lamp status");
  s.mode = *mode;
  s.status_bits = static_cast<std::uint8_t>(regs[input::kStatusBits]);
  s.fault_bits = regs[input::kFaultBits];
  s.levels = {regs[input::kRed], regs[input::kGreen], regs[input::kBlue], regs[input::kWhite]};
  s.watchdog_remaining = from_units(regs[input::kWatchdogRemaining]);
  return s;
}

Status modbus_check_signature(std::span<const std::uint16_t> regs) {
  if (regs.size() < input::kSignatureValue.size() ||
      !std::equal(input::kSignatureValue.begin(), input::kSignatureValue.end(), regs.begin())) {
    std::string got;
    for (std::size_t i = 0; i < std::min<std::size_t>(regs.size(), 3); ++i) {
      for (const unsigned c : {static_cast<unsigned>(regs[i] >> 8U), static_cast<unsigned>(regs[i] & 0xFFU)})
        got.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?');
    }
    return fail("failed to identify an edutainer lamp: input registers 100-102 read \"" + got +
                "\", expected \"AELAMP\"");
  }
  return ok();
}

}  // namespace ae::fw::edutainer_lamp
