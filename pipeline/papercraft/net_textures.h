// SPDX-License-Identifier: GPL-2.0-or-later
// The printed texture of a packed net, one raster per page, as the SVG and PDF writers take it.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

namespace ae::papercraft {

/// Per page (index 0 = page 1) an optional texture: CV_32FC3, channels C, M, Y in [0, 1], the whole
/// page at `dpi` (round(mm / 25.4 * dpi) pixels each way), what print::render_cmyk_pdf takes. An
/// empty Mat (or a missing entry) is white paper.
struct NetTextures {
  std::vector<cv::Mat> pages;
  int dpi = 300;
};

}  // namespace ae::papercraft
