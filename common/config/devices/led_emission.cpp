// SPDX-License-Identifier: GPL-2.0-or-later
// [emission] tables of the device files -> fw::LedEmission (optics turns them into spectra).
#include <filesystem>

#include "common/config/devices/device_configs.h"

namespace ae::config {
namespace {

// Visible LEDs: the CIE tables' span. A FWHM below 1 nm is a laser, above 150 nm no longer a
// coloured LED (a phosphor white is given as a spectrum file instead).
constexpr Range kPeakRange{360.0, 830.0};
constexpr Range kFwhmRange{1.0, 150.0};
constexpr Range kPowerRange{1e-6, 1e6};
constexpr Range kGammaRange{0.1, 10.0};

constexpr std::array<std::string_view, 4> kChannelKeys = {"red", "green", "blue", "white"};

Result<fw::LedPeak> parse_peak(Table t) {
  fw::LedPeak p;
  auto peak = t.number("peak_nm", kPeakRange);
  if (!peak) return peak.error();
  p.peak_nm = *peak;
  auto fwhm = t.number("fwhm_nm", kFwhmRange);
  if (!fwhm) return fwhm.error();
  p.fwhm_nm = *fwhm;
  auto power = t.optional_number("power", kPowerRange);
  if (!power) return power.error();
  p.power = power->value_or(1.0);
  AE_TRY(t.finish(), "in an LED channel");
  return p;
}

}  // namespace

Result<fw::LedEmission> parse_led_emission(Table t) {
  fw::LedEmission e;
  e.line = t.line();
  auto source = t.string("source");
  if (!source) return source.error();
  if (source->empty()) return t.error_at("source", "say where the numbers come from (a datasheet, or \"typical\")");
  e.source = *source;
  auto gamma = t.optional_number("gamma", kGammaRange);
  if (!gamma) return gamma.error();
  e.gamma = gamma->value_or(1.0);
  auto spectrum = t.optional_string("spectrum");
  if (!spectrum) return spectrum.error();
  bool any_channel = false;
  for (std::size_t i = 0; i < kChannelKeys.size(); ++i) {
    auto channel = t.optional_table(kChannelKeys[i]);
    if (!channel) return channel.error();
    if (!channel->has_value()) continue;
    if (spectrum->has_value())
      return t.error_at(kChannelKeys[i], "give either a spectrum file or peaks per channel, not both");
    auto peak = parse_peak(std::move(**channel));
    if (!peak) return peak.error();
    e.channels[i] = *peak;
    any_channel = true;
  }
  if (spectrum->has_value()) {
    if ((*spectrum)->empty()) return t.error_at("spectrum", "the spectrum file name is empty");
    const std::filesystem::path file(**spectrum);
    e.spectrum_file =
        file.is_absolute() ? file.string() : (std::filesystem::path(t.source()).parent_path() / file).string();
  } else if (!any_channel) {
    return t.error_here("no LED given: add red/green/blue = { peak_nm = .., fwhm_nm = .. } or spectrum = \"FILE.csv\"");
  }
  AE_TRY(t.finish(), "in emission");
  return e;
}

}  // namespace ae::config
