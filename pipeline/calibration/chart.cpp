// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/calibration/chart.h"

#include <fmt/format.h>

#include <cmath>

#include "optics/neugebauer.h"

namespace ae::calibration {
namespace {

struct Amounts {
  std::string name;
  double c, m, y;
};

std::vector<std::vector<Amounts>> patch_rows() {
  std::vector<std::vector<Amounts>> rows;
  for (const char ink : {'C', 'M', 'Y'}) {  // ramps 0, 10 ... 100 %
    std::vector<Amounts> ramp;
    for (int p = 0; p <= 100; p += 10) {
      const double a = p / 100.0;
      ramp.push_back(
          {p == 0 ? "paper" : fmt::format("{}{}", ink, p), ink == 'C' ? a : 0, ink == 'M' ? a : 0, ink == 'Y' ? a : 0});
    }
    rows.push_back(ramp);
  }
  std::vector<Amounts> solids;
  for (std::size_t i = 0; i < optics::kPrimaryCount; ++i) {
    const auto p = static_cast<optics::Primary>(i);
    const std::string name(optics::primary_name(p));
    const auto has = [&](char ink) { return p != optics::Primary::paper && name.find(ink) != std::string::npos; };
    solids.push_back({name, has('C') ? 1.0 : 0.0, has('M') ? 1.0 : 0.0, has('Y') ? 1.0 : 0.0});
  }
  rows.push_back(solids);
  rows.push_back({{"C50M50", 0.5, 0.5, 0},
                  {"C50Y50", 0.5, 0, 0.5},
                  {"M50Y50", 0, 0.5, 0.5},
                  {"C50M50Y50", 0.5, 0.5, 0.5},
                  {"C25M25Y25", 0.25, 0.25, 0.25},
                  {"paper", 0, 0, 0}});
  rows.emplace_back(solids.rbegin(), solids.rend());  // the solids again, mirrored: two readings each
  return rows;
}

}  // namespace

int chart_first_marker_id(print::PaperSize size) {
  switch (size) {
    case print::PaperSize::a4: return 10;
    case print::PaperSize::a3: return 14;
    case print::PaperSize::letter: return 18;
  }
  return 10;
}

const std::vector<std::string>& solid_patch_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < optics::kPrimaryCount; ++i)
      out.emplace_back(optics::primary_name(static_cast<optics::Primary>(i)));
    return out;
  }();
  return names;
}

Result<Chart> make_chart(print::PaperSize size, int dpi) {
  Chart chart;
  chart.spec.size = size;
  chart.spec.orientation = print::Orientation::portrait;
  chart.spec.margin_mm = 10;
  chart.spec.dpi = dpi;
  chart.spec.legend_height_mm = 14;
  auto layout = print::layout_page(chart.spec);
  if (!layout)
    return fail(ErrorKind::invalid_input, layout.error().context("failed to lay out the calibration chart").message());
  chart.layout = *layout;
  // In millimetres from the spec, not from the raster: the same chart at any dpi.
  const double left = chart.spec.margin_mm, top = chart.spec.margin_mm;
  const double right = layout->width_mm - chart.spec.margin_mm;
  const double bottom = layout->height_mm - chart.spec.margin_mm - chart.spec.legend_height_mm;
  const int first = chart_first_marker_id(size);
  const double s = kChartMarkerMm;
  chart.markers = {{first, left, top, s},
                   {first + 1, right - s, top, s},
                   {first + 2, right - s, bottom - s, s},
                   {first + 3, left, bottom - s, s}};
  const auto rows = patch_rows();
  const double rows_top = top + s + 5, rows_bottom = bottom - s - 5;
  const double row_pitch = (rows_bottom - rows_top) / double(rows.size());
  if (row_pitch < kPatchPitchMm || (right - left) < 11 * kPatchPitchMm)
    return fail(ErrorKind::invalid_input, "failed to lay out the calibration chart: the paper is too small");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double width = double(rows[r].size()) * kPatchPitchMm - (kPatchPitchMm - kPatchMm);
    const double x0 = (left + right - width) / 2;
    const double y0 = rows_top + double(r) * row_pitch + (row_pitch - kPatchMm) / 2;
    for (std::size_t i = 0; i < rows[r].size(); ++i) {
      const Amounts& a = rows[r][i];
      chart.patches.push_back({a.name, a.c, a.m, a.y, x0 + double(i) * kPatchPitchMm, y0});
    }
  }
  return chart;
}

Result<Chart> chart_for_marker(int first_id, int dpi) {
  for (const auto size : {print::PaperSize::a4, print::PaperSize::a3, print::PaperSize::letter})
    if (chart_first_marker_id(size) == first_id) return make_chart(size, dpi);
  return fail(ErrorKind::not_found, fmt::format("no calibration chart has marker {}", first_id));
}

Result<cv::Mat> render_chart(const Chart& chart) {
  const int dpi = chart.spec.dpi;
  cv::Mat cmy(chart.layout.height_px, chart.layout.width_px, CV_32FC3, cv::Scalar::all(0));
  const auto px = [dpi](double mm) { return static_cast<int>(std::lround(mm / 25.4 * dpi)); };
  for (const Patch& p : chart.patches) {
    const cv::Rect r(px(p.x_mm), px(p.y_mm), px(p.x_mm + kPatchMm) - px(p.x_mm), px(p.y_mm + kPatchMm) - px(p.y_mm));
    cmy(r & cv::Rect(0, 0, cmy.cols, cmy.rows)).setTo(cv::Scalar(p.c, p.m, p.y));
  }
  AE_TRY(print::draw_markers(cmy, chart.markers, dpi), "failed to draw the calibration chart");
  return cmy;
}

nlohmann::json chart_to_json(const Chart& chart) {
  nlohmann::json patches = nlohmann::json::array();
  for (const Patch& p : chart.patches)
    patches.push_back({{"name", p.name}, {"c", p.c}, {"m", p.m}, {"y", p.y}, {"x_mm", p.x_mm}, {"y_mm", p.y_mm}});
  return {{"format", "anatomical-edutainer-chart/1"},
          {"paper", print::paper_size_name(chart.spec.size)},
          {"width_mm", chart.layout.width_mm},
          {"height_mm", chart.layout.height_mm},
          {"dpi", chart.spec.dpi},
          {"marker_dictionary", "DICT_4X4_50"},
          {"markers", print::markers_to_json(chart.markers)},
          {"patch_mm", kPatchMm},
          {"patches", patches}};
}

}  // namespace ae::calibration
