// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/lamp_light.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "optics/spectra.h"

namespace ae::optics {

namespace {

constexpr std::array<const char*, 4> kChannelNames = {"red", "green", "blue", "white"};

double response(std::uint16_t level, double gamma) {
  if (level == 0) return 0.0;
  return std::pow(double(level) / double(fw::kLevelMax), gamma);
}

Status check(const LampEmission& lamp, std::size_t i) {
  const LampChannel& ch = lamp.channels[i];
  const std::string what = fmt::format("failed to use the {} channel of lamp \"{}\"", kChannelNames[i], lamp.name);
  if (!std::isfinite(ch.gamma) || ch.gamma <= 0.0)
    return fail(ErrorKind::invalid_input, fmt::format("{}: gamma {} is not a positive number", what, ch.gamma));
  if (ch.emission.nm.empty() && ch.emission.value.empty()) return ok();
  if (Status s = validate(ch.emission); !s.ok())
    return Error{ErrorKind::invalid_input, s.error().message()}.context(what);
  for (std::size_t k = 0; k < ch.emission.value.size(); ++k) {
    const double v = ch.emission.value[k];
    const double nm = ch.emission.nm[k];
    if (!std::isfinite(v) || v < 0.0 || !std::isfinite(nm))
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}: emission {} at {} nm is not a finite power >= 0", what, v, nm));
  }
  return ok();
}

}  // namespace

LampChannel led_channel(double peak_nm, double fwhm_nm, double peak_power, double gamma) {
  LampChannel ch{gaussian_led(peak_nm, fwhm_nm), gamma};
  for (double& v : ch.emission.value) v *= peak_power;
  return ch;
}

Result<Spectrum> lamp_spectrum(const LampEmission& lamp, fw::Rgbw16 levels) {
  const std::array<std::uint16_t, 4> level = {levels.r, levels.g, levels.b, levels.w};
  Spectrum sum;
  sum.nm = wavelength_grid(380.0, 780.0, 1.0);
  sum.value.assign(sum.nm.size(), 0.0);
  for (std::size_t i = 0; i < lamp.channels.size(); ++i) {
    AE_TRY(check(lamp, i), "failed to compute the light of lamp \"" + lamp.name + "\"");
    const LampChannel& ch = lamp.channels[i];
    const double power = response(level[i], ch.gamma);
    if (power == 0.0 || ch.emission.nm.empty()) continue;
    for (std::size_t k = 0; k < sum.nm.size(); ++k) sum.value[k] += power * ch.emission.at(sum.nm[k]);
  }
  return sum;
}

Result<Light> lamp_light(const LampEmission& lamp, fw::Rgbw16 levels, const InkSpectra& inks) {
  auto spectrum = lamp_spectrum(lamp, levels);
  if (!spectrum) return spectrum.error();
  double total = 0.0;
  for (double l = 400.0; l < 700.0; l += 1.0) total += spectrum->at(l);
  if (!(total > 0.0))
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to make the light of lamp \"{}\": it is dark at drive {},{},{},{} "
                            "(no power between 400 and 700 nm)",
                            lamp.name, levels.r, levels.g, levels.b, levels.w));
  return light_from_spectrum(lamp.name, std::move(*spectrum), inks);
}

Result<LampEmission> lamp_emission(const fw::LedEmission& data, std::string name) {
  const std::string what = fmt::format("failed to make the emission of lamp \"{}\"", name);
  LampEmission lamp;
  lamp.name = std::move(name);
  if (!(std::isfinite(data.gamma) && data.gamma > 0.0))
    return fail(ErrorKind::invalid_input, fmt::format("{}: gamma {} is not a positive number", what, data.gamma));
  if (!data.spectrum_file.empty()) {
    auto table = load_spectra_csv(data.spectrum_file);
    if (!table) return Error{ErrorKind::invalid_input, table.error().message()}.context(what);
    for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
      const bool has =
          std::find(table->columns.begin(), table->columns.end(), kChannelNames[i]) != table->columns.end();
      if (!has) {
        if (i < 3)
          return fail(ErrorKind::invalid_input,
                      fmt::format("{}: {} has no column \"{}\" (it has: {})", what, data.spectrum_file,
                                  kChannelNames[i], fmt::join(table->columns, ", ")));
        continue;
      }
      auto column = table->column(kChannelNames[i]);
      if (!column) return Error{ErrorKind::invalid_input, column.error().message()}.context(what);
      lamp.channels[i] = LampChannel{std::move(column).value(), data.gamma};
    }
  } else {
    for (std::size_t i = 0; i < data.channels.size(); ++i) {
      if (!data.channels[i]) continue;
      const fw::LedPeak& p = *data.channels[i];
      const bool finite = std::isfinite(p.peak_nm) && std::isfinite(p.fwhm_nm) && std::isfinite(p.power);
      if (!finite || p.peak_nm <= 0.0 || p.fwhm_nm <= 0.0 || p.power <= 0.0)
        return fail(ErrorKind::invalid_input,
                    fmt::format("{}: the {} LED's peak {} nm, FWHM {} nm, power {} must be finite and positive", what,
                                kChannelNames[i], p.peak_nm, p.fwhm_nm, p.power));
      lamp.channels[i] = led_channel(p.peak_nm, p.fwhm_nm, p.power, data.gamma);
    }
  }
  for (std::size_t i = 0; i < lamp.channels.size(); ++i) AE_TRY(check(lamp, i), what);
  return lamp;
}

Result<LightSet> lamp_light_set(const LampEmission& lamp, std::string name, std::string label, std::string provenance,
                                const InkSpectra& inks) {
  const std::string what = fmt::format("failed to make the light set of lamp \"{}\"", lamp.name);
  LightSet set;
  set.name = std::move(name);
  set.label = std::move(label);
  set.provenance = std::move(provenance);
  for (std::size_t i = 0; i < 3; ++i) {
    std::array<std::uint16_t, 4> level{};
    level[i] = fw::kLevelMax;
    auto light = lamp_light(lamp, fw::Rgbw16{level[0], level[1], level[2], level[3]}, inks);
    if (!light) return light.error().context(what);
    if (light->reveals != kChannelNames[i])
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}: its {} channel at full drive plays {}, not {} (over 60 % of its power must lie "
                              "in the {} band)",
                              what, kChannelNames[i], light->reveals, kChannelNames[i], kChannelNames[i]));
    light->name = fmt::format("{}-{}", set.name, kChannelNames[i]);
    light->label = fmt::format("{} {} channel", lamp.name, kChannelNames[i]);
    light->primaries_source = set.provenance.empty() ? lamp.name : set.provenance;
    set.by_primary.emplace(kChannelNames[i], *std::move(light));
  }
  return set;
}

}  // namespace ae::optics
