// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful Kuando (Plenom) Busylight UC Alpha / Omega behind HidLink (devices.md §3.4): one
// 64-byte output report without id (hidapi buffer 00 + 64) holding seven 8-byte steps, a footer
// `sens timeout trigger FF FF FF` and a 16-bit big-endian sum of bytes 0..61. The emulator runs
// the step program (jump steps with colour in PWM percent 0..100 and on/off times in 0.1 s) and
// goes dark when no report arrives within the keep-alive timeout.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct KuandoOptions {
  /// Timeout before any keep-alive step set one (the reference gives none; unverified).
  ClockTime default_keepalive = std::chrono::seconds{30};
  std::string model = "UC Omega";
};

class KuandoEmulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kReportSize = 64;
  static constexpr std::size_t kSteps = 7;

  struct Step {
    std::uint8_t opcode = 0;  // 1 jump, 2 reset, 4 bootloader, 8 keep-alive, 0 none
    std::uint8_t param = 0;   // jump target step / keep-alive seconds
    std::uint8_t repeat = 0;
    std::uint8_t r = 0, g = 0, b = 0;  // percent
    std::uint8_t on = 0, off = 0;      // 0.1 s
    std::uint8_t flags = 0;
  };

  explicit KuandoEmulator(const Clock& clock, KuandoOptions options = {});

  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "kuando " + options_.model + " emulator"; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// The keep-alive timeout now in force and when it runs out.
  [[nodiscard]] ClockTime keepalive_timeout() const { return timeout_; }
  [[nodiscard]] ClockTime dark_after() const { return last_report_ + timeout_; }
  /// The step currently shown (its colour) at `t`, or none when dark.
  [[nodiscard]] std::optional<Step> step_at(ClockTime t) const;
  [[nodiscard]] std::uint8_t sensitivity() const { return footer_[0]; }

 private:
  const Clock& clock_;
  KuandoOptions options_;
  PlugState plug_;
  std::array<Step, kSteps> program_{};
  std::optional<std::size_t> entry_;  // first jump step of the running program
  ClockTime program_start_{0};
  ClockTime last_report_{0};
  ClockTime timeout_{0};
  std::array<std::uint8_t, 3> footer_{};
};

}  // namespace ae::sim
