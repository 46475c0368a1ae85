// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer photocheck`: a photo of a real print (made with print2d --markers) under one light,
// rectified onto the print's page and judged with the simulator's figures: per layer the light
// reveals, the IoU (±1 px, optics::tolerant_overlap) of the dark region against the layer's mask;
// per other layer, its ghost contrast (leak). The dark threshold is midway between the measured
// background and the layer's measured ink, as the verifier does for its model.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "firmware_iface/core/result.h"
#include "optics/verify.h"

namespace ae::calibration {

/// The longest side the photo is judged at (masks are area-reduced to it): a phone photo of A4
/// has about this much detail, and it keeps an A4 300 dpi check at ~30 MB.
inline constexpr int kCheckMaxSide = 1200;

struct PhotoLayerFigures {
  std::string layer;
  double ink_level = 0;  ///< median relative luminance inside the mask
  double threshold = 0;  ///< dark below this: (background + ink_level) / 2
  double iou = 0, dice = 0;
  bool revealed = false;
};

struct PhotoCheck {
  std::string light;                            ///< "red", "green", "blue"
  double background = 0;                        ///< median relative luminance outside every layer, in the image area
  std::vector<PhotoLayerFigures> layers;        ///< the layers this light reveals
  std::map<std::string, double> leak_by_layer;  ///< ghost contrast of each other layer
  bool pass = false;
  std::vector<std::string> failures;
  cv::Mat relative;  ///< the rectified photo, paper = 1 (CV_32FC1, judged size)
};

/// Check a photo of a print.
/// @param[in] print_dir  a folder print2d --markers wrote (report.json with "markers", the masks)
/// @param[in] rgb8       the photo, CV_8UC3 R, G, B; `what` names it in errors
/// @param[in] light      "red", "green", "blue" or a coloured light's name
/// @return the figures (a failed check is a result), or an invalid_input / not_found error: no
///         report, a print without markers, a missing mask, markers not found, no layer for the light
[[nodiscard]] Result<PhotoCheck> photocheck(const std::filesystem::path& print_dir, const cv::Mat& rgb8,
                                            const std::string& what, const std::string& light,
                                            const optics::Thresholds& thresholds);

}  // namespace ae::calibration
