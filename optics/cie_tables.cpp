// SPDX-License-Identifier: GPL-2.0-or-later
// CIE tables the spectral model needs, 380–780 nm every 5 nm. Values are the CIE 015:2018
// tables as shipped by Debian's colord-data 1.4.6 (/usr/share/colord/cmf/CIE1931-2deg-XYZ.cmf,
// the ȳ row; /usr/share/colord/illuminant/CIE-D50.sp, D50 relative SPD ÷ 100). Embedded so the
// simulator does not need that package at run time.
#include "optics/cie_tables.h"

#include <array>

namespace ae::optics {

namespace {

// CIE 1931 2° colour-matching function ȳ(λ) (= photopic V(λ)), 380, 385, ..., 780 nm.
constexpr std::array<double, 81> kY1931 = {{
    0.000039, 0.000064, 0.00012, 0.000217, 0.000396, 0.00064, 0.00121, 0.00218,
    0.004, 0.0073, 0.0116, 0.01684, 0.023, 0.0298, 0.038, 0.048,
    0.06, 0.0739, 0.09098, 0.1126, 0.13902, 0.1693, 0.20802, 0.2586,
    0.323, 0.4073, 0.503, 0.6082, 0.71, 0.7932, 0.862, 0.9148501,
    0.954, 0.9803, 0.9949501, 1.0, 0.995, 0.9786, 0.952, 0.9154,
    0.87, 0.8163, 0.757, 0.6949, 0.631, 0.5668, 0.503, 0.4412,
    0.381, 0.321, 0.265, 0.217, 0.175, 0.1382, 0.107, 0.0816,
    0.061, 0.04458, 0.032, 0.0232, 0.017, 0.01192, 0.00821, 0.005723,
    0.004102, 0.002929, 0.002091, 0.001484, 0.001047, 0.00074, 0.00052, 0.0003611,
    0.0002492, 0.0001719, 0.00012, 0.0000848, 0.00006, 0.0000424, 0.00003, 0.0000212,
    0.00001499,
}};

// CIE standard illuminant D50, relative spectral power ÷ 100, 380, 385, ..., 780 nm.
constexpr std::array<double, 81> kD50 = {{
    0.245, 0.272, 0.298, 0.396, 0.493, 0.529, 0.565, 0.583,
    0.6, 0.589, 0.578, 0.663, 0.748, 0.81, 0.872, 0.889,
    0.906, 0.91, 0.914, 0.933, 0.952, 0.936, 0.92, 0.939,
    0.957, 0.962, 0.966, 0.969, 0.971, 0.996, 1.021, 1.015,
    1.008, 1.016, 1.023, 1.012, 1.0, 0.989, 0.977, 0.983,
    0.989, 0.962, 0.935, 0.956, 0.977, 0.985, 0.993, 0.992,
    0.99, 0.974, 0.957, 0.973, 0.988, 0.973, 0.957, 0.97,
    0.982, 1.006, 1.03, 1.011, 0.991, 0.933, 0.874, 0.895,
    0.916, 0.923, 0.929, 0.849, 0.768, 0.817, 0.866, 0.896,
    0.926, 0.854, 0.782, 0.68, 0.577, 0.703, 0.829, 0.806,
    0.783,
}};

Spectrum from_table(const std::array<double, 81>& table) {
  Spectrum s;
  s.nm = wavelength_grid(380, 780, 5);
  s.value.assign(table.begin(), table.end());
  return s;
}

}  // namespace

const Spectrum& cie1931_y() {
  static const Spectrum s = from_table(kY1931);
  return s;
}

const Spectrum& cie_d50() {
  static const Spectrum s = from_table(kD50);
  return s;
}

}  // namespace ae::optics
