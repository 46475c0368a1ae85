// SPDX-License-Identifier: GPL-2.0-or-later
// Colour value types shared by every device family and by the device model in controller/.
//
// Rgbw16 is the uniform colour the device model speaks: four drive levels, 0 = off, 65535 = full,
// proportional to PWM duty (linear light). Each family converts it to its native range (0-255,
// 0-100 %, 0-PWM cycle) with scale_level(). Gamma is a separate, explicit step (apply_gamma).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ae::fw {

/// An 8-bit colour as most USB lights take it (0-255 per channel, or 0-100 for percent devices).
struct Rgb8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

/// The device model's colour: 16-bit drive level per channel, 0 = off, kLevelMax = full.
struct Rgbw16 {
  std::uint16_t r = 0;
  std::uint16_t g = 0;
  std::uint16_t b = 0;
  std::uint16_t w = 0;
  friend bool operator==(const Rgbw16&, const Rgbw16&) = default;
};

inline constexpr std::uint16_t kLevelMax = 65535;

/// A 16-bit level in a device range 0..`max`, rounded to nearest. 0 stays exactly 0 and
/// kLevelMax becomes exactly `max` (reveal purity: unused channels must stay 0).
/// @param[in] level  0..65535
/// @param[in] max    the device's full-scale value (255, 100, 1000, 65535 ...), >= 1
[[nodiscard]] constexpr std::uint32_t scale_level(std::uint16_t level, std::uint32_t max) {
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(level) * max + kLevelMax / 2) / kLevelMax);
}

/// The inverse of scale_level: a device value 0..`max` back to 0..65535 (values above `max` clamp).
[[nodiscard]] constexpr std::uint16_t unscale_level(std::uint32_t value, std::uint32_t max) {
  if (max == 0) return 0;
  const std::uint64_t v = std::min<std::uint64_t>(value, max);
  return static_cast<std::uint16_t>((v * kLevelMax + max / 2) / max);
}

/// 8-bit value <-> 16-bit level (x * 257 is exact both ways for the 256 8-bit values).
[[nodiscard]] constexpr std::uint16_t level_from_u8(std::uint8_t v) { return static_cast<std::uint16_t>(v * 257U); }
[[nodiscard]] constexpr std::uint8_t u8_from_level(std::uint16_t level) {
  return static_cast<std::uint8_t>(scale_level(level, 255));
}

/// Rgb8 (0-255) -> Rgbw16 with w = 0.
[[nodiscard]] constexpr Rgbw16 to_rgbw16(Rgb8 c) {
  return {level_from_u8(c.r), level_from_u8(c.g), level_from_u8(c.b), 0};
}

/// Rgbw16 -> Rgb8 in 0..`max` per channel (255 for most lights, 100 for Kuando/Delcom percent).
/// The white channel is dropped: call fold_white() first for lamps without a white LED.
[[nodiscard]] constexpr Rgb8 to_rgb8(Rgbw16 c, std::uint8_t max = 255) {
  return {static_cast<std::uint8_t>(scale_level(c.r, max)), static_cast<std::uint8_t>(scale_level(c.g, max)),
          static_cast<std::uint8_t>(scale_level(c.b, max))};
}

/// For RGB-only lamps: add the white level to R, G and B (saturating) and set w = 0.
[[nodiscard]] constexpr Rgbw16 fold_white(Rgbw16 c) {
  const auto add = [](std::uint16_t a, std::uint16_t b) {
    return static_cast<std::uint16_t>(std::min<std::uint32_t>(std::uint32_t{a} + b, kLevelMax));
  };
  return {add(c.r, c.w), add(c.g, c.w), add(c.b, c.w), 0};
}

/// A perceptual level (what a show file says) to a PWM duty: duty = max * (level / max)^gamma.
/// 0 and kLevelMax are fixed points. @param[in] gamma  > 0, typically 2.2 (1.0 = identity)
[[nodiscard]] inline std::uint16_t apply_gamma(std::uint16_t level, double gamma) {
  if (level == 0 || level == kLevelMax || gamma == 1.0 || !(gamma > 0.0)) return level;
  const double x = static_cast<double>(level) / kLevelMax;
  return static_cast<std::uint16_t>(std::lround(std::pow(x, gamma) * kLevelMax));
}

/// The inverse of apply_gamma: a PWM duty back to a perceptual level.
[[nodiscard]] inline std::uint16_t remove_gamma(std::uint16_t duty, double gamma) {
  if (duty == 0 || duty == kLevelMax || gamma == 1.0 || !(gamma > 0.0)) return duty;
  const double x = static_cast<double>(duty) / kLevelMax;
  return static_cast<std::uint16_t>(std::lround(std::pow(x, 1.0 / gamma) * kLevelMax));
}

/// apply_gamma on all four channels.
[[nodiscard]] inline Rgbw16 apply_gamma(Rgbw16 c, double gamma) {
  return {apply_gamma(c.r, gamma), apply_gamma(c.g, gamma), apply_gamma(c.b, gamma), apply_gamma(c.w, gamma)};
}

/// remove_gamma on all four channels.
[[nodiscard]] inline Rgbw16 remove_gamma(Rgbw16 c, double gamma) {
  return {remove_gamma(c.r, gamma), remove_gamma(c.g, gamma), remove_gamma(c.b, gamma), remove_gamma(c.w, gamma)};
}

}  // namespace ae::fw
