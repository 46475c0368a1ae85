// SPDX-License-Identifier: GPL-2.0-or-later
// The range of a numeric setting and the one check of a number against it (finite, inside), used
// by the config reader and by whoever checks the same settings from flags.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

namespace ae::config {

/// Inclusive range of a numeric key.
struct Range {
  double min;
  double max;
};

/// Why `v` is not a finite number inside `range` ("nan is not a number: ...", "-10 is out of
/// range: must be between 0 and 100"), or nothing when it is.
[[nodiscard]] inline std::optional<std::string> range_problem(double v, Range range) {
  if (std::isnan(v)) return std::string{"nan is not a number: give a finite value"};
  if (std::isinf(v)) return fmt::format("{} is not finite: give a finite value", v > 0 ? "inf" : "-inf");
  if (v < range.min || v > range.max)
    return fmt::format("{} is out of range: must be between {} and {}", v, range.min, range.max);
  return std::nullopt;
}

}  // namespace ae::config
