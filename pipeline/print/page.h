// SPDX-License-Identifier: GPL-2.0-or-later
// Page geometry for print output: paper sizes, margins, the anatomy area and the legend strip,
// in millimetres and in pixels at the print resolution. Pure functions, no I/O.
#pragma once

#include <optional>
#include <string_view>

#include <opencv2/core/types.hpp>

#include "firmware_iface/core/result.h"

namespace ae::print {

enum class PaperSize { a4, a3, letter };

/// "A4", "a4", "A3", "letter", "Letter" (case-insensitive); nullopt for anything else.
[[nodiscard]] std::optional<PaperSize> parse_paper_size(std::string_view text);

/// "a4", "a3", "letter".
[[nodiscard]] std::string_view paper_size_name(PaperSize size);

enum class Orientation { portrait, landscape };

/// Extra room around the paper on each side when crop marks are on (mm). The PDF MediaBox grows
/// by this much on every side and the TrimBox stays the paper size; the marks sit in this band.
inline constexpr double kCropMarkBleedMm = 10.0;

/// The smallest anatomy area layout_page accepts, in mm each way.
inline constexpr double kMinImageAreaMm = 10.0;

struct PageSpec {
  PaperSize size = PaperSize::a4;
  Orientation orientation = Orientation::portrait;
  double margin_mm = 10;          ///< white border on every side of the paper, mm
  int dpi = 300;                  ///< raster resolution, 72..1200
  bool crop_marks = false;        ///< K hairlines outside the trim box; enlarges the PDF page
  bool markers = false;           ///< four ArUco markers in the margins' corners (print/markers.h), for photocheck
  double legend_height_mm = 22;   ///< strip at the bottom, inside the margins; 0 = no legend
};

struct PageLayout {
  double width_mm = 0;   ///< paper (trim) size after orientation, mm
  double height_mm = 0;
  int width_px = 0;      ///< whole paper at dpi: round(mm / 25.4 * dpi); A4 at 300 dpi = 2480 x 3508
  int height_px = 0;
  cv::Rect image_area_px;   ///< where the anatomy goes: inside the margins, above the legend strip
  cv::Rect legend_area_px;  ///< the legend strip: inside the margins at the bottom (may be empty)
  double bleed_mm = 0;      ///< MediaBox room outside the paper on each side (kCropMarkBleedMm or 0)
};

/// Lay out one page. All rectangles are in pixels of the page raster, origin top-left.
/// @param[in] spec  paper, orientation, margins (mm), dpi, crop marks, legend height (mm)
/// @return the layout, or an error when the dpi is outside 72..1200, a length is negative or not
///         finite, or the margins and legend leave less than kMinImageAreaMm for the anatomy
[[nodiscard]] Result<PageLayout> layout_page(const PageSpec& spec);

/// mm -> pixels at dpi, rounded to the nearest pixel.
[[nodiscard]] int mm_to_px(double mm, int dpi);

}  // namespace ae::print
