// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/modbus_dimmer_emulator.h"

#include <algorithm>

namespace ae::sim {

using fw::modbus::Channel;
using fw::modbus::ModbusMap;

ModbusDimmerEmulator::ModbusDimmerEmulator(ModbusMap map, const Clock& clock, ModbusDimmerOptions options)
    : map_{std::move(map)}, clock_{clock}, options_{std::move(options)} {
  replug();
}

void ModbusDimmerEmulator::replug() {
  plug_.replug();
  holding_.clear();
  input_.clear();
  for (const auto& [address, value] : options_.extra_holding) holding_[address] = value;
  for (const auto& c : map_.constants) holding_[c.address] = 0;  // e.g. a mode register: plain storage
  for (const auto& c : map_.channels) holding_[c.address] = 0;
  if (map_.fade)
    holding_[map_.fade->address] =
        std::clamp(options_.fade_default.value_or(map_.fade->min), map_.fade->min, map_.fade->max);
  if (map_.latch) holding_[map_.latch->address] = map_.latch->arm.value_or(0);
  if (map_.signature) {
    // One ASCII character per register in the low byte, or two per register high byte first.
    const auto& sig = *map_.signature;
    const std::size_t per = sig.chars_per_register == 2 ? 2 : 1;
    for (std::size_t i = 0; i < sig.text.size(); i += per) {
      std::uint16_t v = static_cast<unsigned char>(sig.text[i]);
      if (per == 2)
        v = static_cast<std::uint16_t>((v << 8) |
                                       (i + 1 < sig.text.size() ? static_cast<unsigned char>(sig.text[i + 1]) : 0));
      input_[static_cast<std::uint16_t>(sig.address + i / per)] = v;
    }
  }
  coils_.assign(options_.buttons, false);
  discrete_.assign(options_.buttons, false);
  output_ = Fade{};
}

ModbusException ModbusDimmerEmulator::read_bits(BitTable table, std::uint16_t address, std::uint16_t count, Bits& out) {
  if (count == 0 || count > kMaxReadBits) return ModbusException::illegal_data_value;
  const auto& bank = table == BitTable::coils ? coils_ : discrete_;
  if (std::size_t{address} + count > bank.size()) return ModbusException::illegal_data_address;
  out.assign(bank.begin() + address, bank.begin() + address + count);
  return ModbusException::none;
}

ModbusException ModbusDimmerEmulator::write_coils(std::uint16_t address, const Bits& values) {
  if (values.empty() || values.size() > kMaxWriteBits) return ModbusException::illegal_data_value;
  if (std::size_t{address} + values.size() > coils_.size()) return ModbusException::illegal_data_address;
  std::copy(values.begin(), values.end(), coils_.begin() + address);
  return ModbusException::none;
}

ModbusException ModbusDimmerEmulator::set_discrete_input(std::uint16_t address, bool on) {
  if (address >= discrete_.size()) return ModbusException::illegal_data_address;
  discrete_[address] = on;
  return ModbusException::none;
}

std::optional<std::size_t> ModbusDimmerEmulator::channel_index(std::uint16_t address) const {
  for (const auto& c : map_.channels)
    if (c.address == address) return static_cast<std::size_t>(c.channel);
  return std::nullopt;
}

std::uint16_t ModbusDimmerEmulator::table_size(RegisterTable table) const {
  const auto& bank = table == RegisterTable::holding ? holding_ : input_;
  return bank.empty() ? 1 : static_cast<std::uint16_t>(bank.rbegin()->first + 1);
}

ModbusException ModbusDimmerEmulator::read_registers(RegisterTable table, std::uint16_t address, std::uint16_t count,
                                                     Registers& out) {
  if (count == 0 || count > kMaxRead) return ModbusException::illegal_data_value;
  const auto& bank = table == RegisterTable::holding ? holding_ : input_;
  out.assign(count, 0);
  for (std::uint16_t i = 0; i < count; ++i) {
    const auto it = bank.find(static_cast<std::uint16_t>(address + i));
    if (it == bank.end() || address + i > 0xFFFF) return ModbusException::illegal_data_address;
    out[i] = it->second;
  }
  return ModbusException::none;
}

ModbusException ModbusDimmerEmulator::write_registers(std::uint16_t address, std::span<const std::uint16_t> values,
                                                      bool single) {
  if (single && !options_.accept_fc06) return ModbusException::illegal_function;
  if (values.empty() || values.size() > kMaxWrite) return ModbusException::illegal_data_value;
  // Validate the whole frame first: a rejected frame changes nothing.
  bool colour = false, latch_now = false;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto a = static_cast<std::uint16_t>(address + i);
    const std::uint16_t v = values[i];
    if (!holding_.contains(a)) return ModbusException::illegal_data_address;
    if (channel_index(a)) {
      if (v > map_.scale) return ModbusException::illegal_data_value;
      colour = true;
    } else if (map_.fade && a == map_.fade->address) {
      if (v < map_.fade->min || v > map_.fade->max) return ModbusException::illegal_data_value;
    } else if (map_.latch && a == map_.latch->address) {
      const bool known = v == map_.latch->value || v == map_.latch->arm.value_or(0);
      if (!known) return ModbusException::illegal_data_value;
      if (v == map_.latch->value) latch_now = true;
    }
  }
  for (std::size_t i = 0; i < values.size(); ++i) holding_[static_cast<std::uint16_t>(address + i)] = values[i];
  const ClockTime now = clock_.now();
  if (!map_.latch) {
    if (colour) apply(now);
    return ModbusException::none;
  }
  const std::uint16_t latch_reg = map_.latch->address;
  if (map_.latch->arm) {
    // Live-mode register: apply on the transition to `value` and while it stays there.
    if (latch_now || (colour && holding_[latch_reg] == map_.latch->value)) apply(now);
  } else if (latch_now) {
    apply(now);
    holding_[latch_reg] = 0;  // a commit register reads 0 again
  }
  return ModbusException::none;
}

void ModbusDimmerEmulator::apply(ClockTime now) {
  Levels target = output_.target();
  for (const auto& c : map_.channels)
    target[static_cast<std::size_t>(c.channel)] =
        static_cast<double>(holding_[c.address]) / static_cast<double>(map_.scale);
  ClockTime length{0};
  if (map_.fade) length = std::chrono::milliseconds{std::int64_t{holding_[map_.fade->address]} * map_.fade->unit_ms};
  output_.start_fade(now, target, length);
}

LightState ModbusDimmerEmulator::light_at(ClockTime t) const {
  if (!plug_.plugged()) return {};
  const Levels l = output_.at(t);
  return {emitted(l[0], options_.response), emitted(l[1], options_.response), emitted(l[2], options_.response),
          emitted(l[3], options_.response)};
}

ModbusMap wirenboard_mrgbw_map() {
  // devices.md §6.1: holding 0 G, 1 R, 2 B, 3 W, 0..255; 13 = fade x 10 ms, range 2..500;
  // input 200..206 "WBMRGB" one character per register.
  ModbusMap m;
  m.name = "Wiren Board WB-MRGBW-D";
  m.driver = "modbus_rgb";
  m.channels = {{Channel::g, 0}, {Channel::r, 1}, {Channel::b, 2}, {Channel::w, 3}};
  m.scale = 255;
  m.fade = fw::modbus::FadeRegister{13, 10, 2, 500};
  m.signature = fw::modbus::Signature{200, "WBMRGB", 1};
  return m;
}

ModbusMap ledsc_rgbw_map() {
  // devices.md §6.1: holding 0 R, 1 G, 2 B, 3 W, 0..PWM cycle (1000); 4 = transition in ms;
  // 5 = live mode (write the colour, then enable).
  ModbusMap m;
  m.name = "LEDSC RGBW";
  m.driver = "modbus_rgb";
  m.channels = {{Channel::r, 0}, {Channel::g, 1}, {Channel::b, 2}, {Channel::w, 3}};
  m.scale = 1000;
  m.fade = fw::modbus::FadeRegister{4, 1, 0, 65535};
  m.latch = fw::modbus::LatchRegister{5, 1, std::uint16_t{0}, false};
  return m;
}

}  // namespace ae::sim
