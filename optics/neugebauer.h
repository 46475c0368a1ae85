// SPDX-License-Identifier: GPL-2.0-or-later
// The eight Neugebauer primaries of a CMY print and the Demichel weights that mix them for
// fractional coverages (Hersch & Hébert 2015, color.md §4 "Dot gain"): solids come out exactly as
// measured, midtones interpolate between the measured overprints.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace ae::optics {

/// Index order of the primaries, as in color.md §2 after bare paper.
enum class Primary : std::size_t { paper, c, m, y, my, cy, cm, cmy };
inline constexpr std::size_t kPrimaryCount = 8;

/// Relative luminance (paper = 1) of each primary under one light, in `Primary` order.
using Primaries = std::array<double, kPrimaryCount>;

/// Column names as in the spectra CSV and color.md: "paper", "C", "M", "Y", "MY", "CY", "CM", "CMY".
[[nodiscard]] constexpr std::string_view primary_name(Primary p) {
  constexpr std::array<std::string_view, kPrimaryCount> names = {"paper", "C", "M", "Y", "MY", "CY", "CM", "CMY"};
  return names[static_cast<std::size_t>(p)];
}

/// Demichel weights for coverages c, m, y in [0, 1] (statistically independent dot placement);
/// they sum to 1. Order as `Primary`.
[[nodiscard]] constexpr std::array<double, kPrimaryCount> demichel(double c, double m, double y) {
  const double c0 = 1 - c, m0 = 1 - m, y0 = 1 - y;
  return {c0 * m0 * y0, c * m0 * y0, c0 * m * y0, c0 * m0 * y, c0 * m * y, c * m0 * y, c * m * y0, c * m * y};
}

/// Neugebauer mix of the primaries' luminances: Σ wᵢ Lᵢ (n = 1), or the Yule–Nielsen form
/// (Σ wᵢ Lᵢ^{1/n})^n for a fitted n (1.5–3 on paper; color.md §4). Solids are exact for any n.
[[nodiscard]] double neugebauer_mix(const Primaries& luminance, double c, double m, double y, double yule_nielsen_n = 1.0);

}  // namespace ae::optics
