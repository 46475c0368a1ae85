// SPDX-License-Identifier: GPL-2.0-or-later
// PNG input for `edutainer verify`: the print and its masks as 8-bit images.
#pragma once

#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"

namespace ae::print {

enum class PngPixels { gray, rgb };

/// Read a PNG file as 8-bit samples (16-bit files are reduced, palettes expanded, alpha dropped).
/// @param[in] file    the PNG
/// @param[in] pixels  gray: CV_8UC1; rgb: CV_8UC3 in R, G, B order (not OpenCV's usual B, G, R)
/// @return the image, or an error naming the file (missing, not a PNG, truncated, too large)
[[nodiscard]] Result<cv::Mat> read_png(const std::filesystem::path& file, PngPixels pixels);

}  // namespace ae::print
