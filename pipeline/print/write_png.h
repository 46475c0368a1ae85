// SPDX-License-Identifier: GPL-2.0-or-later
// PNG output for previews (RGB) and masks (grey), with the print resolution stored in the pHYs
// chunk so image viewers and layout tools show the physical size.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"

namespace ae::print {

/// Encode an RGB image as an 8-bit PNG (in memory). Values are written as given, clamped to
/// [0, 1] and scaled by 255 with rounding; no transfer curve is applied, so pass display values.
/// @param[in] rgb  CV_32FC3, channels R, G, B in [0, 1] (NaN becomes 0)
/// @param[in] dpi  resolution for pHYs (pixels per metre = round(dpi / 0.0254)); 0 = no pHYs
/// @return the PNG bytes, or an error for a wrong type, an empty image or a negative dpi
[[nodiscard]] Result<std::string> encode_png_rgb(const cv::Mat& rgb, int dpi);

/// Encode a mask as an 8-bit grey PNG.
/// @param[in] gray  CV_8UC1 (as is) or CV_32FC1 in [0, 1] (scaled by 255, clamped)
/// @param[in] dpi   as for encode_png_rgb; 0 = no pHYs
[[nodiscard]] Result<std::string> encode_png_gray(const cv::Mat& gray, int dpi = 0);

/// encode_png_rgb, then write_file_atomically.
[[nodiscard]] Status write_png_rgb(const std::filesystem::path& file, const cv::Mat& rgb, int dpi);

/// encode_png_gray, then write_file_atomically.
[[nodiscard]] Status write_png_gray(const std::filesystem::path& file, const cv::Mat& gray, int dpi = 0);

}  // namespace ae::print
