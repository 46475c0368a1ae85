// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/brighten.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

namespace ae::render {

namespace {

Status check(const LayerImage& layer, const BrightenOptions& options) {
  const cv::Mat& d = layer.density;
  const cv::Mat& m = layer.mask;
  if (d.empty()) return fail(ErrorKind::invalid_input, "the rendered density is empty");
  if (d.type() != CV_32FC1 || m.type() != CV_8UC1)
    return fail(ErrorKind::invalid_input, fmt::format("density must be CV_32FC1 and mask CV_8UC1, got types {} and {}",
                                                      d.type(), m.type()));
  if (d.size() != m.size())
    return fail(ErrorKind::invalid_input, fmt::format("density is {}x{} but mask is {}x{}", d.cols, d.rows, m.cols, m.rows));
  if (!std::isfinite(options.floor) || !std::isfinite(options.gamma) || !std::isfinite(options.normalise_percentile) ||
      options.gamma <= 0)
    return fail(ErrorKind::invalid_input, fmt::format("options must be finite with gamma > 0 (floor {}, gamma {}, "
                                                      "percentile {})", options.floor, options.gamma,
                                                      options.normalise_percentile));
  return ok();
}

// `out` may be layer.density itself: each pixel is read once, then written.
void brighten_into(const LayerImage& layer, const BrightenOptions& options, cv::Mat& out) {
  const cv::Mat& d = layer.density;
  const cv::Mat& m = layer.mask;

  std::vector<float> inside;
  inside.reserve(static_cast<std::size_t>(cv::countNonZero(m)));
  for (int y = 0; y < d.rows; ++y) {
    const float* dr = d.ptr<float>(y);
    const std::uint8_t* mr = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < d.cols; ++x)
      if (mr[x] != 0) inside.push_back(dr[x]);
  }
  double dp = 0;
  if (!inside.empty()) {
    const double q = std::clamp(options.normalise_percentile, 0.0, 1.0);
    const auto k = static_cast<std::size_t>(std::llround(q * static_cast<double>(inside.size() - 1)));
    std::nth_element(inside.begin(), inside.begin() + static_cast<std::ptrdiff_t>(k), inside.end());
    dp = inside[k];
  }

  const float floor_ = static_cast<float>(std::clamp(options.floor, 0.0, 1.0));
  const float gamma = static_cast<float>(options.gamma);
  const float inv_dp = dp > 1e-12 ? static_cast<float>(1.0 / dp) : 0.0f;
  cv::parallel_for_(cv::Range(0, d.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const float* dr = d.ptr<float>(y);
      const std::uint8_t* mr = m.ptr<std::uint8_t>(y);
      float* o = out.ptr<float>(y);
      for (int x = 0; x < d.cols; ++x) {
        if (mr[x] == 0) {
          o[x] = 0.0f;
          continue;
        }
        const float r = std::max(dr[x], 0.0f) * inv_dp;
        const float v = floor_ + (1.0f - floor_) * (r > 0 ? std::pow(r, gamma) : 0.0f);
        o[x] = std::clamp(v, 0.0f, 1.0f);
      }
    }
  });
}

}  // namespace

Result<cv::Mat> brighten(const LayerImage& layer, const BrightenOptions& options) {
  AE_TRY(check(layer, options), "failed to brighten");
  cv::Mat out(layer.density.size(), CV_32FC1);  // every pixel written (parallel first touch)
  brighten_into(layer, options, out);
  return out;
}

Status brighten_in_place(LayerImage& layer, const BrightenOptions& options) {
  AE_TRY(check(layer, options), "failed to brighten");
  brighten_into(layer, options, layer.density);
  return ok();
}

}  // namespace ae::render
