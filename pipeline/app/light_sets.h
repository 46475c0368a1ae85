// SPDX-License-Identifier: GPL-2.0-or-later
// Which lights a print is made for and judged under, from what a user types (`lights = ...` in a
// recipe, `--lights` on print2d and verify): a built-in set, a lamp of the device catalogue or
// a Modbus map (its LEDs' emission), a spectra CSV or an ink file. One resolver, so print2d,
// verify and the planner accept the same names.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/lamp_light.h"
#include "optics/light_set.h"
#include "optics/spectra.h"

namespace ae::app {

/// Where a spec finds what it needs beyond itself. Unset folders take their defaults.
struct LightSources {
  /// FILE specs resolve here: the recipe's folder, or the working folder for a flag.
  std::filesystem::path base_dir;
  /// The catalogue and the Modbus maps (default: config::find_devices_dir()).
  std::optional<std::filesystem::path> devices_dir;
  /// The folder holding synthetic_process_inks.csv, the inks a lamp's or a CSV's spectra are
  /// integrated against (default: default_spectra_dir()).
  std::optional<std::filesystem::path> spectra_dir;
};

/// $AE_SHARED_DATA/spectra when that variable is set, else the build's AE_SHARED_DATA/spectra.
[[nodiscard]] std::filesystem::path default_spectra_dir();

/// The default spec of a recipe and of verify: the product's LEDs.
inline constexpr std::string_view kDefaultLights = "led";

/// What kind of spec a text is, from its form alone (no file is read).
enum class LightSpecKind { builtin, device, csv_file, ink_file };
[[nodiscard]] LightSpecKind light_spec_kind(std::string_view spec);

/// The light set a spec names:
///   "led" | "gel" | "ideal"   the built-in sets (optics::builtin_light_set);
///   a catalogue family        ("blink1": its [emission.FAMILY], red, green, blue at full drive);
///   a Modbus map              (its file name without .toml, "edutainer-lamp-modbus", or its `name`);
///   FILE.csv                  spectral power at the sheet, columns nm,red,green,blue, integrated
///                             against synthetic_process_inks.csv (optics::light_from_spectrum);
///   FILE.toml                 an ink file (optics::read_ink_file).
/// A spec ending in .csv or .toml or holding a '/' is a file, relative to `sources.base_dir`.
/// The set's `name` is the spec as given. Errors (invalid_input; not_found for a missing file)
/// name the spec and, for an unknown name, every known one.
[[nodiscard]] Result<optics::LightSet> resolve_light_set(std::string_view spec, const LightSources& sources);

/// Every name resolve_light_set accepts besides files: the built-in sets, then the catalogue's
/// families with emission data, then the Modbus maps with it (by file name).
[[nodiscard]] Result<std::vector<std::string>> known_light_set_names(const LightSources& sources);

/// A lamp of the device files by the name resolve_light_set takes for it (a catalogue family or a
/// Modbus map, by file name or `name`): its channels' emission, so the lamp at any drive levels can
/// be rendered (verify --light-log). Errors as resolve_light_set's, listing the known lamps.
[[nodiscard]] Result<optics::LampEmission> resolve_lamp(std::string_view spec, const LightSources& sources);

/// The ink spectra a light's spectrum is integrated against (synthetic_process_inks.csv in
/// `sources.spectra_dir`, else default_spectra_dir()).
[[nodiscard]] Result<optics::InkSpectra> ink_spectra(const LightSources& sources);

/// One set per catalogue family that has emission data, in catalogue order ("which lamp should I
/// buy": the planner judges a scene under each).
[[nodiscard]] Result<std::vector<optics::LightSet>> catalogue_light_sets(const LightSources& sources);

}  // namespace ae::app
