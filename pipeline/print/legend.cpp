// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/legend.h"

#include <cmath>

#include <fmt/format.h>

namespace ae::print {

namespace {

constexpr std::array<const char*, 3> kInkNames = {"cyan", "magenta", "yellow"};

std::string join_inks(const std::array<float, 3>& cmy, float threshold) {
  std::string out;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(cmy[i] >= threshold)) continue;  // NaN counts as no ink
    if (!out.empty()) out += " + ";
    out += kInkNames[i];
  }
  return out;
}

// Up to three significant digits without trailing zeros or exponents: 2, 2.5, 0.333, 1250.
std::string short_number(double v) {
  if (v >= 100) return fmt::format("{:.0f}", v);
  return fmt::format("{:.3g}", v);
}

}  // namespace

std::string ink_name(const std::array<float, 3>& cmy) {
  std::string solid = join_inks(cmy, 0.5F);
  if (!solid.empty()) return solid;
  std::string tint = join_inks(cmy, 0.02F);
  if (!tint.empty()) return "light " + tint;
  return "no ink";
}

std::string made_for_note(const std::string& light_set_label) {
  return "made for: " + (light_set_label.empty() ? std::string("the lights it was computed for") : light_set_label);
}

std::string entry_label(const LegendEntry& entry) {
  return fmt::format("{}: {} ({})", entry.light, entry.structure, ink_name(entry.swatch_cmy));
}

std::optional<ScaleBar> choose_scale_bar(double model_mm_per_page_mm, double max_page_mm) {
  const double s = model_mm_per_page_mm;
  if (!std::isfinite(s) || s <= 0 || !std::isfinite(max_page_mm) || max_page_mm <= 0) return std::nullopt;
  const double max_model_mm = max_page_mm * s;
  // Largest 1-2-5 value not above max_model_mm: decade below, then the best mantissa.
  const double decade = std::pow(10.0, std::floor(std::log10(max_model_mm)));
  double model_mm = decade;
  for (double mantissa : {2.0, 5.0}) {
    // A small tolerance keeps an exact fit (e.g. 50 mm in 50 mm) from losing to rounding.
    if (mantissa * decade <= max_model_mm * (1 + 1e-9)) model_mm = mantissa * decade;
  }
  ScaleBar bar;
  bar.model_mm = model_mm;
  bar.page_mm = model_mm / s;
  bar.label = short_number(model_mm) + " mm";
  if (std::fabs(s - 1.0) < 1e-6) {
    bar.scale = "scale 1:1";
  } else if (s > 1.0) {
    bar.scale = "scale 1:" + short_number(s);
  } else {
    bar.scale = "scale " + short_number(1.0 / s) + ":1";
  }
  return bar;
}

}  // namespace ae::print
