// SPDX-License-Identifier: GPL-2.0-or-later
// Turn a layer's X-ray density into ink coverage: one pure ink tone per structure.
//
// The seed paper's "optimizedBrighten" (rendering-and-papercraft.md §4) thresholds a shaded colour
// render so that shadows become solid ink, the background paper, and the other two channels stay
// clean. We have the density itself, so the same goal is a pure function of one channel:
//
//   coverage(p) = 0                                               outside the silhouette mask
//   coverage(p) = clamp(floor + (1 − floor) · (D(p) / D_p)^gamma, 0, 1)   inside
//
// with D_p the `normalise_percentile` quantile of D over the mask. The floor guarantees that every
// part of a structure carries enough ink to read dark under its revealing light (thin, face-on parts
// too), the normalisation spends the full ink range on the structure's own density range, and
// gamma < 1 lifts the mid-tones. The result never mixes inks, so no muddy greys appear.
// Pure, image in / image out: the papercraft stage reuses it on texture tiles.
#pragma once

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/render/render_layers.h"

namespace ae::render {

struct BrightenOptions {
  double floor = 0.55;  // minimum ink coverage anywhere inside the silhouette, so every part of a
                        // structure reads as dark under its light
  double gamma = 0.8;
  double normalise_percentile = 0.99;  // in (0, 1]
};

/// @param[in] layer    density (CV_32FC1, [0, 1]) and mask (CV_8UC1, 0/255) of the same size
/// @param[in] options  floor, gamma, percentile
/// @return ink coverage, CV_32FC1 in [0, 1], same size (0 outside the mask; `floor` everywhere inside
///         when the layer has no density); an invalid_input error when the inputs are empty or
///         mismatched or an option is not finite (gamma must be > 0)
[[nodiscard]] Result<cv::Mat> brighten(const LayerImage& layer, const BrightenOptions& options);

/// brighten, with the coverage written over layer.density (saves a page-sized image per layer).
/// @return brighten's error, leaving the layer untouched
[[nodiscard]] Status brighten_in_place(LayerImage& layer, const BrightenOptions& options);

}  // namespace ae::render
