// SPDX-License-Identifier: GPL-2.0-or-later
// What a lamp's LEDs emit, as data from configs/devices (the catalogue's [emission.FAMILY]
// tables, a Modbus map's [emission]): per channel a peak and FWHM, or one spectrum file for all
// channels, and the response curve. Parsed by common/config/devices; optics turns it into a
// LampEmission (optics/lamp_light.h). Standard library only: nothing here reads a file.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace ae::fw {

/// One channel's emission as a narrow-band LED: a Gaussian of this peak and width.
struct LedPeak {
  double peak_nm = 0;  ///< wavelength of maximum emission, 360–830 nm
  double fwhm_nm = 0;  ///< full width at half maximum, 1–150 nm
  double power = 1.0;  ///< relative spectral power at the peak at full drive (mixing channels)
  friend bool operator==(const LedPeak&, const LedPeak&) = default;
};

struct LedEmission {
  /// r, g, b, w (fw::Rgbw16 order); nullopt = the lamp has no such LED, or its spectrum comes
  /// from `spectrum_file`.
  std::array<std::optional<LedPeak>, 4> channels;
  /// A CSV (header "nm,red,green,blue[,white]", spectral power at full drive) instead of peaks;
  /// an absolute path once parsed (the file names it relative to itself). Empty: use `channels`.
  std::string spectrum_file;
  /// Response curve of the device model's levels: power = (level / 65535)^gamma (1 = linear).
  double gamma = 1.0;
  /// Where the numbers come from: a datasheet, or "typical, not measured".
  std::string source;
  int line = 0;  ///< where the table starts in its file
  friend bool operator==(const LedEmission&, const LedEmission&) = default;
};

}  // namespace ae::fw
