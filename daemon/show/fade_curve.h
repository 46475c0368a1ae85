// SPDX-License-Identifier: GPL-2.0-or-later
// The perceptual fade curve: a show's levels (0..255, and fades between them) are perceptual;
// drive is linear light. Fades interpolate the perceptual value in double and map it with gamma
// 2.2 into 16 bits (well over 12 bits of resolution). 0 maps to exactly 0 and 255 to 65535, so
// a steady R, G or B step never leaks into the other channels.
#pragma once

#include <array>
#include <cstdint>

#include "firmware_iface/colour.h"

namespace ae::show {

inline constexpr double kFadeGamma = 2.2;

/// perceptual 0..1 -> drive 0..65535 (clamped; exact at 0 and 1).
[[nodiscard]] std::uint16_t drive_of(double perceptual);
/// A perceptual colour (0..1 per channel) as drive levels, w = 0.
[[nodiscard]] fw::Rgbw16 drive_of(const std::array<double, 3>& perceptual);

}  // namespace ae::show
