// SPDX-License-Identifier: GPL-2.0-or-later
// Test inks that need no data files: block-dye reflectances on a flat white paper.
#pragma once

#include <string_view>

#include "optics/spectra.h"

namespace ae::optics::test {

/// C absorbs 600–700 nm, M 500–600, Y 400–500.
inline InkSpectra block_dye_inks() {
  InkSpectra inks;
  inks.source = "block dyes";
  const auto grid = wavelength_grid(400, 700, 5);
  for (std::size_t p = 0; p < kPrimaryCount; ++p) {
    const std::string_view n = primary_name(static_cast<Primary>(p));
    const bool c = n.find('C') != std::string_view::npos, m = n.find('M') != std::string_view::npos,
               y = n.find('Y') != std::string_view::npos;
    Spectrum s;
    s.nm = grid;
    for (double l : grid) {
      const bool absorbed = (c && l >= 600) || (m && l >= 500 && l < 600) || (y && l < 500);
      s.value.push_back(absorbed ? 0.0 : 1.0);
    }
    inks.reflectance[p] = s;
  }
  return inks;
}

}  // namespace ae::optics::test
