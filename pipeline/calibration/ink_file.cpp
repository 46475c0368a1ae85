// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/ink_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "optics/ink_file.h"
#include "optics/light.h"

namespace ae::calibration {

namespace {

// A photo measures no better than this: the file keeps what is meaningful.
double rounded(double v, double step) { return std::round(v / step) * step; }

}  // namespace

std::string calibrated_light_name(const std::string& reveals) { return "calibrated-" + reveals; }

optics::LightSet calibrated_light_set(const std::vector<FittedLight>& lights, const std::string& name) {
  optics::LightSet set;
  set.name = name;
  set.label = "calibrated from photos of the chart";
  // C's dot gain shows under red, M's under green, Y's under blue.
  std::optional<std::array<double, 3>> tvi = std::array<double, 3>{};
  const std::array<std::string, 3> revealing = {"red", "green", "blue"};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto it =
        std::find_if(lights.begin(), lights.end(), [&](const FittedLight& l) { return l.reveals == revealing[k]; });
    if (it == lights.end() || !it->tvi50[k]) {
      tvi.reset();
      break;
    }
    (*tvi)[k] = rounded(std::clamp(*it->tvi50[k], -0.5, 0.5), 0.001);
  }
  std::size_t photos = 0;
  for (const FittedLight& l : lights) {
    optics::Light light;
    light.name = calibrated_light_name(l.reveals);
    light.label = fmt::format("{} light (calibrated)", l.reveals);
    light.reveals = l.reveals;
    for (std::size_t i = 0; i < l.primaries.size(); ++i) light.primaries[i] = rounded(l.primaries[i], 0.0001);
    if (auto block = optics::light_by_name(l.reveals)) light.tint = block->tint;
    set.by_primary[l.reveals] = light;
    set.fit_by_primary[l.reveals] = optics::InkFit{rounded(l.yule_nielsen_n, 0.01), tvi};
    photos += l.photos.size();
  }
  set.provenance = fmt::format("edutainer calibrate: {} photo(s) of the calibration chart", photos);
  return set;
}

std::string format_calibration(const std::vector<FittedLight>& lights, const std::string& name) {
  const optics::LightSet set = calibrated_light_set(lights, name);
  std::string photos;
  for (const FittedLight& l : lights)
    for (const std::string& p : l.photos) photos += (photos.empty() ? "" : ", ") + p;
  return optics::format_ink_file(set, set.provenance + " (" + photos + ")");
}

}  // namespace ae::calibration
