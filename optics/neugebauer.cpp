// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/neugebauer.h"

#include <cmath>

namespace ae::optics {

double neugebauer_mix(const Primaries& luminance, double c, double m, double y, double yule_nielsen_n) {
  const auto w = demichel(c, m, y);
  double sum = 0.0;
  if (yule_nielsen_n == 1.0) {
    for (std::size_t i = 0; i < kPrimaryCount; ++i) sum += w[i] * luminance[i];
    return sum;
  }
  for (std::size_t i = 0; i < kPrimaryCount; ++i) sum += w[i] * std::pow(luminance[i], 1.0 / yule_nielsen_n);
  return std::pow(sum, yule_nielsen_n);
}

}  // namespace ae::optics
