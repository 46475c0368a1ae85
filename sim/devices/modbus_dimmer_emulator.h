// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus RGB(W) dimmer driven by a register map (firmware_iface/modbus_map.h, loaded from
// configs/devices/*.toml): Wiren Board style G,R,B,W with a fade register, LEDSC style R,G,B,W
// with a transition register and live-mode latch, or any map of the same shape. The map only
// says where things are; the register semantics (staging, latching, fading, exceptions) are
// written here from devices.md §6.1, independently of the firmware encoders.
//
// Latch semantics:
//  - map.latch with `arm`: a mode register (LEDSC live mode). While it holds `arm` colour writes
//    are staged; writing `value` applies the staged colour and, while it stays `value`, later
//    colour writes apply at once. Power-on state: armed (staged).
//  - map.latch without `arm`: a commit register (Edutainer lamp). Colour writes are always staged;
//    writing `value` applies them; the register reads 0 again.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/modbus_map.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

struct ModbusDimmerOptions {
  Response response = Response::linear;  // Response::gamma22 models the WB "log curve"
  /// Further holding registers the unit answers as plain storage (address -> power-on value),
  /// e.g. WB 9 PWM frequency, LEDSC 6 PWM cycle.
  std::map<std::uint16_t, std::uint16_t> extra_holding;
  /// Power-on value of the fade register (else its minimum), e.g. WB register 13 = 100.
  std::optional<std::uint16_t> fade_default;
  bool accept_fc06 = true;
  /// Visitor buttons: discrete inputs and coils 0..buttons-1 (released at power-on). A test
  /// presses a discrete input with set_discrete_input(); a master presses a coil with FC05.
  std::uint16_t buttons = 1;
};

class ModbusDimmerEmulator final : public ModbusDevice {
 public:
  /// @param[in] map    a validated register map (copied)
  /// @param[in] clock  time base for fades (must outlive the emulator)
  ModbusDimmerEmulator(fw::modbus::ModbusMap map, const Clock& clock, ModbusDimmerOptions options = {});

  [[nodiscard]] ModbusException read_registers(RegisterTable table, std::uint16_t address, std::uint16_t count,
                                               Registers& out) override;
  [[nodiscard]] ModbusException write_registers(std::uint16_t address, std::span<const std::uint16_t> values,
                                                bool single) override;
  [[nodiscard]] ModbusException read_bits(BitTable table, std::uint16_t address, std::uint16_t count,
                                          Bits& out) override;
  [[nodiscard]] ModbusException write_coils(std::uint16_t address, const Bits& values) override;
  [[nodiscard]] std::uint16_t table_size(RegisterTable table) const override;

  [[nodiscard]] ModbusException set_discrete_input(std::uint16_t address, bool on) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "modbus dimmer emulator (" + map_.name + ")"; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// True while a device-side fade is running at `t`.
  [[nodiscard]] bool fading_at(ClockTime t) const { return output_.fading_at(t); }
  /// The drive levels being shown at `t` (r, g, b, w in 0..1 of the map's scale).
  [[nodiscard]] Levels levels_at(ClockTime t) const { return output_.at(t); }
  [[nodiscard]] std::uint16_t holding(std::uint16_t address) const { return holding_.at(address); }
  [[nodiscard]] const fw::modbus::ModbusMap& map() const { return map_; }

 private:
  void apply(ClockTime now);
  [[nodiscard]] std::optional<std::size_t> channel_index(std::uint16_t address) const;

  fw::modbus::ModbusMap map_;
  const Clock& clock_;
  ModbusDimmerOptions options_;
  std::map<std::uint16_t, std::uint16_t> holding_;
  std::map<std::uint16_t, std::uint16_t> input_;
  std::vector<bool> coils_;
  std::vector<bool> discrete_;
  Fade output_;
};

/// Maps written from devices.md §6.1 by hand (not parsed from configs/): the reference the
/// emulator tests use and the cross-check for the TOML files.
[[nodiscard]] fw::modbus::ModbusMap wirenboard_mrgbw_map();
[[nodiscard]] fw::modbus::ModbusMap ledsc_rgbw_map();

}  // namespace ae::sim
