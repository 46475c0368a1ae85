// SPDX-License-Identifier: GPL-2.0-or-later
// The calibration's result as an optics ink file (optics/ink_file.h: what `lights = FILE` reads).
#pragma once

#include <string>
#include <vector>

#include "optics/light_set.h"
#include "pipeline/calibration/fit.h"

namespace ae::calibration {

/// The light names a calibration gives its lights: "calibrated-red", "calibrated-green", ...
[[nodiscard]] std::string calibrated_light_name(const std::string& reveals);

/// The fitted lights as a light set: each light's primaries (to 0.0001) and Yule–Nielsen n (0.01); the tone value
/// increase of C (measured under red), M (green) and Y (blue) for every light when all three
/// lights were calibrated (a printer's dot gain does not depend on the light it is seen under).
/// @param[in] name  the set's name (the ink file's stem, e.g. "inks")
[[nodiscard]] optics::LightSet calibrated_light_set(const std::vector<FittedLight>& lights, const std::string& name);

/// optics::format_ink_file of calibrated_light_set, with a provenance naming the photos.
[[nodiscard]] std::string format_calibration(const std::vector<FittedLight>& lights, const std::string& name);

}  // namespace ae::calibration
