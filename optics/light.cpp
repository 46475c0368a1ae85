// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/light.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "optics/cie_tables.h"

namespace ae::optics {

namespace {

// How to build a named light from the spectral data files.
enum class Recipe { lee, wratten, led, white, block };

struct Builtin {
  std::string_view name;
  std::string_view label;
  std::string_view reveals;
  Recipe recipe;
  std::string_view column;  // lee / wratten column
  double a, b;              // led: peak, FWHM; block: from, to (nm)
  Primaries primaries;      // paper, C, M, Y, MY, CY, CM, CMY
  std::string_view source;
};

// Textbook process-ink densities through ideal R, G, B separation filters (color.md §2,
// "Textbook process-ink densities", GATF-style table): rows C, M, Y; columns D_R, D_G, D_B.
constexpr std::array<std::array<double, 3>, 3> kTextbookDensity = {{
    {1.52, 0.58, 0.26},  // cyan
    {0.25, 1.40, 0.85},  // magenta
    {0.07, 0.11, 1.15},  // yellow
}};
constexpr double kFlare = 0.018;  // surface flare, color.md §4 "Dot gain" (1.8 % fits FOGRA39)

// Primaries under an ideal block filter from the textbook densities. Overprints add the ink-body
// densities; the 1.8 % flare is taken out of each solid first and added back once, so an
// overprint is not darker than a real print's surface reflection allows.
Primaries textbook_block_primaries(std::size_t channel) {
  std::array<double, 3> body{};  // −log10 of the ink body's reflectance, per ink
  for (std::size_t ink = 0; ink < 3; ++ink) {
    const double measured = std::pow(10.0, -kTextbookDensity[ink][channel]);
    body[ink] = -std::log10(std::max(1e-6, (measured - kFlare) / (1.0 - kFlare)));
  }
  const auto mix = [&](bool c, bool m, bool y) {
    const double d = (c ? body[0] : 0.0) + (m ? body[1] : 0.0) + (y ? body[2] : 0.0);
    return kFlare + (1.0 - kFlare) * std::pow(10.0, -d);
  };
  return {1.0, mix(true, false, false), mix(false, true, false), mix(false, false, true), mix(false, true, true),
          mix(true, false, true), mix(true, true, false), mix(true, true, true)};
}

// White light: FOGRA39 relative luminance Y/Y_paper (color.md §2 "FOGRA39 solids"); the
// overprints MY, CY, CM come from the L* given there (47, 50, 24) with paper L* = 95:
// Y = ((L* + 16) / 116)³, divided by paper's.
constexpr double lstar_to_relative_y(double l) {
  const double f = (l + 16.0) / 116.0, fp = (95.0 + 16.0) / 116.0;
  return (f * f * f) / (fp * fp * fp);
}

const std::vector<Builtin>& builtins() {
  // Rows are copied from color.md §2 "Crosstalk: relative luminance of each patch under each
  // light" (gels: the D50 rows; LEDs: the LED rows); paper = 1 by definition.
  static const std::vector<Builtin> table = {
      {"red-gel", "red gel (Lee 106 Primary Red)", "red", Recipe::lee, "L106 Primary Red", 0, 0,
       {1, 0.042, 0.811, 0.936, 0.758, 0.040, 0.038, 0.037}, "color.md §2: Lee 106 Primary Red, D50"},
      {"green-gel", "green gel (Lee 139 Primary Green)", "green", Recipe::lee, "L139 Primary Green", 0, 0,
       {1, 0.424, 0.058, 0.876, 0.053, 0.362, 0.036, 0.033}, "color.md §2: Lee 139 Primary Green, D50"},
      {"blue-gel", "blue gel (Lee 119 Dark Blue)", "blue", Recipe::lee, "L119 Dark Blue", 0, 0,
       {1, 0.611, 0.102, 0.352, 0.039, 0.184, 0.073, 0.028}, "color.md §2: Lee 119 Dark Blue, D50"},
      {"red-led", "red LED (630 nm, 20 nm FWHM)", "red", Recipe::led, "", 630, 20,
       {1, 0.038, 0.948, 0.937, 0.886, 0.037, 0.037, 0.036}, "color.md §2: red LED 630 nm / 20 nm"},
      {"green-led", "green LED (525 nm, 35 nm FWHM)", "green", Recipe::led, "", 525, 35,
       {1, 0.465, 0.057, 0.875, 0.053, 0.399, 0.037, 0.035}, "color.md §2: green LED 525 nm / 35 nm"},
      {"blue-led", "blue LED (460 nm, 22 nm FWHM)", "blue", Recipe::led, "", 460, 22,
       {1, 0.736, 0.232, 0.072, 0.031, 0.058, 0.175, 0.028}, "color.md §2: blue LED 460 nm / 22 nm"},
      {"wratten-25", "red filter (Kodak Wratten 25)", "red", Recipe::wratten, "25", 0, 0,
       {1, 0.040, 0.730, 0.937, 0.683, 0.039, 0.035, 0.034}, "color.md §2: Wratten 25 red, D50"},
      {"wratten-58", "green filter (Kodak Wratten 58)", "green", Recipe::wratten, "58", 0, 0,
       {1, 0.376, 0.064, 0.842, 0.057, 0.296, 0.034, 0.031}, "color.md §2: Wratten 58 green, D50"},
      {"wratten-47", "blue filter (Kodak Wratten 47)", "blue", Recipe::wratten, "47", 0, 0,
       {1, 0.706, 0.154, 0.072, 0.027, 0.057, 0.117, 0.025}, "color.md §2: Wratten 47 blue, D50"},
      {"white", "white light (D50)", "white", Recipe::white, "", 0, 0,
       {1, 0.262, 0.192, 0.846, lstar_to_relative_y(47), lstar_to_relative_y(50), lstar_to_relative_y(24), 0.043},
       "color.md §2: FOGRA39 Y/Y_paper (overprints from L*)"},
      {"red", "ideal red block filter (600-700 nm)", "red", Recipe::block, "", 600, 700, textbook_block_primaries(0),
       "color.md §2: textbook densities D_R, overprints by density addition, 1.8 % flare"},
      {"green", "ideal green block filter (500-600 nm)", "green", Recipe::block, "", 500, 600, textbook_block_primaries(1),
       "color.md §2: textbook densities D_G, overprints by density addition, 1.8 % flare"},
      {"blue", "ideal blue block filter (400-500 nm)", "blue", Recipe::block, "", 400, 500, textbook_block_primaries(2),
       "color.md §2: textbook densities D_B, overprints by density addition, 1.8 % flare"},
  };
  return table;
}

std::array<float, 3> tint_for(std::string_view reveals) {
  if (reveals == "red") return {1, 0, 0};
  if (reveals == "green") return {0, 1, 0};
  if (reveals == "blue") return {0, 0, 1};
  return {1, 1, 1};
}

const Builtin* find_builtin(std::string_view name) {
  for (const auto& b : builtins())
    if (b.name == name) return &b;
  return nullptr;
}

Error unknown_light(std::string_view name) {
  std::string known;
  for (const auto& n : light_names()) known += (known.empty() ? "" : ", ") + n;
  return fail(fmt::format("failed to find light \"{}\" (known lights: {})", name, known));
}

Light from_builtin(const Builtin& b) {
  Light light;
  light.name = b.name;
  light.label = b.label;
  light.reveals = b.reveals;
  light.primaries = b.primaries;
  light.primaries_source = b.source;
  light.tint = tint_for(b.reveals);
  return light;
}

}  // namespace

const std::vector<std::string>& light_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& b : builtins()) out.emplace_back(b.name);
    return out;
  }();
  return names;
}

Result<Light> light_by_name(std::string_view name) {
  const Builtin* b = find_builtin(name);
  if (b == nullptr) return unknown_light(name);
  Light light = from_builtin(*b);
  switch (b->recipe) {
    case Recipe::led: light.spectrum = gaussian_led(b->a, b->b); break;
    case Recipe::white: light.spectrum = cie_d50(); break;
    case Recipe::block: light.spectrum = multiply(cie_d50(), block_filter(b->a, b->b), wavelength_grid(380, 780, 1)); break;
    case Recipe::lee:
    case Recipe::wratten: break;  // filter transmissions live in the data files
  }
  return light;
}

Result<Light> spectral_light_by_name(std::string_view name, const SpectralData& data) {
  return spectral_light_by_name(name, data, cie_d50());
}

Result<Light> spectral_light_by_name(std::string_view name, const SpectralData& data, const Spectrum& lamp) {
  const Builtin* b = find_builtin(name);
  if (b == nullptr) return unknown_light(name);
  const auto grid = wavelength_grid(380, 780, 1);
  Spectrum power;
  switch (b->recipe) {
    case Recipe::lee:
    case Recipe::wratten: {
      auto filter = (b->recipe == Recipe::lee ? data.lee : data.wratten).column(b->column);
      if (!filter) return filter.error().context(fmt::format("failed to build light \"{}\"", name));
      power = multiply(lamp, *filter, grid);
      break;
    }
    case Recipe::led: power = gaussian_led(b->a, b->b); break;
    case Recipe::white: power = lamp; break;
    case Recipe::block: power = multiply(lamp, block_filter(b->a, b->b), grid); break;
  }
  auto primaries = spectral_primaries(data.inks, power);
  if (!primaries) return primaries.error().context(fmt::format("failed to build light \"{}\"", name));
  Light light = from_builtin(*b);
  light.spectrum = std::move(power);
  light.primaries = *primaries;
  light.primaries_source = "spectral: " + data.inks.source;
  return light;
}

Result<Light> light_from_spectrum(std::string name, Spectrum spectrum, const InkSpectra& inks) {
  if (auto s = validate(spectrum); !s.ok()) return s.error().context(fmt::format("failed to make light \"{}\"", name));
  std::array<double, 3> band{};  // power in red, green, blue bands
  for (double l = 400.0; l < 700.0; l += 1.0) {
    const std::size_t i = l >= 600.0 ? 0 : (l >= 500.0 ? 1 : 2);
    band[i] += spectrum.at(l);
  }
  const double total = band[0] + band[1] + band[2];
  if (!(total > 0.0)) return fail(fmt::format("failed to make light \"{}\": no power between 400 and 700 nm", name));
  auto primaries = spectral_primaries(inks, spectrum);
  if (!primaries) return primaries.error().context(fmt::format("failed to make light \"{}\"", name));
  Light light;
  light.name = name;
  light.label = std::move(name);
  constexpr std::array<const char*, 3> primary = {"red", "green", "blue"};
  light.reveals = "white";
  for (std::size_t i = 0; i < 3; ++i)
    if (band[i] > 0.6 * total) light.reveals = primary[i];
  const double top = std::max({band[0], band[1], band[2]});
  for (std::size_t i = 0; i < 3; ++i) light.tint[i] = static_cast<float>(band[i] / top);
  light.spectrum = std::move(spectrum);
  light.primaries = *primaries;
  light.primaries_source = "spectral: " + inks.source;
  return light;
}

std::vector<std::vector<std::string>> light_sets_for_model(InkModelKind kind) {
  if (kind == InkModelKind::ideal) return {{"red", "green", "blue"}};
  return {{"red-gel", "green-gel", "blue-gel"}, {"red-led", "green-led", "blue-led"}};
}

std::vector<std::string> light_names_for_model(InkModelKind kind) {
  std::vector<std::string> out;
  for (const auto& set : light_sets_for_model(kind)) out.insert(out.end(), set.begin(), set.end());
  return out;
}

Result<std::map<std::string, Light>> light_map(const std::vector<std::string>& names) {
  std::map<std::string, Light> out;
  for (const auto& n : names) {
    auto light = light_by_name(n);
    if (!light) return light.error();
    if (out.count(light->reveals) != 0)
      return fail(fmt::format("failed to make light set: \"{}\" and \"{}\" are both {}", out[light->reveals].name, n,
                              light->reveals));
    const std::string key = light->reveals;
    out.emplace(key, std::move(light).value());
  }
  return out;
}

std::string_view name(InkModelKind kind) { return kind == InkModelKind::ideal ? "ideal" : "measured"; }

std::optional<InkModelKind> parse_ink_model(std::string_view text) {
  if (text == "ideal") return InkModelKind::ideal;
  if (text == "measured") return InkModelKind::measured;
  return std::nullopt;
}

}  // namespace ae::optics
