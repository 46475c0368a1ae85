// SPDX-License-Identifier: GPL-2.0-or-later
// Fiducial markers on a sheet: ArUco markers (OpenCV aruco, dictionary DICT_4X4_50) printed in
// C + M + Y, so they are dark under every light and a photo of the sheet under any one light can
// be rectified back to the sheet's millimetres. K stays 0: the sheet is CMY only. Pure functions
// over the page image; the positions go into report.json / chart.json.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/print/page.h"

namespace ae::print {

/// The ArUco dictionary of every marker we print: cv::aruco::DICT_4X4_50 (4 × 4 bits, 50 ids).
inline constexpr int kMarkerDictionary = 0;
/// Ids of the four markers print2d --markers puts on a sheet: top-left, top-right,
/// bottom-right, bottom-left (the calibration chart uses other ids, so the two are never mixed).
inline constexpr int kSheetMarkerIds[4] = {0, 1, 2, 3};
/// A marker is 6 × 6 cells (4 × 4 bits and a black border); one white cell around it is its quiet zone.
inline constexpr int kMarkerCells = 6;
/// White paper left between a sheet marker and the paper's edge, mm: most printers cannot print
/// the outer 3–5 mm, and a photo's table behind the sheet must not touch the marker.
inline constexpr double kMarkerEdgeMm = 4.0;
/// The smallest and largest sheet marker, mm.
inline constexpr double kMinMarkerMm = 5.0;
inline constexpr double kMaxMarkerMm = 15.0;

struct SheetMarker {
  int id = 0;
  double x_mm = 0, y_mm = 0;  ///< top-left corner of the black border, from the paper's top-left, mm
  double size_mm = 0;         ///< side of the black border, mm
};

/// The four markers of print2d --markers, in the corners of the page's margins: kMarkerEdgeMm
/// from each paper edge, 1 mm clear of the image area, as large as that leaves (≤ kMaxMarkerMm).
/// @return the markers (ids kSheetMarkerIds, in that order), or an invalid_input error when the
///         margins leave less than kMinMarkerMm (a margin under 10 mm)
[[nodiscard]] Result<std::vector<SheetMarker>> margin_markers(const PageSpec& spec);

/// Where a marker lands in a page raster at `dpi`: its black border's square, in pixels.
[[nodiscard]] cv::Rect marker_rect_px(const SheetMarker& marker, int dpi);

/// Draw the markers into a page: black cells C = M = Y = 1, white cells and a one-cell quiet zone
/// around each C = M = Y = 0 (bare paper).
/// @param[in,out] cmy  CV_32FC3 page (C, M, Y) at `dpi`
/// @return an invalid_input error for another image type, an unknown id (≥ 50), a marker outside
///         the page or smaller than kMarkerCells pixels
[[nodiscard]] Status draw_markers(cv::Mat& cmy, const std::vector<SheetMarker>& markers, int dpi);

/// Set each marker's square and quiet zone to bare paper, to judge a page as if it had none
/// (verify: the markers are dark under every light, but no layer's). Parts outside the page are ignored.
void erase_markers(cv::Mat& cmy, const std::vector<SheetMarker>& markers, int dpi);

/// [{"id", "x_mm", "y_mm", "size_mm"}, ...] and back; errors name the entry.
[[nodiscard]] nlohmann::json markers_to_json(const std::vector<SheetMarker>& markers);
[[nodiscard]] Result<std::vector<SheetMarker>> markers_from_json(const nlohmann::json& json);

}  // namespace ae::print
