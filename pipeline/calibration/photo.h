// SPDX-License-Identifier: GPL-2.0-or-later
// Photos in and out: a phone's JPEG (libjpeg) or a PNG (print::read_png) as 8-bit R, G, B, its
// linear light (sRGB decoding), and JPEG encoding for the synthetic test photos.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"

namespace ae::calibration {

/// The largest photo read: 200 MB of file, 100 megapixels.
inline constexpr std::uintmax_t kMaxPhotoBytes = 200U << 20;
inline constexpr long long kMaxPhotoPixels = 100'000'000;

/// Read a JPEG or PNG photo (told apart by their signatures, not by the name).
/// @return CV_8UC3 in R, G, B order, or an error naming the file (missing, a folder, not a JPEG
///         or PNG, truncated or corrupt, too large)
[[nodiscard]] Result<cv::Mat> read_photo(const std::filesystem::path& file);

/// Decode JPEG bytes (`what` names them in errors). Greyscale JPEGs come out with R = G = B.
[[nodiscard]] Result<cv::Mat> decode_jpeg(const std::string& bytes, const std::string& what);

/// Encode CV_8UC3 R, G, B as a baseline JPEG (4:2:0 chroma, as phones do) at quality 1..100.
[[nodiscard]] Result<std::string> encode_jpeg(const cv::Mat& rgb8, int quality);

/// sRGB-decoded linear light, CV_32FC3 in [0, 1], same channel order as the input (CV_8UC3).
[[nodiscard]] cv::Mat srgb_to_linear(const cv::Mat& rgb8);

}  // namespace ae::calibration
