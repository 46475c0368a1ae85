// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/composite.h"

#include <algorithm>
#include <array>
#include <cstdint>

#include <fmt/format.h>

namespace ae::render {

namespace {

std::string size_text(const cv::Mat& m) { return fmt::format("{}x{}", m.cols, m.rows); }

Status check_layers(const std::vector<InkedCoverage>& layers) {
  if (layers.empty()) return fail(ErrorKind::invalid_input, "failed to composite: no layers");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const cv::Mat* c = layers[i].coverage;
    if (c == nullptr) return fail(ErrorKind::invalid_input, fmt::format("failed to composite: layer {} has no coverage", i));
    if (c->type() != CV_32FC1)
      return fail(ErrorKind::invalid_input, fmt::format("failed to composite: layer {} is not CV_32FC1 (type {})", i, c->type()));
    if (c->size() != layers.front().coverage->size())
      return fail(ErrorKind::invalid_input, fmt::format("failed to composite: layer {} is {} but layer 0 is {}", i,
                                                        size_text(*c), size_text(*layers.front().coverage)));
  }
  return ok();
}

}  // namespace

// Pages are large (A4 at 300 dpi: 8.7 Mpx, 104 MB per 3-channel float image) and first-touching
// fresh memory is costly, so each function allocates its output once and fills it in one parallel
// pass over rows, without temporaries.

namespace {

std::vector<std::array<float, 3>> components_of(const std::vector<InkedCoverage>& layers) {
  std::vector<std::array<float, 3>> components;
  for (const InkedCoverage& l : layers) components.push_back(optics::process_components(l.ink));
  return components;
}

// Row y of the layers' composite into `amount` (the coverages' width).
void composite_row(const std::vector<InkedCoverage>& layers, const std::vector<std::array<float, 3>>& components, int y,
                   cv::Vec3f* amount) {
  const int width = layers.front().coverage->cols;
  for (int x = 0; x < width; ++x) amount[x] = cv::Vec3f(1, 1, 1);  // reflectance so far
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const float* c = layers[i].coverage->ptr<float>(y);
    const std::array<float, 3>& k = components[i];
    for (int x = 0; x < width; ++x) {
      const float cov = std::clamp(c[x], 0.0f, 1.0f);
      for (int ch = 0; ch < 3; ++ch) amount[x][ch] *= 1.0f - cov * k[static_cast<std::size_t>(ch)];
    }
  }
  for (int x = 0; x < width; ++x)
    for (int ch = 0; ch < 3; ++ch) amount[x][ch] = 1.0f - amount[x][ch];  // amount = 1 − reflectance
}

}  // namespace

Status composite_cmy_into(const std::vector<InkedCoverage>& layers, cv::Mat out) {
  AE_TRY(check_layers(layers), "failed to composite the layers");
  const cv::Size size = layers.front().coverage->size();
  if (out.type() != CV_32FC3 || out.size() != size)
    return fail(ErrorKind::invalid_input, fmt::format("failed to composite the layers: the output is {} of type {}, "
                                                      "the layers are {} (CV_32FC3 wanted)",
                                                      size_text(out), out.type(), size_text(*layers.front().coverage)));
  const std::vector<std::array<float, 3>> components = components_of(layers);
  cv::parallel_for_(cv::Range(0, size.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) composite_row(layers, components, y, out.ptr<cv::Vec3f>(y));
  });
  return ok();
}

Result<cv::Mat> composite_cmy_page(const std::vector<InkedCoverage>& layers, cv::Size page_size, cv::Rect area) {
  AE_TRY(check_layers(layers), "failed to composite the page");
  const cv::Size size = layers.front().coverage->size();
  if (page_size.width <= 0 || page_size.height <= 0 || area.size() != size || (area & cv::Rect({}, page_size)) != area)
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to composite the page: the layers ({}) do not fill the area {}x{} at ({}, {}) "
                            "inside the {}x{} page",
                            size_text(*layers.front().coverage), area.width, area.height, area.x, area.y,
                            page_size.width, page_size.height));
  const std::vector<std::array<float, 3>> components = components_of(layers);
  cv::Mat page(page_size, CV_32FC3);  // uninitialised: every pixel is written below, on all cores
  const cv::Vec3f paper(0, 0, 0);
  cv::parallel_for_(cv::Range(0, page_size.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      auto* row = page.ptr<cv::Vec3f>(y);
      if (y < area.y || y >= area.y + area.height) {
        std::fill(row, row + page_size.width, paper);
        continue;
      }
      std::fill(row, row + area.x, paper);
      composite_row(layers, components, y - area.y, row + area.x);
      std::fill(row + area.x + area.width, row + page_size.width, paper);
    }
  });
  return page;
}

Result<cv::Mat> composite_cmy(const std::vector<InkedCoverage>& layers) {
  AE_TRY(check_layers(layers), "failed to composite the layers");
  cv::Mat amount(layers.front().coverage->size(), CV_32FC3);
  AE_TRY(composite_cmy_into(layers, amount), "failed to composite the layers");
  return amount;
}

Result<cv::Mat> cmy_to_rgb(const cv::Mat& cmy) {
  if (cmy.type() != CV_32FC3)
    return fail(ErrorKind::invalid_input, fmt::format("failed to convert ink amounts to light: the image is type {}, "
                                                      "not CV_32FC3 (C, M, Y)", cmy.type()));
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

Result<cv::Mat> rgb8_to_cmy(const cv::Mat& rgb8_in_rgb_order) {
  const cv::Mat& rgb = rgb8_in_rgb_order;
  if (rgb.type() != CV_8UC3)
    return fail(ErrorKind::invalid_input, fmt::format("failed to convert light to ink amounts: the image is type {}, "
                                                      "not CV_8UC3 (R, G, B)", rgb.type()));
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
