// SPDX-License-Identifier: GPL-2.0-or-later
// PNG output for previews (RGB) and masks (grey), with the print resolution stored in the pHYs
// chunk so image viewers and layout tools show the physical size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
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

/// Fills row `y` (0 = top) with width × channels 8-bit samples (R, G, B order for 3 channels).
using PngRowSource = std::function<void(int y, std::uint8_t* row)>;

/// Encode an 8-bit image whose rows are made on demand, top to bottom, so a page never exists
/// as a whole in memory.
/// @param[in] channels  1 (grey) or 3 (R, G, B)
/// @param[in] dpi       as for encode_png_rgb; 0 = no pHYs
[[nodiscard]] Result<std::string> encode_png_rows(int width, int height, int channels, int dpi, const PngRowSource& row);

/// encode_png_rows, then write_file_atomically.
[[nodiscard]] Status write_png_rows(const std::filesystem::path& file, int width, int height, int channels, int dpi,
                                    const PngRowSource& row);

/// encode_png_rgb, then write_file_atomically.
[[nodiscard]] Status write_png_rgb(const std::filesystem::path& file, const cv::Mat& rgb, int dpi);

/// encode_png_gray, then write_file_atomically.
[[nodiscard]] Status write_png_gray(const std::filesystem::path& file, const cv::Mat& gray, int dpi = 0);

}  // namespace ae::print
