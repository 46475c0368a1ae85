// SPDX-License-Identifier: GPL-2.0-or-later
// From a photo of a sheet to the sheet's own millimetres: find its four ArUco markers, fit the
// homography from their 16 corners, warp the photo's linear light onto the sheet, and take out
// the light's unevenness (vignetting, a lamp off to one side) by a smooth paper field fitted to
// bare-paper regions.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/print/markers.h"

namespace ae::calibration {

/// Corners of each marker found, by id, in photo pixels (top-left, top-right, bottom-right,
/// bottom-left of the marker as printed). An id seen twice is kept out (ambiguous).
using FoundMarkers = std::map<int, std::array<cv::Point2f, 4>>;

/// Find DICT_4X4_50 markers in an 8-bit R, G, B photo. Works on the brightest channel, so a sheet
/// under a deep blue light is as clear as under white; photos over 2000 px are searched downscaled,
/// smaller ones again at twice the size when fewer than four markers were found.
[[nodiscard]] FoundMarkers find_markers(const cv::Mat& rgb8);

/// The homography from photo pixels to a sheet raster at px_per_mm (pixel (i, j) covers mm
/// [i, i+1) / px_per_mm), from the corners of the `expected` markers.
/// @param[in] what  names the photo in errors
/// @return the 3 × 3 CV_64F matrix, or an invalid_input error naming the photo and the markers
///         missing ("found 3 of the 4 markers (missing 13)...")
[[nodiscard]] Result<cv::Mat> sheet_homography(const FoundMarkers& found,
                                               const std::vector<print::SheetMarker>& expected, double px_per_mm,
                                               const std::string& what);

/// Warp a CV_32FC3 linear image with `homography` to a sheet raster of `size` (linear interpolation).
[[nodiscard]] cv::Mat warp_to_sheet(const cv::Mat& linear, const cv::Mat& homography, cv::Size size);

/// The light level of each pixel for a measurement: linear R, G, B projected on the paper's colour
/// (weights = paper's R, G, B). Under one light, paper and inks differ by a factor common to the
/// channels the light has, whatever the white balance, so its ratio to paper's is the sheet's
/// relative luminance; channels the light lacks (noise only) get little weight.
[[nodiscard]] cv::Mat light_level(const cv::Mat& linear, const cv::Vec3d& paper_colour);

/// The per-channel median of a CV_32FC3 image where `mask` is non-zero (every 2nd pixel each way).
[[nodiscard]] cv::Vec3d masked_median(const cv::Mat& image, const cv::Mat& mask);

/// A smooth field (2-D quadratic in x, y, least squares with one round of outlier rejection)
/// fitted to `image` where `paper` is non-zero: the paper's brightness at every pixel.
/// @return CV_32FC1 of image's size, or an error when there are fewer than 50 paper pixels or the
///         field is not positive
[[nodiscard]] Result<cv::Mat> paper_field(const cv::Mat& image, const cv::Mat& paper);

/// A robust reading of a region: the median of each channel of `image` (CV_32FC1 or CV_32FC3)
/// inside the inner `fraction` of rect (a window that keeps clear of blurred edges).
[[nodiscard]] cv::Vec3d robust_median(const cv::Mat& image, const cv::Rect& rect, double fraction);

}  // namespace ae::calibration
