// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/composite.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace ae::render {

// Pages are large (A4 at 300 dpi: 8.7 Mpx, 104 MB per 3-channel float image) and first-touching
// fresh memory is costly, so each function allocates its output once and fills it in one parallel
// pass over rows, without temporaries.

bool composite_cmy_into(const std::vector<InkedCoverage>& layers, cv::Mat out) {
  if (layers.empty() || layers.front().coverage == nullptr) return false;
  const cv::Size size = layers.front().coverage->size();
  if (out.type() != CV_32FC3 || out.size() != size) return false;
  std::vector<std::array<float, 3>> components;
  for (const InkedCoverage& l : layers) {
    if (l.coverage == nullptr || l.coverage->type() != CV_32FC1 || l.coverage->size() != size) return false;
    components.push_back(optics::process_components(l.ink));
  }
  cv::parallel_for_(cv::Range(0, size.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      auto* amount = out.ptr<cv::Vec3f>(y);
      for (int x = 0; x < size.width; ++x) amount[x] = cv::Vec3f(1, 1, 1);  // reflectance so far
      for (std::size_t i = 0; i < layers.size(); ++i) {
        const float* c = layers[i].coverage->ptr<float>(y);
        const std::array<float, 3>& k = components[i];
        for (int x = 0; x < size.width; ++x) {
          const float cov = std::clamp(c[x], 0.0f, 1.0f);
          for (int ch = 0; ch < 3; ++ch) amount[x][ch] *= 1.0f - cov * k[static_cast<std::size_t>(ch)];
        }
      }
      for (int x = 0; x < size.width; ++x)
        for (int ch = 0; ch < 3; ++ch) amount[x][ch] = 1.0f - amount[x][ch];  // amount = 1 − reflectance
    }
  });
  return true;
}

cv::Mat composite_cmy(const std::vector<InkedCoverage>& layers) {
  if (layers.empty() || layers.front().coverage == nullptr) return {};
  cv::Mat amount(layers.front().coverage->size(), CV_32FC3);
  if (!composite_cmy_into(layers, amount)) return {};
  return amount;
}

cv::Mat cmy_to_rgb(const cv::Mat& cmy) {
  if (cmy.type() != CV_32FC3) return {};
  cv::Mat rgb(cmy.size(), CV_32FC3);
  cv::parallel_for_(cv::Range(0, cmy.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const auto* in = cmy.ptr<cv::Vec3f>(y);
      auto* out = rgb.ptr<cv::Vec3f>(y);
      for (int x = 0; x < cmy.cols; ++x) out[x] = cv::Vec3f(1 - in[x][0], 1 - in[x][1], 1 - in[x][2]);
    }
  });
  return rgb;
}

void cmy_row_to_rgb8(const cv::Vec3f* cmy, int count, std::uint8_t* rgb8) {
  for (int x = 0; x < count; ++x, rgb8 += 3)
    for (int i = 0; i < 3; ++i) rgb8[i] = cv::saturate_cast<std::uint8_t>((1.0F - cmy[x][i]) * 255.0F);
}

cv::Mat rgb8_to_cmy(const cv::Mat& rgb8_in_rgb_order) {
  const cv::Mat& rgb = rgb8_in_rgb_order;
  if (rgb.type() != CV_8UC3) return {};
  cv::Mat cmy(rgb.size(), CV_32FC3);
  cv::parallel_for_(cv::Range(0, rgb.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const auto* in = rgb.ptr<cv::Vec3b>(y);
      auto* out = cmy.ptr<cv::Vec3f>(y);
      for (int x = 0; x < rgb.cols; ++x)
        for (int ch = 0; ch < 3; ++ch) out[x][ch] = 1.0f - static_cast<float>(in[x][ch]) / 255.0f;
    }
  });
  return cmy;
}

}  // namespace ae::render
