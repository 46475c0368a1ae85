// SPDX-License-Identifier: GPL-2.0-or-later
// The lights a print is made for and judged under: one light per primary (red reveals cyan,
// green magenta, blue yellow). A compensated separation holds only for the set it was computed
// for, so every verdict and every sheet names its set.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/light.h"

namespace ae::optics {

/// What a calibration fitted beyond the eight primaries, for one light (an ink file's optional keys).
struct InkFit {
  /// Yule–Nielsen n fitted for this light (1 = plain Neugebauer).
  std::optional<double> yule_nielsen_n;
  /// Tone value increase of C, M, Y at 50 % nominal (0.12 = a 50 % patch prints as 62 %).
  std::optional<std::array<double, 3>> tvi_at_50;

  friend bool operator==(const InkFit&, const InkFit&) = default;
};

struct LightSet {
  /// How the set was asked for: "led", "gel", "ideal", a device family ("blink1") or a file name.
  std::string name;
  /// For the legend and the report: "LEDs (630, 525, 460 nm)".
  std::string label;
  /// "red", "green", "blue" → the light playing that primary (its `reveals` equals the key).
  std::map<std::string, Light> by_primary;
  /// Fitted dot gain per primary, where a calibration gave it (ink files); absent for built-ins.
  std::map<std::string, InkFit> fit_by_primary;
  /// Where the set's primaries come from ("color.md §2", "edutainer calibrate: 3 photos, ...").
  std::string provenance;

  /// The lights' names in red, green, blue order (those present).
  [[nodiscard]] std::vector<std::string> light_names() const;
};

/// Names of the built-in sets, in a stable order: "led", "gel", "ideal".
[[nodiscard]] const std::vector<std::string>& builtin_light_set_names();

/// A built-in set with color.md §2 primaries: "led" (red-led, green-led, blue-led: the product's
/// lamps), "gel" (Lee 106, 139, 119 over D50), "ideal" (block filters; judge these with the ideal
/// model). Unknown names: an invalid_input error listing the known ones.
[[nodiscard]] Result<LightSet> builtin_light_set(std::string_view name);

/// A set from named lights (light_by_name), one per primary; `name` and `label` as given.
[[nodiscard]] Result<LightSet> light_set_from_names(std::string name, std::string label,
                                                    const std::vector<std::string>& light_names);

}  // namespace ae::optics
