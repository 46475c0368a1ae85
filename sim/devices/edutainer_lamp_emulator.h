// SPDX-License-Identifier: GPL-2.0-or-later
// The Edutainer lamp (our open maker-lamp protocol), emulated behind HidLink and behind the
// Modbus slave. Both front ends share one lamp model: 16-bit R, G, B, W drive levels with a
// linear device fade, external / internal mode, a watchdog that fades to a safe colour when the
// host stops writing, and the status block. The byte and register layouts are parsed here from
// the layout table at the top of firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h
// (HID fields little-endian; Modbus one field per register), not with its decoders.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

struct EdutainerLampOptions {
  std::array<std::uint8_t, 3> firmware{1, 0, 0};  // major, minor, patch
  std::uint8_t channel_mask = 0x0F;               // bit 0 R, 1 G, 2 B, 3 W
  Levels internal{};                              // what internal mode shows (its own behaviour)
  std::string serial = "EL0001";
};

/// The lamp itself, transport-free.
class EdutainerLampModel {
 public:
  struct Snapshot {
    std::uint8_t mode = 0;
    std::uint8_t status_bits = 0;
    std::uint16_t fault_bits = 0;
    std::array<std::uint16_t, 4> levels{};  // shown now, mid-fade included
    std::uint16_t watchdog_left = 0;        // 100 ms units
  };
  static constexpr std::uint8_t kFading = 1U << 0, kArmed = 1U << 1, kExpired = 1U << 2, kPowerOn = 1U << 3;
  static constexpr std::uint16_t kBadRequest = 1U << 4;

  EdutainerLampModel(const Clock& clock, EdutainerLampOptions options);
  void power_on();
  /// Show `levels` (0..65535) after a fade of `fade_ms`; mode 0 external, 1 internal.
  void set_levels(const std::array<std::uint16_t, 4>& levels, std::uint16_t fade_ms, std::uint8_t mode);
  /// Arm (timeout in 100 ms units, 0 = off) with the safe colour and its fade; restarts the countdown.
  void set_watchdog(std::uint16_t timeout_100ms, const std::array<std::uint16_t, 4>& safe, std::uint16_t safe_fade_ms);
  void bad_request() { faults_ |= kBadRequest; }
  [[nodiscard]] Snapshot snapshot(ClockTime t) const;
  [[nodiscard]] Levels shown_at(ClockTime t) const;
  [[nodiscard]] LightState light_at(ClockTime t) const;
  [[nodiscard]] const EdutainerLampOptions& options() const { return options_; }

 private:
  void settle(ClockTime now);
  [[nodiscard]] bool expiring_at(ClockTime t) const { return timeout_ > ClockTime{0} && !expired_ && t >= fed_ + timeout_; }

  const Clock& clock_;
  EdutainerLampOptions options_;
  Fade host_;  // what external mode shows (becomes the safe fade once the watchdog fires)
  std::uint8_t mode_ = 0;
  bool power_on_ = true;
  bool expired_ = false;
  std::uint16_t faults_ = 0;
  ClockTime timeout_{0};
  ClockTime fed_{0};
  Levels safe_{};
  ClockTime safe_fade_{0};
};

class EdutainerLampEmulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kSetLevelsSize = 12, kWatchdogSize = 13, kStatusSize = 21;

  explicit EdutainerLampEmulator(const Clock& clock, EdutainerLampOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "edutainer lamp emulator " + model_.options().serial; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }
  [[nodiscard]] const EdutainerLampModel& model() const { return model_; }

 private:
  const Clock& clock_;
  PlugState plug_;
  EdutainerLampModel model_;
};

/// Holding 0-3 R G B W, 4 fade ms, 5 mode, 6 commit (write 1, reads 0), 7 watchdog (100 ms),
/// 8-11 safe R G B W, 12 safe fade ms; input 0-11 status, 100-102 "AELAMP".
class EdutainerLampModbusEmulator final : public ModbusDevice {
 public:
  explicit EdutainerLampModbusEmulator(const Clock& clock, EdutainerLampOptions options = {});

  [[nodiscard]] ModbusException read_registers(RegisterTable table, std::uint16_t address, std::uint16_t count,
                                               Registers& out) override;
  [[nodiscard]] ModbusException write_registers(std::uint16_t address, std::span<const std::uint16_t> values,
                                                bool single) override;
  [[nodiscard]] std::uint16_t table_size(RegisterTable table) const override { return table == RegisterTable::holding ? 13 : 103; }

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "edutainer lamp modbus emulator " + model_.options().serial; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }
  [[nodiscard]] const EdutainerLampModel& model() const { return model_; }

 private:
  const Clock& clock_;
  EdutainerLampModel model_;
  std::array<std::uint16_t, 13> holding_{};
};

}  // namespace ae::sim
