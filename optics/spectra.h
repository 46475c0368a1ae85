// SPDX-License-Identifier: GPL-2.0-or-later
// Reading the spectral data files of shared/data/spectra (color.md §7) and computing the
// relative luminance of the eight ink primaries under a light from them.
//
// File format: one "#" comment line (the source), then a header "nm,<column>,...", then one row
// per wavelength with a value for every column. The folder is always passed in.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/neugebauer.h"
#include "optics/spectrum.h"

namespace ae::optics {

/// One parsed spectra CSV.
struct SpectraTable {
  std::string source;                     ///< file name (for messages)
  std::string comment;                    ///< the "#" line without the "#"
  std::vector<std::string> columns;       ///< header names after "nm"
  std::vector<double> nm;                 ///< wavelengths, strictly increasing
  std::vector<std::vector<double>> data;  ///< data[column][row]

  /// The named column as a spectrum, or an error naming the file and the known columns.
  [[nodiscard]] Result<Spectrum> column(std::string_view name) const;
};

/// Parses CSV text. `source` names the file in errors: "failed to parse lee.csv: line 7: ...".
[[nodiscard]] Result<SpectraTable> parse_spectra_csv(std::string_view text, const std::string& source);

/// Reads and parses one file.
[[nodiscard]] Result<SpectraTable> load_spectra_csv(const std::filesystem::path& path);

/// Reflectance factors of the eight primaries (paper, C, M, Y, MY, CY, CM, CMY), flare included.
struct InkSpectra {
  std::string source;
  std::array<Spectrum, kPrimaryCount> reflectance;
};

/// Takes the eight columns from a table such as synthetic_process_inks.csv.
[[nodiscard]] Result<InkSpectra> ink_spectra_from(const SpectraTable& table);

/// The data files of shared/data/spectra that the simulator uses.
struct SpectralData {
  InkSpectra inks;        ///< synthetic_process_inks.csv
  SpectraTable lee;       ///< lee_filters_selected.csv
  SpectraTable wratten;   ///< wratten_tricolor.csv
};

/// Loads synthetic_process_inks.csv, lee_filters_selected.csv and wratten_tricolor.csv from `folder`.
[[nodiscard]] Result<SpectralData> load_spectral_data(const std::filesystem::path& folder);

/// Relative luminance of each primary under a light whose spectral power at the sheet is `light`
/// (lamp × filter, or an LED): Lᵢ = Σ Rᵢ(λ) S(λ) ȳ(λ) / Σ R_paper(λ) S(λ) ȳ(λ), summed every 5 nm
/// over the range of the ink data (400–700 nm). Flare is already in the ink reflectances.
/// Fails if the light has no luminous power inside that range.
[[nodiscard]] Result<Primaries> spectral_primaries(const InkSpectra& inks, const Spectrum& light);

}  // namespace ae::optics
