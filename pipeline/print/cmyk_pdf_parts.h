// SPDX-License-Identifier: GPL-2.0-or-later
// Internal to the PDF writers (print::render_cmyk_pdf, papercraft's net.pdf): the parts of a
// DeviceCMYK PDF that every such document shares, so the image goes in one way only.
#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/print/hpdf_doc.h"

namespace ae::print {

/// `cmy` (CV_32FC3, C, M, Y in [0, 1], clamped, NaN = 0) as an 8-bit /DeviceCMYK image XObject of
/// `doc` with K = 0, Flate compressed at a fast level. Draw it with HPDF_Page_DrawImage.
[[nodiscard]] Result<HPDF_Image> add_cmyk_image(const HpdfDoc& doc, const cv::Mat& cmy);

/// The serialised document's bytes (errors: what libharu refused).
[[nodiscard]] Result<std::string> read_document(const HpdfDoc& doc);

}  // namespace ae::print
