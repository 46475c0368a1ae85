// SPDX-License-Identifier: GPL-2.0-or-later
// Reads back the one DeviceCMYK image of a print.pdf that write_cmyk_pdf wrote, so that `edutainer
// verify` can check the PDF against print.png. Not a PDF reader: it knows the one shape libharu
// gives our file (plain-text dictionaries, PDF 1.3, no object streams, one 8-bit /DeviceCMYK image
// XObject, Flate) and refuses anything else. Bounded: the inflated image is never larger than
// its /Width x /Height x 4, and both sides are at most kMaxPdfImageSide.
#pragma once

#include <filesystem>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"

namespace ae::print {

/// The largest image side read back (1200 dpi A3 is 14031 x 19843 px).
inline constexpr int kMaxPdfImageSide = 32768;
/// The largest PDF file read back.
inline constexpr std::size_t kMaxPdfBytes = std::size_t{1} << 30;

/// The image of a PDF held in memory: pure, for tests and fuzzing.
/// @param[in] pdf  the file's bytes
/// @return CV_8UC4 (C, M, Y, K), one row per image row; an invalid_input error saying what is
///         missing or wrong (no image, two images, not DeviceCMYK, not 8 bits, not Flate,
///         truncated or corrupt stream, sizes out of range)
[[nodiscard]] Result<cv::Mat> parse_cmyk_pdf_image(std::string_view pdf);

/// parse_cmyk_pdf_image of a file; errors name the file.
[[nodiscard]] Result<cv::Mat> read_cmyk_pdf_image(const std::filesystem::path& file);

}  // namespace ae::print
