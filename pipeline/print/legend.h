// SPDX-License-Identifier: GPL-2.0-or-later
// What the legend strip of a printed sheet says: which light reveals which structure in which
// ink, the print's scale, title, attribution and notes. Plain data plus pure helpers for the
// wording; drawing is in write_cmyk_pdf.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ae::print {

struct LegendEntry {
  std::string light;                   ///< how to look, e.g. "red light / red filter"
  std::string structure;               ///< what appears, e.g. "bones"
  std::array<float, 3> swatch_cmy{};   ///< the ink of that structure, C, M, Y coverage in [0, 1]
};

struct Legend {
  std::vector<LegendEntry> entries;
  /// The print's scale: model millimetres per page millimetre (2 = the print is half size).
  /// 0 = unknown (a perspective view has no single scale): no scale bar.
  double mm_per_pixel_of_model = 0;
  std::string attribution;              ///< data source and licence, small type
  std::string title;                    ///< bold, top of the strip
  std::vector<std::string> notes;       ///< e.g. mixed-ink warnings, small type
};

/// The ink names of a swatch: the components at or above 0.5, e.g. "cyan", "magenta + yellow";
/// "light cyan" etc. when only tints are present; "no ink" for white.
/// @param[in] cmy  coverage per ink in [0, 1]
[[nodiscard]] std::string ink_name(const std::array<float, 3>& cmy);

/// The legend's note naming the lights a compensated sheet is made for: "made for: LEDs (630, 525,
/// 460 nm)"; "made for: the lights it was computed for" when the label is empty.
[[nodiscard]] std::string made_for_note(const std::string& light_set_label);

/// "red light / red filter: bones (cyan)".
[[nodiscard]] std::string entry_label(const LegendEntry& entry);

struct ScaleBar {
  double model_mm = 0;   ///< the length the bar stands for on the model, a 1-2-5 value
  double page_mm = 0;    ///< its drawn length on the paper
  std::string label;     ///< "50 mm", "1 mm", "200 mm"
  std::string scale;     ///< "scale 1:2", "scale 2.5:1", "scale 1:1"
};

/// Pick the longest 1-2-5 bar (1, 2, 5, 10, 20, 50 ... model mm) whose page length fits.
/// @param[in] model_mm_per_page_mm  the print's scale; <= 0 or not finite: no bar
/// @param[in] max_page_mm           the room for the bar on the page, mm (> 0)
/// @return the bar, or nullopt when the scale is unknown or the room is not positive
[[nodiscard]] std::optional<ScaleBar> choose_scale_bar(double model_mm_per_page_mm, double max_page_mm);

}  // namespace ae::print
