// SPDX-License-Identifier: GPL-2.0-or-later
// The print master: a one-page PDF holding the sheet as a single DeviceCMYK image with K = 0
// (color.md §4: separations straight from the composite, no ICC conversion), plus a vector
// legend strip and optional crop marks. Byte-deterministic: no dates, no IDs, fixed producer.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/print/legend.h"
#include "pipeline/print/page.h"

namespace ae::print {

/// The /Producer and /Creator of every PDF we write.
inline constexpr const char* kPdfProducer = "Anatomical Edutainer";

/// Make the PDF in memory.
///
/// Page: MediaBox = the paper in points (mm / 25.4 * 72), grown by layout.bleed_mm on each side
/// when crop marks are on; TrimBox and BleedBox = the paper (the artwork has no bleed).
/// Image: one 8-bit /DeviceCMYK image XObject, Flate compressed, C, M, Y from `cmy` and K = 0,
/// placed at exactly spec.dpi with its top-left corner on the paper's top-left corner.
/// Legend: drawn in layout.legend_area_px over a knocked-out (ink-free) strip: per entry a swatch
/// of the entry's process inks (K = 0) and "light: structure (ink)"; a scale bar when
/// legend.mm_per_pixel_of_model > 0; title, notes and attribution. Text and rules are 100 % K.
///
/// @param[in] cmy     CV_32FC3, channels C, M, Y in [0, 1] (clamped; NaN = 0), layout.width_px
///                    x layout.height_px (the whole paper, margins included)
/// @param[in] layout  from layout_page(spec)
/// @param[in] spec    the page spec the layout came from (dpi, crop marks)
/// @param[in] legend  what the strip says; an empty legend draws nothing
/// @return the PDF bytes, or an error naming what did not fit or what libharu refused
[[nodiscard]] Result<std::string> render_cmyk_pdf(const cv::Mat& cmy, const PageLayout& layout, const PageSpec& spec,
                                                  const Legend& legend);

/// Whether `legend` fits the strip of `layout`, as render_cmyk_pdf would draw it, without the
/// image: cheap, for checking a run before its work starts.
/// @return render_cmyk_pdf's error for the legend (an entry, the title or the notes do not fit),
///         with kind invalid_input
[[nodiscard]] Status check_legend_fits(const PageLayout& layout, const PageSpec& spec, const Legend& legend);

/// render_cmyk_pdf, then write_file_atomically(file): no half-written PDF on failure.
[[nodiscard]] Status write_cmyk_pdf(const std::filesystem::path& file, const cv::Mat& cmy, const PageLayout& layout,
                                    const PageSpec& spec, const Legend& legend);

}  // namespace ae::print
