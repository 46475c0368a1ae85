// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/composite.h"

#include <algorithm>
#include <array>

namespace ae::render {

cv::Mat composite_cmy(const std::vector<InkedCoverage>& layers) {
  if (layers.empty() || layers.front().coverage == nullptr) return {};
  const cv::Size size = layers.front().coverage->size();
  for (const InkedCoverage& l : layers)
    if (l.coverage == nullptr || l.coverage->type() != CV_32FC1 || l.coverage->size() != size) return {};

  cv::Mat reflect(size, CV_32FC3, cv::Scalar(1, 1, 1));
  for (const InkedCoverage& l : layers) {
    const std::array<float, 3> k = optics::process_components(l.ink);
    for (int y = 0; y < size.height; ++y) {
      const float* c = l.coverage->ptr<float>(y);
      auto* r = reflect.ptr<cv::Vec3f>(y);
      for (int x = 0; x < size.width; ++x) {
        const float cov = std::clamp(c[x], 0.0f, 1.0f);
        for (int ch = 0; ch < 3; ++ch) r[x][ch] *= 1.0f - cov * k[static_cast<std::size_t>(ch)];
      }
    }
  }
  cv::Mat amount;
  cv::subtract(cv::Scalar(1, 1, 1), reflect, amount);
  return amount;
}

cv::Mat cmy_to_rgb(const cv::Mat& cmy) {
  if (cmy.type() != CV_32FC3) return {};
  cv::Mat rgb;
  cv::subtract(cv::Scalar(1, 1, 1), cmy, rgb);
  return rgb;
}

cv::Mat rgb8_to_cmy(const cv::Mat& rgb8_in_rgb_order) {
  if (rgb8_in_rgb_order.type() != CV_8UC3) return {};
  cv::Mat f;
  rgb8_in_rgb_order.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::Mat cmy;
  cv::subtract(cv::Scalar(1, 1, 1), f, cmy);
  return cmy;
}

}  // namespace ae::render
