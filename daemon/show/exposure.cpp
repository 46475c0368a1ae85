// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/exposure.h"

#include "daemon/show/fade_curve.h"
#include "daemon/show/time.h"

namespace ae::show {
namespace {

constexpr double kWeeksPerYear = 365.2425 / 7.0;
constexpr double kHoursPerYear = 365.2425 * 24.0;

/// Relative luminance (0..1) of a perceptual colour p = a + (b - a) * u.
double luminance(const std::array<int, 3>& a, const std::array<int, 3>& b, double u) {
  constexpr std::array<double, 3> kWeights = {0.2126, 0.7152, 0.0722};
  double y = 0;
  for (std::size_t i = 0; i < 3; ++i)
    y += kWeights[i] * drive_of((a[i] + (b[i] - a[i]) * u) / 255.0) / static_cast<double>(fw::kLevelMax);
  return y;
}

/// Integral (in ms x luminance) of a fade from a to b over `len`.
double fade_integral(const std::array<int, 3>& a, const std::array<int, 3>& b, Millis len) {
  constexpr int kSamples = 64;
  double sum = 0;
  for (int k = 0; k < kSamples; ++k) sum += luminance(a, b, (k + 0.5) / kSamples);
  return sum / kSamples * static_cast<double>(len.count());
}

}  // namespace

double average_drive(const Program& p) {
  const double period = static_cast<double>(p.period().count());
  if (p.steps.empty() || period <= 0) return 0;
  const std::array<int, 3> off{};
  double sum = 0;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const Step& s = p.steps[i];
    const auto& prev = p.steps[(i + p.steps.size() - 1) % p.steps.size()].colour.rgb;
    const auto& to = s.colour.rgb;
    Millis used{0};
    if (s.transition == Transition::crossfade) {
      sum += fade_integral(prev, to, s.fade);
      used = s.fade;
    } else {
      sum += fade_integral(prev, off, s.fade) + fade_integral(off, to, s.fade);
      used = 2 * s.fade + s.dark;
    }
    sum += luminance(to, to, 0) * static_cast<double>((s.dwell - used).count());
  }
  return sum / period;
}

double open_hours_per_year(const Schedule& s) {
  double hours = s.hours_per_week() * kWeeksPerYear;
  for (const Date& d : s.closed_dates) {
    const auto weekday = static_cast<std::size_t>(weekday_of(d.year, d.month, d.day));
    for (const Interval& iv : s.week[weekday]) hours -= (iv.close_s - iv.open_s) / 3600.0;
  }
  return std::max(0.0, hours);
}

double lux_hours_per_year(const ShowConfig& show, std::size_t index) {
  if (index >= show.stations.size()) return 0;
  const StationConfig& st = show.stations[index];
  const auto program = show.programs.find(st.program);
  if (program == show.programs.end()) return 0;
  const double open = open_hours_per_year(st.schedule);
  const double dimmed = st.schedule.closed == ClosedMode::dim ? st.schedule.dim_level * (kHoursPerYear - open) : 0;
  double lux = 0;
  for (const LightConfig& l : st.lights) lux += l.lux_at_full;
  return lux * average_drive(program->second) * (open + dimmed);
}

}  // namespace ae::show
