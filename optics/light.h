// SPDX-License-Identifier: GPL-2.0-or-later
// Lights that reveal a CMY print: coloured gels in front of a lamp, narrow-band LEDs, white, and
// the ideal block filters a block-dye model assumes. A light carries what both ink models need:
// which primary it plays (for the ideal model) and the measured relative luminance of the eight
// ink primaries under it (for the cross-talk model).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/neugebauer.h"
#include "optics/spectra.h"
#include "optics/spectrum.h"

namespace ae::optics {

struct Light {
  std::string name;     ///< "red-gel", "blue-led", ...
  std::string label;    ///< "red gel (Lee 106 Primary Red)"
  std::string reveals;  ///< which primary it is: "red", "green", "blue" or "white"
  /// Spectral power at the sheet (lamp × filter, or the LED), when known; relative units.
  std::optional<Spectrum> spectrum;
  /// Measured model: relative luminance of paper, C, M, Y, MY, CY, CM, CMY under this light.
  Primaries primaries{1, 1, 1, 1, 1, 1, 1, 1};
  /// Where `primaries` came from, e.g. "color.md §2: Lee 106 Primary Red, D50".
  std::string primaries_source;
  /// Linear-light sRGB colour of the light for previews, brightest channel 1.
  std::array<float, 3> tint{1, 1, 1};
};

/// Names accepted by light_by_name, in a stable order.
[[nodiscard]] const std::vector<std::string>& light_names();

/// A named light with built-in primaries (color.md §2 table; see light.cpp for each row's source):
/// red-gel (Lee 106), green-gel (Lee 139), blue-gel (Lee 119), red-led (630/20 nm),
/// green-led (525/35), blue-led (460/22), wratten-25, wratten-58, wratten-47, white (D50),
/// and the ideal block filters red, green, blue. Unknown names give an error listing these.
[[nodiscard]] Result<Light> light_by_name(std::string_view name);

/// The same named light with its spectrum and primaries computed from the data files: gels and
/// Wratten filters × `lamp`, LEDs as Gaussians, white = `lamp`, block filters × `lamp`.
/// @param[in] name  as for light_by_name
/// @param[in] data  loaded with load_spectral_data
/// @param[in] lamp  the lamp behind filters (CIE D50 if omitted; blackbody(3200) for a tungsten lamp)
[[nodiscard]] Result<Light> spectral_light_by_name(std::string_view name, const SpectralData& data);
[[nodiscard]] Result<Light> spectral_light_by_name(std::string_view name, const SpectralData& data, const Spectrum& lamp);

/// A light given by its spectral power at the sheet (e.g. a daemon's LED fixture). Its primary is
/// the 100 nm band (400–500 blue, 500–600 green, 600–700 nm red) holding over 60 % of its power
/// within 400–700 nm, else "white"; its tint is the power share of each band; its primaries are
/// integrated against `inks`.
[[nodiscard]] Result<Light> light_from_spectrum(std::string name, Spectrum spectrum, const InkSpectra& inks);

enum class InkModelKind { ideal, measured };

/// The lights a model is meant to be judged under, grouped into sets of one light per primary:
/// ideal → {red, green, blue}; measured → {red-gel, green-gel, blue-gel}, {red-led, green-led, blue-led}.
[[nodiscard]] std::vector<std::vector<std::string>> light_sets_for_model(InkModelKind kind);

/// All names of light_sets_for_model, flattened: the default preview set.
[[nodiscard]] std::vector<std::string> light_names_for_model(InkModelKind kind);

/// One light set as the map verify_print takes: primary ("red"/"green"/"blue") → light.
[[nodiscard]] Result<std::map<std::string, Light>> light_map(const std::vector<std::string>& names);

[[nodiscard]] std::string_view name(InkModelKind kind);
[[nodiscard]] std::optional<InkModelKind> parse_ink_model(std::string_view text);

}  // namespace ae::optics
