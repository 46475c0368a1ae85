// SPDX-License-Identifier: GPL-2.0-or-later
// The calibration chart's layout and the sheet markers: where everything is, that markers drawn
// are markers found, and that bad input is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <set>

#include "pipeline/calibration/chart.h"
#include "pipeline/calibration/rectify.h"
#include "pipeline/print/markers.h"

namespace ae::calibration {
namespace {

cv::Rect2d patch_box(const Patch& p) { return {p.x_mm, p.y_mm, kPatchMm, kPatchMm}; }
cv::Rect2d marker_box(const print::SheetMarker& m) {
  const double cell = m.size_mm / print::kMarkerCells;
  return {m.x_mm - cell, m.y_mm - cell, m.size_mm + 2 * cell, m.size_mm + 2 * cell};
}

// The ideal photo of a page: R, G, B = 1 − C, M, Y.
cv::Mat ideal_rgb8(const cv::Mat& cmy) {
  cv::Mat rgb;
  cv::Mat(cv::Scalar::all(1) - cmy).convertTo(rgb, CV_8UC3, 255);
  return rgb;
}

TEST(CalibrationChart, EveryPaperHasAllPatchesApartAndClearOfTheMarkers) {
  for (const auto size : {print::PaperSize::a4, print::PaperSize::a3, print::PaperSize::letter}) {
    auto chart = make_chart(size, 72);
    ASSERT_TRUE(chart.ok()) << chart.error().message();
    EXPECT_EQ(chart->patches.size(), 3U * 11 + 8 + 6 + 8);
    ASSERT_EQ(chart->markers.size(), 4U);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(chart->markers[i].id, chart_first_marker_id(size) + int(i));
    std::multiset<std::string> names;
    for (const Patch& p : chart->patches) names.insert(p.name);
    for (const std::string& solid : solid_patch_names()) EXPECT_GE(names.count(solid), 2U) << solid;
    for (const char* ramp : {"C10", "C50", "C100", "M50", "Y50", "Y90", "C50M50Y50"})
      EXPECT_EQ(names.count(ramp), 1U) << ramp;
    const cv::Rect2d paper(0, 0, chart->layout.width_mm, chart->layout.height_mm);
    for (std::size_t i = 0; i < chart->patches.size(); ++i) {
      const cv::Rect2d a = patch_box(chart->patches[i]);
      EXPECT_EQ((a & paper).area(), a.area()) << chart->patches[i].name;
      for (std::size_t j = i + 1; j < chart->patches.size(); ++j) {
        cv::Rect2d wide = patch_box(chart->patches[j]);
        wide.x -= 2.9, wide.y -= 2.9, wide.width += 5.8, wide.height += 5.8;  // 3 mm of paper between patches
        EXPECT_EQ((a & wide).area(), 0.0) << chart->patches[i].name << " touches " << chart->patches[j].name;
      }
      for (const print::SheetMarker& m : chart->markers) EXPECT_EQ((a & marker_box(m)).area(), 0.0);
    }
  }
}

TEST(CalibrationChart, SameMillimetresAtAnyDpiAndIdsTellThePaper) {
  auto low = make_chart(print::PaperSize::a4, 72), high = make_chart(print::PaperSize::a4, 300);
  ASSERT_TRUE(low.ok() && high.ok());
  for (std::size_t i = 0; i < low->patches.size(); ++i) EXPECT_DOUBLE_EQ(low->patches[i].x_mm, high->patches[i].x_mm);
  auto letter = chart_for_marker(chart_first_marker_id(print::PaperSize::letter), 72);
  ASSERT_TRUE(letter.ok());
  EXPECT_EQ(letter->spec.size, print::PaperSize::letter);
  EXPECT_EQ(chart_for_marker(0, 72).error().kind(), ErrorKind::not_found);  // a print's markers are no chart
}

TEST(CalibrationChart, RendersInkAmountsAndCmyMarkersWithKZero) {
  auto chart = make_chart(print::PaperSize::a4, 72);
  ASSERT_TRUE(chart.ok());
  auto cmy = render_chart(*chart);
  ASSERT_TRUE(cmy.ok()) << cmy.error().message();
  EXPECT_EQ(cmy->size(), cv::Size(chart->layout.width_px, chart->layout.height_px));
  for (const Patch& p : chart->patches) {
    const cv::Point centre(static_cast<int>((p.x_mm + kPatchMm / 2) / 25.4 * 72),
                           static_cast<int>((p.y_mm + kPatchMm / 2) / 25.4 * 72));
    const cv::Vec3f v = cmy->at<cv::Vec3f>(centre);
    EXPECT_FLOAT_EQ(v[0], static_cast<float>(p.c)) << p.name;
    EXPECT_FLOAT_EQ(v[1], static_cast<float>(p.m)) << p.name;
    EXPECT_FLOAT_EQ(v[2], static_cast<float>(p.y)) << p.name;
  }
  // Marker pixels are all three inks or none: dark under every light.
  const cv::Rect r = print::marker_rect_px(chart->markers[0], 72);
  int full = 0;
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x < r.br().x; ++x) {
      const cv::Vec3f v = cmy->at<cv::Vec3f>(y, x);
      EXPECT_TRUE(v == cv::Vec3f(1, 1, 1) || v == cv::Vec3f(0, 0, 0));
      full += v[0] == 1 ? 1 : 0;
    }
  EXPECT_GT(full, r.area() / 3);
  const nlohmann::json json = chart_to_json(*chart);
  EXPECT_EQ(json["patches"].size(), chart->patches.size());
  EXPECT_EQ(json["markers"].size(), 4U);
  EXPECT_EQ(json["paper"], "a4");
}

TEST(CalibrationChart, RefusesADpiOutsideTheRange) {
  EXPECT_FALSE(make_chart(print::PaperSize::a4, 10).ok());
  EXPECT_FALSE(make_chart(print::PaperSize::a4, 5000).ok());
  EXPECT_FALSE(make_chart(print::PaperSize::a4, -1).ok());
}

TEST(SheetMarkers, MarkersDrawnAreFoundAtTheirCorners) {
  auto chart = make_chart(print::PaperSize::a4, 72);
  ASSERT_TRUE(chart.ok());
  auto cmy = render_chart(*chart);
  ASSERT_TRUE(cmy.ok());
  const FoundMarkers found = find_markers(ideal_rgb8(*cmy));
  ASSERT_EQ(found.size(), 4U);
  for (const print::SheetMarker& m : chart->markers) {
    ASSERT_EQ(found.count(m.id), 1U) << m.id;
    const cv::Point2f tl = found.at(m.id)[0];
    EXPECT_NEAR(tl.x, m.x_mm / 25.4 * 72 - 0.5, 1.0);
    EXPECT_NEAR(tl.y, m.y_mm / 25.4 * 72 - 0.5, 1.0);
  }
  // The homography of an unwarped page is the scale from page pixels to the raster asked for.
  auto h = sheet_homography(found, chart->markers, 72 / 25.4, "page");
  ASSERT_TRUE(h.ok()) << h.error().message();
  EXPECT_NEAR(h->at<double>(0, 0), 1.0, 0.01);
  EXPECT_NEAR(h->at<double>(0, 2), 0.0, 1.0);
}

TEST(SheetMarkers, MarginMarkersFitTheMarginOrAreRefused) {
  print::PageSpec spec;
  spec.margin_mm = 10;
  auto markers = print::margin_markers(spec);
  ASSERT_TRUE(markers.ok()) << markers.error().message();
  ASSERT_EQ(markers->size(), 4U);
  EXPECT_DOUBLE_EQ((*markers)[0].size_mm, 5.0);
  EXPECT_DOUBLE_EQ((*markers)[0].x_mm, print::kMarkerEdgeMm);
  EXPECT_NEAR((*markers)[2].x_mm + (*markers)[2].size_mm, 210 - print::kMarkerEdgeMm, 1e-9);
  spec.margin_mm = 40;
  EXPECT_DOUBLE_EQ(print::margin_markers(spec)->front().size_mm, print::kMaxMarkerMm);
  for (const double bad : {9.9, 0.0, -5.0, std::nan("")}) {
    spec.margin_mm = bad;
    const auto r = print::margin_markers(spec);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  }
}

TEST(SheetMarkers, DrawRefusesBadInput) {
  cv::Mat page(200, 200, CV_32FC3, cv::Scalar::all(0));
  EXPECT_FALSE(print::draw_markers(page, {{50, 1, 1, 10}}, 100).ok());  // id outside the dictionary
  EXPECT_FALSE(print::draw_markers(page, {{-1, 1, 1, 10}}, 100).ok());
  EXPECT_FALSE(print::draw_markers(page, {{0, 45, 45, 10}}, 100).ok());  // beyond the page
  EXPECT_FALSE(print::draw_markers(page, {{0, 1, 1, 0.5}}, 100).ok());   // under 6 pixels
  cv::Mat grey(200, 200, CV_32FC1, cv::Scalar(0));
  EXPECT_FALSE(print::draw_markers(grey, {{0, 1, 1, 10}}, 100).ok());
  EXPECT_TRUE(print::draw_markers(page, {{0, 2, 2, 10}}, 100).ok());
  print::erase_markers(page, {{0, 2, 2, 10}, {1, 1000, 1000, 10}}, 100);  // the second lies off the page: ignored
  EXPECT_EQ(cv::countNonZero(page.reshape(1)), 0);
}

TEST(SheetMarkers, JsonRoundTripsAndRefusesBadEntries) {
  const std::vector<print::SheetMarker> markers = {{0, 4, 4, 5}, {3, 4, 288, 5}};
  auto back = print::markers_from_json(print::markers_to_json(markers));
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->size(), 2U);
  EXPECT_EQ((*back)[1].id, 3);
  EXPECT_DOUBLE_EQ((*back)[1].y_mm, 288);
  for (const char* bad :
       {R"({"id": 0})", R"([{"id": 0, "x_mm": 1, "y_mm": 1}])", R"([{"id": 77, "x_mm": 1, "y_mm": 1, "size_mm": 5}])",
        R"([{"id": 1, "x_mm": -1, "y_mm": 1, "size_mm": 5}])", R"([{"id": 1, "x_mm": 1, "y_mm": 1, "size_mm": 0}])",
        R"([{"id": "a", "x_mm": 1, "y_mm": 1, "size_mm": 5}])",
        R"([{"id": 1, "x_mm": 1e300, "y_mm": 1, "size_mm": 5}])", R"([7])"}) {
    const auto r = print::markers_from_json(nlohmann::json::parse(bad));
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input) << bad;
  }
}

}  // namespace
}  // namespace ae::calibration
