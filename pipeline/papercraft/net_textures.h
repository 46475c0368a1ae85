// SPDX-License-Identifier: GPL-2.0-or-later
// The printed texture of a net's pages, as the texture stage makes it and the writers (SVG, PDF)
// take it (contract C). Its own header so the writers need not include the texture stage.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace ae::papercraft {

/// Per page optional texture: CV_32FC3, channels C, M, Y in [0,1], the whole page raster at `dpi`
/// (round(mm/25.4*dpi) pixels each way), exactly what print::render_cmyk_pdf takes. Empty = white paper.
struct NetTextures {
  std::vector<cv::Mat> pages;
  int dpi = 300;
};

}  // namespace ae::papercraft
