// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "pipeline/calibration/chart.h"

namespace ae::calibration {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Averaged {
  double c, m, y, luminance;
};

}  // namespace

Result<FittedLight> fit_light(const std::vector<PatchReading>& readings, const std::string& reveals) {
  std::map<std::string, std::vector<double>> by_name;
  std::map<std::string, PatchReading> amounts;
  for (const PatchReading& r : readings) {
    if (!std::isfinite(r.luminance))
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to fit the {} light: patch {} reads no number", reveals, r.name));
    by_name[r.name].push_back(r.luminance);
    amounts[r.name] = r;
  }
  FittedLight fit;
  fit.reveals = reveals;
  const auto& solids = solid_patch_names();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const auto it = by_name.find(solids[i]);
    if (it == by_name.end())
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to fit the {} light: no reading of the {} patch", reveals, solids[i]));
    fit.primaries[i] = median(it->second);
  }
  const double paper = fit.primaries[0];
  if (!(paper > 0))
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to fit the {} light: the paper patch reads dark", reveals));
  for (double& p : fit.primaries) p = std::clamp(p / paper, 0.0, 1.0);  // paper = 1 exactly

  std::vector<Averaged> patches;
  for (const auto& [name, values] : by_name) {
    const PatchReading& a = amounts[name];
    patches.push_back({a.c, a.m, a.y, median(values) / paper});
  }
  // n: a fine scan is cheap (a few hundred patches x 701 values) and has no local minima to fall into.
  double best = 1e300;
  for (double n = 1.0; n <= kMaxYuleNielsenN + 1e-9; n += 0.01) {
    double sse = 0;
    for (const Averaged& p : patches) {
      const double d = optics::neugebauer_mix(fit.primaries, p.c, p.m, p.y, n) - p.luminance;
      sse += d * d;
    }
    if (sse < best - 1e-15) {
      best = sse;
      fit.yule_nielsen_n = n;
    }
  }
  fit.rms = std::sqrt(best / double(std::max<std::size_t>(1, patches.size())));
  const std::array<std::pair<const char*, std::size_t>, 3> inks = {{{"C50", 1}, {"M50", 2}, {"Y50", 3}}};
  for (std::size_t k = 0; k < 3; ++k) {
    const double solid = fit.primaries[inks[k].second];
    const auto it = by_name.find(inks[k].first);
    if (solid >= 0.8 || it == by_name.end()) continue;  // the ink hardly shows under this light
    const double effective = (1 - median(it->second) / paper) / (1 - solid);
    fit.tvi50[k] = effective - 0.5;
  }
  return fit;
}

std::optional<std::string> guess_light(const cv::Vec3d& paper_rgb, const std::vector<PatchReading>& readings,
                                       std::string& how) {
  static const std::array<std::string, 3> primaries = {"red", "green", "blue"};
  const double total = paper_rgb[0] + paper_rgb[1] + paper_rgb[2];
  if (total > 0) {
    for (std::size_t ch = 0; ch < 3; ++ch)
      if (paper_rgb[static_cast<int>(ch)] / total >= 0.6) {
        how = "paper colour";
        return primaries[ch];
      }
  }
  std::array<double, 3> solid{2, 2, 2};  // C, M, Y
  double paper = 0;
  for (const PatchReading& r : readings) {
    if (r.name == "paper") paper = std::max(paper, r.luminance);
    if (r.name == "C") solid[0] = std::min(solid[0], r.luminance);
    if (r.name == "M") solid[1] = std::min(solid[1], r.luminance);
    if (r.name == "Y") solid[2] = std::min(solid[2], r.luminance);
  }
  std::array<std::size_t, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return solid[a] < solid[b]; });
  if (paper > 0 && solid[order[1]] <= 1.5 && solid[order[0]] < 0.5 * solid[order[1]]) {
    how = "dark ramp";
    return primaries[order[0]];  // cyan goes dark under red, magenta under green, yellow under blue
  }
  return std::nullopt;
}

}  // namespace ae::calibration
