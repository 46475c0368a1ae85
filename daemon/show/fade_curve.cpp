// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/fade_curve.h"

#include <cmath>

namespace ae::show {

std::uint16_t drive_of(double perceptual) {
  if (!(perceptual > 0.0)) return 0;  // NaN and <= 0: off, exactly
  if (perceptual >= 1.0) return fw::kLevelMax;
  return static_cast<std::uint16_t>(std::lround(std::pow(perceptual, kFadeGamma) * fw::kLevelMax));
}

fw::Rgbw16 drive_of(const std::array<double, 3>& p) { return {drive_of(p[0]), drive_of(p[1]), drive_of(p[2]), 0}; }

}  // namespace ae::show
