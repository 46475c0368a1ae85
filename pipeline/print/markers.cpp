// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/markers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

namespace ae::print {

namespace {

constexpr int kDictionarySize = 50;  // DICT_4X4_50

double mm_to_px_exact(double mm, int dpi) { return mm / 25.4 * dpi; }

// The quiet zone's square around a marker, clipped to the page.
cv::Rect quiet_rect(const cv::Rect& marker, const cv::Size& page) {
  const int cell = std::max(1, static_cast<int>(std::lround(double(marker.width) / kMarkerCells)));
  const cv::Rect wide(marker.x - cell, marker.y - cell, marker.width + 2 * cell, marker.height + 2 * cell);
  return wide & cv::Rect(0, 0, page.width, page.height);
}

}  // namespace

Result<std::vector<SheetMarker>> margin_markers(const PageSpec& spec) {
  auto layout = layout_page(spec);
  if (!layout)
    return fail(ErrorKind::invalid_input, layout.error().context("failed to place the sheet's markers").message());
  const double size = std::min(kMaxMarkerMm, spec.margin_mm - kMarkerEdgeMm - 1.0);
  if (!(size >= kMinMarkerMm))
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to place the sheet's markers: a margin of {} mm leaves no room for them (need at "
                            "least {} mm)",
                            spec.margin_mm, kMarkerEdgeMm + 1.0 + kMinMarkerMm));
  const double left = kMarkerEdgeMm, top = kMarkerEdgeMm;
  const double right = layout->width_mm - kMarkerEdgeMm - size, bottom = layout->height_mm - kMarkerEdgeMm - size;
  return std::vector<SheetMarker>{{kSheetMarkerIds[0], left, top, size},
                                  {kSheetMarkerIds[1], right, top, size},
                                  {kSheetMarkerIds[2], right, bottom, size},
                                  {kSheetMarkerIds[3], left, bottom, size}};
}

cv::Rect marker_rect_px(const SheetMarker& marker, int dpi) {
  const int x = static_cast<int>(std::lround(mm_to_px_exact(marker.x_mm, dpi)));
  const int y = static_cast<int>(std::lround(mm_to_px_exact(marker.y_mm, dpi)));
  const int side = static_cast<int>(std::lround(mm_to_px_exact(marker.size_mm, dpi)));
  return {x, y, side, side};
}

Status draw_markers(cv::Mat& cmy, const std::vector<SheetMarker>& markers, int dpi) {
  if (cmy.empty() || cmy.type() != CV_32FC3)
    return fail(ErrorKind::invalid_input, "failed to draw the markers: the page is not a CV_32FC3 C, M, Y image");
  const cv::aruco::PREDEFINED_DICTIONARY_NAME name = cv::aruco::DICT_4X4_50;
  static_assert(cv::aruco::DICT_4X4_50 == kMarkerDictionary);
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(name);
  const cv::Rect page(0, 0, cmy.cols, cmy.rows);
  for (const SheetMarker& m : markers) {
    const cv::Rect r = marker_rect_px(m, dpi);
    if (m.id < 0 || m.id >= kDictionarySize)
      return fail(ErrorKind::invalid_input,
                  fmt::format("failed to draw marker {}: ids are 0 to {}", m.id, kDictionarySize - 1));
    if (r.width < kMarkerCells)
      return fail(ErrorKind::invalid_input, fmt::format("failed to draw marker {}: {} mm is under {} pixels at {} dpi",
                                                        m.id, m.size_mm, kMarkerCells, dpi));
    if ((r & page) != r)
      return fail(ErrorKind::invalid_input, fmt::format("failed to draw marker {}: it lies outside the page", m.id));
    cmy(quiet_rect(r, cmy.size())).setTo(cv::Scalar::all(0));
    cv::Mat bits;  // 0 = black cell, 255 = white cell
    cv::aruco::drawMarker(dictionary, m.id, r.width, bits, 1);
    cv::Mat block = cmy(r);
    for (int y = 0; y < r.height; ++y) {
      const auto* in = bits.ptr<std::uint8_t>(y);
      auto* out = block.ptr<cv::Vec3f>(y);
      for (int x = 0; x < r.width; ++x) out[x] = in[x] < 128 ? cv::Vec3f(1, 1, 1) : cv::Vec3f(0, 0, 0);
    }
  }
  return ok();
}

void erase_markers(cv::Mat& cmy, const std::vector<SheetMarker>& markers, int dpi) {
  for (const SheetMarker& m : markers) {
    const cv::Rect r = quiet_rect(marker_rect_px(m, dpi), cmy.size());
    if (r.area() > 0) cmy(r).setTo(cv::Scalar::all(0));
  }
}

nlohmann::json markers_to_json(const std::vector<SheetMarker>& markers) {
  nlohmann::json out = nlohmann::json::array();
  for (const SheetMarker& m : markers)
    out.push_back({{"id", m.id}, {"x_mm", m.x_mm}, {"y_mm", m.y_mm}, {"size_mm", m.size_mm}});
  return out;
}

Result<std::vector<SheetMarker>> markers_from_json(const nlohmann::json& json) {
  if (!json.is_array()) return fail(ErrorKind::invalid_input, "failed to read the markers: not a list");
  std::vector<SheetMarker> markers;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const nlohmann::json& e = json[i];
    const auto bad = [&](const char* what) {
      return fail(ErrorKind::invalid_input, fmt::format("failed to read the markers: markers[{}]: {}", i, what));
    };
    if (!e.is_object()) return bad("not an object");
    if (!e.contains("id") || !e["id"].is_number_integer()) return bad("missing integer \"id\"");
    SheetMarker m;
    m.id = e["id"].get<int>();
    if (m.id < 0 || m.id >= kDictionarySize) return bad("\"id\" outside 0..49");
    for (auto [key, value] :
         {std::pair{"x_mm", &m.x_mm}, std::pair{"y_mm", &m.y_mm}, std::pair{"size_mm", &m.size_mm}}) {
      if (!e.contains(key) || !e[key].is_number()) return bad("missing a number");
      *value = e[key].get<double>();
      if (!std::isfinite(*value) || *value < 0 || *value > 2000) return bad("a length that is not in 0..2000 mm");
    }
    if (m.size_mm <= 0) return bad("\"size_mm\" must be positive");
    markers.push_back(m);
  }
  return markers;
}

}  // namespace ae::print
