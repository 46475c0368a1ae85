// SPDX-License-Identifier: GPL-2.0-or-later
// The files of a print set, one entry each: print.pdf, print.png, a preview per judging light and
// a mask per layer. print2d writes them through OutputSet; verify checks the same list. A new
// output format is one more entry in print_writers.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "pipeline/print/legend.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/page.h"

namespace ae::app {

struct LayerMask {
  std::string layer;  ///< the layer's name
  cv::Mat mask;       ///< CV_8UC1 of the page's size, 255 inside
};

/// What the writers read: the finished page.
struct PrintedPage {
  cv::Mat cmy;                    ///< CV_32FC3 (C, M, Y) of the whole paper
  print::PageLayout layout;
  print::PageSpec spec;
  print::Legend legend;
  std::vector<LayerMask> masks;   ///< in recipe order
};

/// A preview's file and the light it shows the page under (measured inks).
struct PreviewOutput {
  std::string file;   ///< "preview-red.png"
  std::string light;  ///< "red-led"
};

/// The previews of a print set, in a stable order.
[[nodiscard]] const std::vector<PreviewOutput>& preview_outputs();

/// "mask-NAME.png".
[[nodiscard]] std::string mask_file(const std::string& layer);

/// Every output of `page` (one mask entry per layer), report.json aside (it is written last, with
/// the verdicts).
[[nodiscard]] std::vector<print::OutputWriter<PrintedPage>> print_writers(const PrintedPage& page);

}  // namespace ae::app
