// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/light_sets.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "common/config/config_dir.h"
#include "common/config/devices/device_configs.h"
#include "optics/ink_file.h"
#include "optics/lamp_light.h"
#include "optics/light.h"
#include "optics/spectra.h"

#ifndef AE_BUILD_SHARED_DATA
#define AE_BUILD_SHARED_DATA ""
#endif

namespace ae::app {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 3> kPrimaries = {"red", "green", "blue"};
constexpr std::string_view kInksFile = "synthetic_process_inks.csv";

bool ends_with(std::string_view text, std::string_view tail) {
  return text.size() >= tail.size() && text.substr(text.size() - tail.size()) == tail;
}

Error spec_error(std::string_view spec, const Error& e) {
  return e.context(fmt::format("failed to use the lights \"{}\"", spec));
}

// The inks a spectrum is integrated against (color.md §7's synthetic process inks).
Result<optics::InkSpectra> load_inks(const LightSources& sources) {
  const fs::path dir = sources.spectra_dir.value_or(default_spectra_dir());
  auto table = optics::load_spectra_csv(dir / kInksFile);
  if (!table)
    return Error{ErrorKind::invalid_input, table.error().message()}.context(
        fmt::format("failed to load the ink spectra a light's spectrum is judged with (set AE_SHARED_DATA to the "
                    "shared data folder holding spectra/{})",
                    kInksFile));
  auto inks = optics::ink_spectra_from(*table);
  if (!inks) return Error{ErrorKind::invalid_input, inks.error().message()};
  return inks;
}

// A lamp of the device files: its name in specs, its human name and its LEDs.
struct DeviceLamp {
  std::string spec;   // "blink1", "edutainer-lamp-modbus"
  std::string alias;  // also accepted: a Modbus map's `name` ("" for a family)
  std::string human;  // "ThingM blink(1)"
  fw::LedEmission emission;
  std::string file;  // where it was read, for messages
};

// Families with emission (catalogue order, first entry's name), then Modbus maps with it.
Result<std::vector<DeviceLamp>> device_lamps(const LightSources& sources) {
  auto dir = sources.devices_dir ? Result<fs::path>(*sources.devices_dir) : config::find_devices_dir();
  if (!dir) return dir.error().context("failed to find the device catalogue for the lights");
  std::vector<DeviceLamp> lamps;
  const fs::path catalogue_file = *dir / "catalogue.toml";
  auto doc = config::read_file(catalogue_file);
  if (!doc) return doc.error();
  auto catalogue = config::parse_catalogue(*doc);
  if (!catalogue) return catalogue.error();
  for (const fw::CatalogueEntry& e : *catalogue) {
    if (!e.emission || e.family.empty()) continue;
    const bool seen = std::any_of(lamps.begin(), lamps.end(), [&](const DeviceLamp& l) { return l.spec == e.family; });
    if (!seen) lamps.push_back({e.family, "", e.name, *e.emission, catalogue_file.string()});
  }
  std::vector<fs::path> maps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(*dir, ec))
    if (entry.path().extension() == ".toml" && entry.path().filename() != "catalogue.toml")
      maps.push_back(entry.path());
  std::sort(maps.begin(), maps.end());  // a stable order whatever the file system's
  for (const fs::path& file : maps) {
    auto map_doc = config::read_file(file);
    if (!map_doc) return map_doc.error();
    if (config::kind_of(*map_doc) != config::DeviceFileKind::modbus_map) continue;
    auto map = config::parse_modbus_map(*map_doc);
    if (!map) return map.error();
    if (map->emission) lamps.push_back({file.stem().string(), map->name, map->name, *map->emission, file.string()});
  }
  return lamps;
}

std::string lamp_label(const DeviceLamp& lamp) {
  if (!lamp.emission.spectrum_file.empty())
    return fmt::format("{} LEDs (spectrum {})", lamp.human, fs::path(lamp.emission.spectrum_file).filename().string());
  std::vector<std::string> peaks;
  for (std::size_t i = 0; i < 3; ++i)
    if (lamp.emission.channels[i]) peaks.push_back(fmt::format("{:g}", lamp.emission.channels[i]->peak_nm));
  return fmt::format("{} LEDs ({} nm)", lamp.human, fmt::join(peaks, ", "));
}

Result<optics::LightSet> lamp_set(const DeviceLamp& lamp, const optics::InkSpectra& inks) {
  auto emission = optics::lamp_emission(lamp.emission, lamp.human);
  if (!emission) return emission.error().context("in " + lamp.file);
  return optics::lamp_light_set(*emission, lamp.spec, lamp_label(lamp), lamp.emission.source, inks);
}

Result<optics::LightSet> csv_set(std::string_view spec, const fs::path& file, const LightSources& sources) {
  auto table = optics::load_spectra_csv(file);
  if (!table)
    return Error{table.error().kind() == ErrorKind::not_found ? ErrorKind::not_found : ErrorKind::invalid_input,
                 table.error().message()};
  auto inks = load_inks(sources);
  if (!inks) return inks.error();
  for (const std::string_view primary : kPrimaries)  // every column first: the message lists them all
    if (std::find(table->columns.begin(), table->columns.end(), primary) == table->columns.end())
      return fail(ErrorKind::invalid_input,
                  fmt::format("{} has no column \"{}\" (it needs nm,red,green,blue; it has {})", file.string(), primary,
                              fmt::join(table->columns, ", ")));
  optics::LightSet set;
  set.name = std::string(spec);
  set.label = fmt::format("lights of {}", file.filename().string());
  set.provenance = fmt::format("spectra {}, inks {}", file.string(), inks->source);
  for (const std::string_view primary : kPrimaries) {
    auto column = table->column(primary);
    if (!column) return Error{ErrorKind::invalid_input, column.error().message()};
    auto light =
        optics::light_from_spectrum(fmt::format("{}-{}", file.stem().string(), primary), *std::move(column), *inks);
    if (!light) return Error{ErrorKind::invalid_input, light.error().message()};
    if (light->reveals != primary)
      return fail(ErrorKind::invalid_input,
                  fmt::format("{}: column \"{}\" plays {}, not {} (over 60 % of its power must lie in the {} band)",
                              file.string(), primary, light->reveals, primary, primary));
    light->label = fmt::format("{} light of {}", primary, file.filename().string());
    set.by_primary.emplace(std::string(primary), *std::move(light));
  }
  return set;
}

}  // namespace

fs::path default_spectra_dir() {
  if (const char* env = std::getenv("AE_SHARED_DATA"); env != nullptr && *env != '\0') return fs::path(env) / "spectra";
  return fs::path(AE_BUILD_SHARED_DATA) / "spectra";
}

LightSpecKind light_spec_kind(std::string_view spec) {
  if (ends_with(spec, ".csv")) return LightSpecKind::csv_file;
  if (ends_with(spec, ".toml") || spec.find('/') != std::string_view::npos) return LightSpecKind::ink_file;
  const auto& builtins = optics::builtin_light_set_names();
  if (std::find(builtins.begin(), builtins.end(), spec) != builtins.end()) return LightSpecKind::builtin;
  return LightSpecKind::device;
}

Result<optics::LightSet> resolve_light_set(std::string_view spec, const LightSources& sources) {
  if (spec.empty())
    return fail(ErrorKind::invalid_input, fmt::format("failed to use the lights \"\": give a light set ({}, a device "
                                                      "family, FILE.csv or FILE.toml)",
                                                      fmt::join(optics::builtin_light_set_names(), ", ")));
  switch (light_spec_kind(spec)) {
    case LightSpecKind::builtin: return optics::builtin_light_set(spec);
    case LightSpecKind::csv_file: {
      auto set = csv_set(spec, sources.base_dir / fs::path(spec), sources);
      if (!set) return spec_error(spec, set.error());
      return set;
    }
    case LightSpecKind::ink_file: {
      auto set = optics::read_ink_file(sources.base_dir / fs::path(spec));
      if (!set) return spec_error(spec, set.error());
      set->name = std::string(spec);
      return set;
    }
    case LightSpecKind::device: break;
  }
  auto lamps = device_lamps(sources);
  if (!lamps) return spec_error(spec, lamps.error());
  for (const DeviceLamp& lamp : *lamps) {
    if (lamp.spec != spec && lamp.alias != spec) continue;
    auto inks = load_inks(sources);
    if (!inks) return spec_error(spec, inks.error());
    auto set = lamp_set(lamp, *inks);
    if (!set) return spec_error(spec, set.error());
    return set;
  }
  std::vector<std::string> known = optics::builtin_light_set_names();
  for (const DeviceLamp& lamp : *lamps) known.push_back(lamp.spec);
  return fail(ErrorKind::invalid_input,
              fmt::format("failed to use the lights \"{}\": not a light set (known: {}; or a spectra FILE.csv or an "
                          "ink FILE.toml)",
                          spec, fmt::join(known, ", ")));
}

Result<std::vector<std::string>> known_light_set_names(const LightSources& sources) {
  auto lamps = device_lamps(sources);
  if (!lamps) return lamps.error();
  std::vector<std::string> known = optics::builtin_light_set_names();
  for (const DeviceLamp& lamp : *lamps) known.push_back(lamp.spec);
  return known;
}

Result<optics::LampEmission> resolve_lamp(std::string_view spec, const LightSources& sources) {
  const auto error = [&](const Error& e) { return e.context(fmt::format("failed to use the lamp \"{}\"", spec)); };
  auto lamps = device_lamps(sources);
  if (!lamps) return error(lamps.error());
  std::vector<std::string> known;
  for (const DeviceLamp& lamp : *lamps) {
    known.push_back(lamp.spec);
    if (lamp.spec != spec && lamp.alias != spec) continue;
    auto emission = optics::lamp_emission(lamp.emission, lamp.spec);
    if (!emission) return error(emission.error().context("in " + lamp.file));
    return emission;
  }
  return fail(ErrorKind::invalid_input,
              fmt::format("failed to use the lamp \"{}\": not a device family or Modbus map with emission data "
                          "(known: {})",
                          spec, fmt::join(known, ", ")));
}

Result<optics::InkSpectra> ink_spectra(const LightSources& sources) { return load_inks(sources); }

Result<std::vector<optics::LightSet>> catalogue_light_sets(const LightSources& sources) {
  auto lamps = device_lamps(sources);
  if (!lamps) return lamps.error();
  auto inks = load_inks(sources);
  if (!inks) return inks.error();
  std::vector<optics::LightSet> sets;
  for (const DeviceLamp& lamp : *lamps) {
    if (!lamp.alias.empty()) continue;  // Modbus maps drive installers' strips, not a lamp to buy
    auto set = lamp_set(lamp, *inks);
    if (!set) return set.error().context(fmt::format("failed to make the lights of family \"{}\"", lamp.spec));
    sets.push_back(std::move(set).value());
  }
  return sets;
}

}  // namespace ae::app
