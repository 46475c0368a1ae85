// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/spectrum.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ae::optics {

double Spectrum::at(double wavelength_nm) const {
  if (nm.empty() || value.size() != nm.size()) return 0.0;
  if (wavelength_nm <= nm.front()) return value.front();
  if (wavelength_nm >= nm.back()) return value.back();
  const auto upper = std::upper_bound(nm.begin(), nm.end(), wavelength_nm);
  const auto i = static_cast<std::size_t>(upper - nm.begin());  // nm[i-1] <= λ < nm[i]
  const double t = (wavelength_nm - nm[i - 1]) / (nm[i] - nm[i - 1]);
  return value[i - 1] * (1.0 - t) + value[i] * t;
}

Status validate(const Spectrum& s) {
  if (s.nm.empty()) return fail("spectrum has no samples");
  if (s.nm.size() != s.value.size())
    return fail(fmt::format("spectrum has {} wavelengths but {} values", s.nm.size(), s.value.size()));
  for (std::size_t i = 1; i < s.nm.size(); ++i)
    if (!(s.nm[i] > s.nm[i - 1]))
      return fail(fmt::format("spectrum wavelengths not increasing at {} nm", s.nm[i]));
  for (std::size_t i = 0; i < s.nm.size(); ++i)
    if (!std::isfinite(s.value[i]) || s.value[i] < 0.0)
      return fail(fmt::format("spectrum value at {} nm is negative or not finite", s.nm[i]));
  return ok();
}

std::vector<double> wavelength_grid(double from_nm, double to_nm, double step_nm) {
  std::vector<double> grid;
  if (step_nm <= 0.0) return grid;
  const auto n = static_cast<int>(std::floor((to_nm - from_nm) / step_nm + 1e-9));
  for (int i = 0; i <= n; ++i) grid.push_back(from_nm + i * step_nm);
  return grid;
}

Spectrum multiply(const Spectrum& a, const Spectrum& b, const std::vector<double>& grid) {
  Spectrum out;
  out.nm = grid;
  out.value.reserve(grid.size());
  for (double l : grid) out.value.push_back(a.at(l) * b.at(l));
  return out;
}

Spectrum gaussian_led(double peak_nm, double fwhm_nm) {
  const double sigma = fwhm_nm / (2.0 * std::sqrt(2.0 * std::log(2.0)));
  Spectrum s;
  s.nm = wavelength_grid(380, 780, 1);
  for (double l : s.nm) s.value.push_back(std::exp(-0.5 * std::pow((l - peak_nm) / sigma, 2)));
  return s;
}

Spectrum blackbody(double kelvin) {
  constexpr double c2 = 1.4388e-2;  // second radiation constant, m·K
  const auto planck = [kelvin](double l_nm) {
    const double l = l_nm * 1e-9;
    return 1.0 / (std::pow(l, 5) * (std::exp(c2 / (l * kelvin)) - 1.0));
  };
  Spectrum s;
  s.nm = wavelength_grid(380, 780, 5);
  const double norm = planck(560.0);
  for (double l : s.nm) s.value.push_back(planck(l) / norm);
  return s;
}

Spectrum block_filter(double from_nm, double to_nm) {
  Spectrum s;
  s.nm = wavelength_grid(380, 780, 1);
  for (double l : s.nm) s.value.push_back(l >= from_nm && l < to_nm ? 1.0 : 0.0);
  return s;
}

}  // namespace ae::optics
