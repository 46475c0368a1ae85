// SPDX-License-Identifier: GPL-2.0-or-later
// Subtractive compositing of inked layers, and conversions between ink amounts and light images.
// Channel orders: ink images are (C, M, Y); light images are (R, G, B). Never OpenCV's BGR.
//
// A layer with coverage c printed in an ink with process components (k_C, k_M, k_Y) ∈ {0,1}³
// (optics::process_components) transmits 1 − c·k_k in channel k. Layers multiply:
//   reflectance_k = Π_layers (1 − c · k_k),   amount_k = 1 − reflectance_k,
// so with R,G,B = 1 − C,M,Y the light image is the product of the layers' filters, in float.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include <vector>

#include "firmware_iface/core/result.h"
#include "optics/ink.h"

namespace ae::render {

struct InkedCoverage {
  const cv::Mat* coverage;  // CV_32FC1 in [0, 1]
  optics::Ink ink;
};

/// @param[in] layers  coverages of equal size with their inks (null coverages are an error)
/// @return CV_32FC3 (C, M, Y) ink amounts in [0, 1]; an invalid_input error naming the layer when
///         `layers` is empty, a coverage is null, not CV_32FC1, or of a different size than the first
[[nodiscard]] Result<cv::Mat> composite_cmy(const std::vector<InkedCoverage>& layers);

/// composite_cmy into an existing image, e.g. the image area of a page (a view into it).
/// @param[out] out  CV_32FC3 of the coverages' size; its pixels are overwritten
/// @return an error, leaving `out` untouched, for the inputs composite_cmy rejects or a wrong `out`
[[nodiscard]] Status composite_cmy_into(const std::vector<InkedCoverage>& layers, cv::Mat out);

/// A whole page: composite_cmy of the layers in `area`, bare paper (0, 0, 0) around it, made in
/// one parallel pass over rows. A fresh page-sized image is costly to first touch (A4 at 300 dpi:
/// 104 MB, about 0.18 s on one core here), so it is not zero-filled first: each pixel is written
/// once, by the core that makes its row.
/// @param[in] page_size  the page in pixels
/// @param[in] area       where the layers go: inside the page, of the coverages' size
/// @return CV_32FC3 (C, M, Y) of page_size; an invalid_input error for the inputs composite_cmy
///         rejects or an area that is not the coverages' size inside the page
[[nodiscard]] Result<cv::Mat> composite_cmy_page(const std::vector<InkedCoverage>& layers, cv::Size page_size,
                                                 cv::Rect area);

/// @param[in] cmy  CV_32FC3 (C, M, Y) in [0, 1]
/// @return CV_32FC3 (R, G, B) = 1 − (C, M, Y); an error for another type
[[nodiscard]] Result<cv::Mat> cmy_to_rgb(const cv::Mat& cmy);

/// One row of cmy_to_rgb as 8-bit R, G, B (× 255, rounded, clamped), for streamed PNG output.
/// @param[in]  cmy    `count` pixels of (C, M, Y)
/// @param[out] rgb8   3 × count bytes
void cmy_row_to_rgb8(const cv::Vec3f* cmy, int count, std::uint8_t* rgb8);

/// For the verifier that reads print.png back (convert OpenCV's BGR to RGB before calling).
/// @param[in] rgb8_in_rgb_order  CV_8UC3 (R, G, B)
/// @return CV_32FC3 (C, M, Y) = 1 − (R, G, B) / 255; an error for another type
[[nodiscard]] Result<cv::Mat> rgb8_to_cmy(const cv::Mat& rgb8_in_rgb_order);

}  // namespace ae::render
