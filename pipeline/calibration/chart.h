// SPDX-License-Identifier: GPL-2.0-or-later
// The calibration chart: a patch layout the software knows (ramps of C, M and Y from 0 to 100 %,
// the eight Neugebauer solids paper, C, M, Y, MY, CY, CM, CMY twice, mid-tone overprints) and
// four ArUco markers in C + M + Y at known millimetres. K = 0 everywhere. Pure: no I/O.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/print/markers.h"
#include "pipeline/print/page.h"

namespace ae::calibration {

/// Marker ids of the chart by paper: A4 10–13, A3 14–17, Letter 18–21 (top-left, top-right,
/// bottom-right, bottom-left), so a photo tells its chart's paper and is never taken for a print.
[[nodiscard]] int chart_first_marker_id(print::PaperSize size);
inline constexpr double kChartMarkerMm = 20.0;
inline constexpr double kPatchMm = 12.0;       ///< side of a patch
inline constexpr double kPatchPitchMm = 15.0;  ///< patch + 3 mm of paper between patches

struct Patch {
  std::string name;            ///< "C40", "MY", "C50M50Y50", "paper"
  double c = 0, m = 0, y = 0;  ///< ink amounts in [0, 1]
  double x_mm = 0, y_mm = 0;   ///< top-left corner, from the paper's top-left
};

struct Chart {
  print::PageSpec spec;  ///< portrait paper, 10 mm margins, a small legend strip (title, instructions)
  print::PageLayout layout;
  std::vector<Patch> patches;
  std::vector<print::SheetMarker> markers;  ///< in the image area's corners
};

/// The chart for a paper size at a raster resolution (72..1200 dpi; 300 to print, ~72 for tests).
[[nodiscard]] Result<Chart> make_chart(print::PaperSize size, int dpi);

/// The chart whose markers have ids first..first+3, at `dpi`; not_found for other ids.
[[nodiscard]] Result<Chart> chart_for_marker(int first_id, int dpi);

/// The chart's page: CV_32FC3 (C, M, Y) at spec.dpi, bare paper (0) outside patches and markers.
[[nodiscard]] Result<cv::Mat> render_chart(const Chart& chart);

/// chart.json: {format, paper, width_mm, height_mm, dpi, marker_dictionary, markers[], patch_mm,
/// patches[{name, c, m, y, x_mm, y_mm}]}.
[[nodiscard]] nlohmann::json chart_to_json(const Chart& chart);

/// The names of the solid patches in Primary order: paper, C, M, Y, MY, CY, CM, CMY.
[[nodiscard]] const std::vector<std::string>& solid_patch_names();

}  // namespace ae::calibration
