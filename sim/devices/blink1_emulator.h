// SPDX-License-Identifier: GPL-2.0-or-later
// A stateful ThingM blink(1) mk2+ behind HidLink (devices.md §3.1): feature report id 1, nine-byte
// hidapi buffers, firmware fades in 10 ms units, pattern memory and playback, and the server-tickle
// watchdog that plays a pattern (our default pattern memory is dark: the safe state) when the host
// stops tickling. Parsing is written here from devices.md, independently of the firmware encoders.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "firmware_iface/link/hid_link.h"
#include "sim/devices/fade.h"

namespace ae::sim {

struct Blink1Options {
  int leds = 2;                       // mk2+ has two LEDs (top = 1, bottom = 2)
  std::string serial = "3000ab12";    // first hex digit 3 = mk3
  std::uint16_t version = 204;        // firmware version, answered to 'v' as ASCII digits
  std::size_t pattern_slots = 32;     // 12 on mk1
  Response response = Response::linear;
};

class Blink1Emulator final : public HidLink, public EmulatedDevice {
 public:
  static constexpr std::size_t kReportSize = 9;  // id + command + 6 arguments + spare

  struct PatternLine {
    std::uint8_t r = 0, g = 0, b = 0;
    std::uint16_t time_10ms = 0;  // fade time of the line
    std::uint8_t led = 0;         // 0 = all LEDs
    friend bool operator==(const PatternLine&, const PatternLine&) = default;
  };

  /// @param[in] clock  time base (must outlive the emulator)
  explicit Blink1Emulator(const Clock& clock, Blink1Options options = {});

  // HidLink: blink(1) takes feature reports only; an output report is an error.
  [[nodiscard]] Status send_feature(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override;
  [[nodiscard]] Status send_output(std::span<const std::uint8_t> report) override;
  [[nodiscard]] Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override;

  // EmulatedDevice
  [[nodiscard]] LightState light_at(ClockTime t) const override;
  [[nodiscard]] std::string name() const override { return "blink1 emulator " + options_.serial; }
  void unplug() override { plug_.unplug(); }
  void replug() override;
  [[nodiscard]] bool plugged() const override { return plug_.plugged(); }

  /// 8-bit colour of LED `led` (0-based) at `t`, as the firmware would report it.
  [[nodiscard]] std::array<std::uint8_t, 3> rgb_at(std::size_t led, ClockTime t) const;
  /// Drive levels of every LED at `t`.
  [[nodiscard]] std::vector<Levels> levels_at(ClockTime t) const;
  [[nodiscard]] bool watchdog_armed() const { return watchdog_.has_value(); }
  /// True once the watchdog has fired and the fallback pattern is playing.
  [[nodiscard]] bool watchdog_fired_at(ClockTime t) const { return watchdog_ && t >= watchdog_->deadline; }
  [[nodiscard]] bool playing_at(ClockTime t) const;
  [[nodiscard]] const std::vector<PatternLine>& pattern() const { return pattern_; }

 private:
  struct Play {
    ClockTime start{0};
    std::size_t first = 0, last = 0;
    std::uint8_t count = 0;          // loops; 0 = forever
    std::vector<Levels> start_levels;
  };
  struct Watchdog {
    ClockTime deadline{0};
    bool stay_lit = false;
    std::uint8_t first = 0, last = 0;
  };

  [[nodiscard]] Status handle(std::span<const std::uint8_t> r, ClockTime now);
  void settle(ClockTime now);  // turn an expired watchdog into pattern playback
  void stop_play(ClockTime now);
  [[nodiscard]] std::vector<Levels> play_levels(const Play& p, ClockTime t) const;
  [[nodiscard]] std::optional<Play> effective_play(ClockTime t) const;

  const Clock& clock_;
  Blink1Options options_;
  PlugState plug_;
  std::vector<Fade> leds_;
  std::vector<PatternLine> pattern_;
  std::optional<Play> play_;
  std::optional<Watchdog> watchdog_;
  std::uint16_t last_fade_10ms_ = 0;
  std::uint8_t pattern_led_ = 0;       // set with 'l', used by the next 'P'
  std::array<std::uint8_t, 4> startup_{};  // mode start end count ('B' / 'b')
  Bytes reply_;
};

}  // namespace ae::sim
