// SPDX-License-Identifier: GPL-2.0-or-later
// Built-in CIE data: the luminance weighting ȳ and the D50 daylight illuminant (5 nm, 380–780 nm).
#pragma once

#include "optics/spectrum.h"

namespace ae::optics {

/// CIE 1931 2° ȳ(λ), peak 1.0 at 555 nm.
[[nodiscard]] const Spectrum& cie1931_y();

/// CIE illuminant D50, relative spectral power (1.0 at 560 nm).
[[nodiscard]] const Spectrum& cie_d50();

}  // namespace ae::optics
