// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/edutainer_lamp_emulator.h"

#include <algorithm>
#include <cmath>

namespace ae::sim {
namespace {

constexpr ClockTime k100ms = std::chrono::milliseconds{100};
constexpr std::uint8_t kProtocolMajor = 1, kProtocolMinor = 0;

Levels to_levels(const std::array<std::uint16_t, 4>& v) {
  return {v[0] / 65535.0, v[1] / 65535.0, v[2] / 65535.0, v[3] / 65535.0};
}
std::uint16_t to16(double level) { return static_cast<std::uint16_t>(std::lround(std::clamp(level, 0.0, 1.0) * 65535.0)); }
std::uint16_t le16(std::span<const std::uint8_t> r, std::size_t at) {
  return static_cast<std::uint16_t>(r[at] | (r[at + 1] << 8));
}

}  // namespace

// ---- model ------------------------------------------------------------------------------------

EdutainerLampModel::EdutainerLampModel(const Clock& clock, EdutainerLampOptions options)
    : clock_{clock}, options_{std::move(options)} {
  power_on();
}

void EdutainerLampModel::power_on() {
  host_ = Fade{};
  mode_ = 0;
  power_on_ = true;
  expired_ = false;
  faults_ = 0;
  timeout_ = ClockTime{0};
  fed_ = clock_.now();
  safe_ = {};
  safe_fade_ = ClockTime{0};
}

void EdutainerLampModel::settle(ClockTime now) {
  if (!expiring_at(now)) return;
  const ClockTime at = fed_ + timeout_;
  host_.start_fade(at, safe_, safe_fade_);
  expired_ = true;
}

void EdutainerLampModel::set_levels(const std::array<std::uint16_t, 4>& levels, std::uint16_t fade_ms, std::uint8_t mode) {
  const ClockTime now = clock_.now();
  settle(now);
  host_.start_fade(now, to_levels(levels), std::chrono::milliseconds{fade_ms});
  mode_ = mode;
  power_on_ = false;
  expired_ = false;
  faults_ &= static_cast<std::uint16_t>(~kBadRequest);
  fed_ = now;
}

void EdutainerLampModel::set_watchdog(std::uint16_t timeout_100ms, const std::array<std::uint16_t, 4>& safe,
                                      std::uint16_t safe_fade_ms) {
  const ClockTime now = clock_.now();
  settle(now);
  timeout_ = timeout_100ms * k100ms;
  safe_ = to_levels(safe);
  safe_fade_ = std::chrono::milliseconds{safe_fade_ms};
  faults_ &= static_cast<std::uint16_t>(~kBadRequest);
  fed_ = now;
}

Levels EdutainerLampModel::shown_at(ClockTime t) const {
  if (expiring_at(t)) {
    Fade f = host_;
    f.start_fade(fed_ + timeout_, safe_, safe_fade_);
    return f.at(t);
  }
  if (mode_ == 1 && !expired_) return options_.internal;
  return host_.at(t);
}

LightState EdutainerLampModel::light_at(ClockTime t) const {
  Levels l = shown_at(t);
  for (std::size_t i = 0; i < 4; ++i)
    if ((options_.channel_mask & (1U << i)) == 0) l[i] = 0.0;
  return {l[0], l[1], l[2], l[3]};
}

EdutainerLampModel::Snapshot EdutainerLampModel::snapshot(ClockTime t) const {
  Snapshot s;
  s.mode = mode_;
  const Levels l = shown_at(t);
  for (std::size_t i = 0; i < 4; ++i) s.levels[i] = to16(l[i]);
  const bool expired = expired_ || expiring_at(t);
  bool fading = host_.fading_at(t);
  if (expiring_at(t)) fading = t < fed_ + timeout_ + safe_fade_;
  s.status_bits = static_cast<std::uint8_t>((fading ? kFading : 0) | (timeout_ > ClockTime{0} ? kArmed : 0) |
                                            (expired ? kExpired : 0) | (power_on_ ? kPowerOn : 0));
  s.fault_bits = faults_;
  if (timeout_ > ClockTime{0} && !expired) {
    const ClockTime left = fed_ + timeout_ - t;
    s.watchdog_left = static_cast<std::uint16_t>((left + k100ms - ClockTime{1}) / k100ms);  // round up
  }
  return s;
}

// ---- HID --------------------------------------------------------------------------------------

EdutainerLampEmulator::EdutainerLampEmulator(const Clock& clock, EdutainerLampOptions options)
    : clock_{clock}, model_{clock, std::move(options)} {}

void EdutainerLampEmulator::replug() {
  plug_.replug();
  model_.power_on();
}

Status EdutainerLampEmulator::send_output(std::span<const std::uint8_t> report) {
  AE_TRY(plug_.check(name(), "send output report"), "hid output report");
  return fail("failed to handle output report of " + std::to_string(report.size()) + " bytes on " + name() +
              ": the edutainer lamp takes feature reports only");
}

Result<Bytes> EdutainerLampEmulator::read_input(std::size_t /*size*/, std::chrono::milliseconds /*timeout*/) {
  AE_TRY(plug_.check(name(), "read input report"), "hid input report");
  return Bytes{};
}

Status EdutainerLampEmulator::send_feature(std::span<const std::uint8_t> r) {
  AE_TRY(plug_.check(name(), "send feature report"), "hid feature report");
  auto reject = [&](const std::string& why) -> Status {
    model_.bad_request();
    return fail("failed to parse edutainer lamp feature report: " + why + " (" + to_hex(r) + ")");
  };
  if (r.empty()) return reject("empty buffer");
  if (r[0] == 0x01) {  // id, mode, R, G, B, W (u16 le), fade ms (u16 le)
    if (r.size() != kSetLevelsSize) return reject("set levels has " + std::to_string(r.size()) + " bytes, expected 12");
    if (r[1] > 1) return reject("mode " + std::to_string(r[1]) + ", expected 0 (external) or 1 (internal)");
    model_.set_levels({le16(r, 2), le16(r, 4), le16(r, 6), le16(r, 8)}, le16(r, 10), r[1]);
    return ok();
  }
  if (r[0] == 0x02) {  // id, timeout (u16 le, 100 ms), safe R, G, B, W (u16 le), safe fade ms (u16 le)
    if (r.size() != kWatchdogSize) return reject("watchdog has " + std::to_string(r.size()) + " bytes, expected 13");
    model_.set_watchdog(le16(r, 1), {le16(r, 3), le16(r, 5), le16(r, 7), le16(r, 9)}, le16(r, 11));
    return ok();
  }
  if (r[0] == 0x03) return reject("status (report 3) is read-only");
  return reject("unknown report id " + std::to_string(r[0]));
}

Result<Bytes> EdutainerLampEmulator::get_feature(std::uint8_t id, std::size_t size) {
  AE_TRY(plug_.check(name(), "get feature report"), "hid feature report");
  if (id != 0x03) return fail("failed to get edutainer lamp feature report " + std::to_string(id) + ": only report 3 (status) is readable");
  if (size < kStatusSize) return fail("failed to get edutainer lamp status: buffer of " + std::to_string(size) + " bytes, need 21");
  const auto s = model_.snapshot(clock_.now());
  const auto& o = model_.options();
  ByteWriter w;
  w.u8(0x03).u8(kProtocolMajor).u8(kProtocolMinor).u8(o.firmware[0]).u8(o.firmware[1]).u8(o.firmware[2]);
  w.u8(o.channel_mask).u8(s.mode).u8(s.status_bits).u16le(s.fault_bits);
  for (std::uint16_t v : s.levels) w.u16le(v);
  w.u16le(s.watchdog_left);
  Bytes out = w.take();
  out.resize(size, 0);
  return out;
}

LightState EdutainerLampEmulator::light_at(ClockTime t) const {
  if (!plug_.plugged()) return {};
  return model_.light_at(t);
}

// ---- Modbus -----------------------------------------------------------------------------------

EdutainerLampModbusEmulator::EdutainerLampModbusEmulator(const Clock& clock, EdutainerLampOptions options)
    : clock_{clock}, model_{clock, std::move(options)} {}

void EdutainerLampModbusEmulator::replug() {
  plug_.replug();
  model_.power_on();
  holding_.fill(0);
}

ModbusException EdutainerLampModbusEmulator::read_registers(RegisterTable table, std::uint16_t address,
                                                            std::uint16_t count, Registers& out) {
  if (count == 0 || count > kMaxRead) return ModbusException::illegal_data_value;
  out.assign(count, 0);
  if (table == RegisterTable::holding) {
    if (address + count > holding_.size()) return ModbusException::illegal_data_address;
    std::copy_n(holding_.begin() + address, count, out.begin());
    return ModbusException::none;
  }
  const auto s = model_.snapshot(clock_.now());
  const auto& o = model_.options();
  const std::array<std::uint16_t, 12> status{
      static_cast<std::uint16_t>(kProtocolMajor << 8 | kProtocolMinor),
      static_cast<std::uint16_t>(o.firmware[0] << 8 | o.firmware[1]),
      o.firmware[2], o.channel_mask, s.mode, s.status_bits, s.fault_bits,
      s.levels[0], s.levels[1], s.levels[2], s.levels[3], s.watchdog_left};
  const std::array<std::uint16_t, 3> signature{0x4145, 0x4C41, 0x4D50};  // "AE" "LA" "MP"
  for (std::uint16_t i = 0; i < count; ++i) {
    const unsigned a = unsigned{address} + i;
    if (a < status.size()) out[i] = status[a];
    else if (a >= 100 && a < 103) out[i] = signature[a - 100];
    else return ModbusException::illegal_data_address;
  }
  return ModbusException::none;
}

ModbusException EdutainerLampModbusEmulator::write_registers(std::uint16_t address, std::span<const std::uint16_t> values,
                                                             bool /*single*/) {
  if (values.empty() || values.size() > kMaxWrite) return ModbusException::illegal_data_value;
  if (address + values.size() > holding_.size()) {
    model_.bad_request();
    return ModbusException::illegal_data_address;
  }
  bool commit = false, watchdog = false;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t a = address + i;
    if ((a == 5 && values[i] > 1) || (a == 6 && values[i] > 1)) {
      model_.bad_request();
      return ModbusException::illegal_data_value;
    }
    if (a == 6 && values[i] == 1) commit = true;
    if (a >= 7) watchdog = true;
  }
  for (std::size_t i = 0; i < values.size(); ++i) holding_[address + i] = values[i];
  if (commit) {
    model_.set_levels({holding_[0], holding_[1], holding_[2], holding_[3]}, holding_[4], static_cast<std::uint8_t>(holding_[5]));
    holding_[6] = 0;  // the commit register reads 0
  }
  if (watchdog) model_.set_watchdog(holding_[7], {holding_[8], holding_[9], holding_[10], holding_[11]}, holding_[12]);
  return ModbusException::none;
}

LightState EdutainerLampModbusEmulator::light_at(ClockTime t) const {
  if (!plug_.plugged()) return {};
  return model_.light_at(t);
}

}  // namespace ae::sim
