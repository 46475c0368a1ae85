// SPDX-License-Identifier: GPL-2.0-or-later
// A sampled spectrum (transmission, reflectance or spectral power) and the few generators the
// simulator needs: Gaussian LEDs, a blackbody lamp, ideal block filters, products of spectra.
#pragma once

#include <string>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::optics {

/// Values sampled at strictly increasing wavelengths.
struct Spectrum {
  std::vector<double> nm;     ///< wavelengths in nm, strictly increasing, at least one
  std::vector<double> value;  ///< one value per wavelength (fraction 0–1, or relative power)

  /// Linear interpolation; outside the sampled range the nearest end value (a filter measured
  /// from 405 nm is taken to transmit at 400 nm what it does at 405 nm). Empty spectrum → 0.
  [[nodiscard]] double at(double wavelength_nm) const;
};

/// Checks that nm is strictly increasing, non-empty, and the sizes match.
[[nodiscard]] Status validate(const Spectrum& s);

/// Wavelength grid from..to (inclusive) in steps of step_nm.
[[nodiscard]] std::vector<double> wavelength_grid(double from_nm, double to_nm, double step_nm);

/// The product a(λ)·b(λ), sampled on `grid`.
[[nodiscard]] Spectrum multiply(const Spectrum& a, const Spectrum& b, const std::vector<double>& grid);

/// A Gaussian LED: peak wavelength and full width at half maximum in nm, peak value 1, sampled
/// 380–780 nm every 1 nm (color.md §6: a Gaussian is close enough to Ohno's LED model).
[[nodiscard]] Spectrum gaussian_led(double peak_nm, double fwhm_nm);

/// Planck's law for a lamp of the given colour temperature (K), normalised to 1 at 560 nm,
/// 380–780 nm every 5 nm (the "3200 K" rows of color.md §2).
[[nodiscard]] Spectrum blackbody(double kelvin);

/// An ideal block filter: 1 in [from_nm, to_nm), 0 elsewhere, sampled 380–780 nm every 1 nm
/// (the block-dye model's red = 600–700 nm, green = 500–600 nm, blue = 400–500 nm).
[[nodiscard]] Spectrum block_filter(double from_nm, double to_nm);

}  // namespace ae::optics
