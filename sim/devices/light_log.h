// SPDX-License-Identifier: GPL-2.0-or-later
// The light-state log: JSON lines `{"t": seconds, "r": .., "g": .., "b": .., "w": ..}` written on
// every change and, while the light keeps changing (a fade), at most once per `interval`, so
// tests and people can see what a light did over time.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "firmware_iface/core/result.h"
#include "common/clock/clock.h"
#include "sim/devices/light_state.h"

namespace ae::sim {

/// One log line (no trailing newline), values with 6 decimals, t with 3.
[[nodiscard]] std::string json_line(ClockTime t, const LightState& s);

class LightLogger {
 public:
  /// @param[in] out       open stream (not owned); nullptr = log nothing
  /// @param[in] interval  minimum time between two lines while the light changes continuously
  /// @param[in] where     what errors call the stream ("light.jsonl", "stdout")
  LightLogger(std::FILE* out, ClockTime interval, std::string where = "the light log")
      : out_{out}, interval_{interval}, where_{std::move(where)} {}

  /// Record the light at `t`. Writes a line when it differs from the last line written and
  /// either the light had been steady (a sample after the last line showed no change: a new
  /// change starts, logged at once) or `interval` has passed since the last line (a fade in
  /// progress). `force` always writes (start and end of a run). A line that cannot be written
  /// whole (a full disk, a closed stdout) is an I/O error naming the stream.
  [[nodiscard]] Status sample(ClockTime t, const LightState& s, bool force = false);
  [[nodiscard]] int lines() const { return lines_; }

 private:
  std::FILE* out_;
  ClockTime interval_;
  std::string where_;
  std::optional<LightState> last_written_;
  bool steady_ = false;  // a sample after the last line matched it
  ClockTime last_time_{0};
  int lines_ = 0;
};

}  // namespace ae::sim
