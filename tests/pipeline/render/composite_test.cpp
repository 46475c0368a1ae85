// SPDX-License-Identifier: GPL-2.0-or-later
// Brightening and CMY compositing on small constant images with hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/render/brighten.h"
#include "pipeline/render/composite.h"

namespace ae::render {
namespace {

cv::Mat constant(float v, int w = 4, int h = 3) { return cv::Mat(h, w, CV_32FC1, cv::Scalar(v)); }

TEST(Composite, SingleCyanLayerPutsInkInCyanOnly) {
  const cv::Mat c = constant(0.6f);
  const cv::Mat out = composite_cmy({{&c, optics::Ink::cyan}}).value();
  ASSERT_EQ(out.type(), CV_32FC3);
  const cv::Vec3f p = out.at<cv::Vec3f>(1, 2);
  EXPECT_FLOAT_EQ(p[0], 0.6f);  // C
  EXPECT_FLOAT_EQ(p[1], 0.0f);  // M
  EXPECT_FLOAT_EQ(p[2], 0.0f);  // Y
}

TEST(Composite, OverlapsMultiplyReflectance) {
  const cv::Mat a = constant(0.5f), b = constant(0.4f), c = constant(0.8f);
  // cyan 0.5 + cyan 0.4: C = 1 − (1 − 0.5)(1 − 0.4) = 0.7; blue = cyan + magenta at 0.8;
  // yellow untouched.
  const cv::Mat out = composite_cmy({{&a, optics::Ink::cyan}, {&b, optics::Ink::cyan}, {&c, optics::Ink::blue}}).value();
  const cv::Vec3f p = out.at<cv::Vec3f>(0, 0);
  EXPECT_NEAR(p[0], 1.0 - 0.5 * 0.6 * 0.2, 1e-6);  // C: (1 − .5)(1 − .4)(1 − .8) = 0.06
  EXPECT_NEAR(p[1], 0.8, 1e-6);                    // M from blue
  EXPECT_NEAR(p[2], 0.0, 1e-6);                    // Y
}

TEST(Composite, MixedInksUseTheirProcessComponents) {
  const cv::Mat full = constant(1.0f);
  const cv::Vec3f red = composite_cmy({{&full, optics::Ink::red}}).value().at<cv::Vec3f>(0, 0);
  EXPECT_EQ(red, cv::Vec3f(0, 1, 1));
  const cv::Vec3f green = composite_cmy({{&full, optics::Ink::green}}).value().at<cv::Vec3f>(0, 0);
  EXPECT_EQ(green, cv::Vec3f(1, 0, 1));
}

TEST(Composite, MismatchedOrEmptyInputsAreErrorsNamingTheLayer) {
  const cv::Mat a = constant(0.5f), b = constant(0.5f, 5, 3);
  const auto message = [](const Result<cv::Mat>& r) { return r.ok() ? std::string("ok") : r.error().message(); };
  EXPECT_EQ(message(composite_cmy({})), "failed to composite the layers: failed to composite: no layers");
  EXPECT_EQ(message(composite_cmy({{&a, optics::Ink::cyan}, {&b, optics::Ink::magenta}})),
            "failed to composite the layers: failed to composite: layer 1 is 5x3 but layer 0 is 4x3");
  EXPECT_EQ(message(composite_cmy({{nullptr, optics::Ink::cyan}})),
            "failed to composite the layers: failed to composite: layer 0 has no coverage");
  EXPECT_EQ(composite_cmy({}).error().kind(), ErrorKind::invalid_input);
}

TEST(Composite, IntoAViewOfAPage) {
  const cv::Mat a = constant(0.5f, 3, 4);  // 3 wide, 4 high
  cv::Mat page(10, 8, CV_32FC3, cv::Scalar::all(0));
  ASSERT_TRUE(composite_cmy_into({{&a, optics::Ink::cyan}}, page(cv::Rect(2, 3, 3, 4))).ok());
  const cv::Mat whole = composite_cmy({{&a, optics::Ink::cyan}}).value();
  EXPECT_EQ(cv::norm(page(cv::Rect(2, 3, 3, 4)), whole, cv::NORM_INF), 0);
  EXPECT_EQ(cv::sum(page)[0], cv::sum(whole)[0]);  // nothing outside the view
  const cv::Mat before = page.clone();
  const Status wrong = composite_cmy_into({{&a, optics::Ink::cyan}}, page(cv::Rect(0, 0, 3, 3)));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message().find("the output is 3x3"), std::string::npos) << wrong.error().message();
  EXPECT_EQ(cv::norm(page, before, cv::NORM_INF), 0);  // untouched
}

TEST(Composite, AWholePageIsTheCompositeInItsAreaAndBarePaperAround) {
  cv::Mat a(4, 3, CV_32FC1);  // 3 wide, 4 high, every pixel different
  cv::randu(a, 0.0, 1.0);
  const cv::Mat b = constant(0.25f, 3, 4);
  const std::vector<InkedCoverage> layers = {{&a, optics::Ink::cyan}, {&b, optics::Ink::blue}};
  const cv::Rect area(2, 3, 3, 4);
  auto page = composite_cmy_page(layers, {8, 10}, area);
  ASSERT_TRUE(page.ok()) << page.error().message();
  ASSERT_EQ(page->type(), CV_32FC3);
  ASSERT_EQ(page->size(), cv::Size(8, 10));
  const cv::Mat whole = composite_cmy(layers).value();
  EXPECT_EQ(cv::norm((*page)(area), whole, cv::NORM_INF), 0);
  cv::Mat outside = page->clone();
  outside(area).setTo(cv::Scalar::all(0));
  EXPECT_EQ(cv::norm(outside, cv::NORM_INF), 0);  // margins are bare paper, never stale memory
  // The area may touch every edge of the page.
  auto full = composite_cmy_page(layers, {3, 4}, cv::Rect(0, 0, 3, 4));
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(cv::norm(*full, whole, cv::NORM_INF), 0);
}

TEST(Composite, APageWhoseAreaDoesNotHoldTheLayersIsAnError) {
  const cv::Mat a = constant(0.5f, 3, 4);
  const std::vector<InkedCoverage> layers = {{&a, optics::Ink::cyan}};
  for (const auto& [size, area] : {std::pair{cv::Size(8, 10), cv::Rect(6, 3, 3, 4)},   // past the right edge
                                   std::pair{cv::Size(8, 10), cv::Rect(-1, 0, 3, 4)},  // before the left edge
                                   std::pair{cv::Size(8, 10), cv::Rect(0, 0, 4, 4)},   // not the layers' size
                                   std::pair{cv::Size(0, 10), cv::Rect(0, 0, 3, 4)},   // an empty page
                                   std::pair{cv::Size(-8, -10), cv::Rect(0, 0, 3, 4)}}) {
    auto page = composite_cmy_page(layers, size, area);
    ASSERT_FALSE(page.ok()) << size << " " << area;
    EXPECT_EQ(page.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(page.error().message().find("failed to composite the page"), std::string::npos) << page.error().message();
  }
  auto none = composite_cmy_page({}, {8, 10}, cv::Rect(0, 0, 3, 4));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message(), "failed to composite the page: failed to composite: no layers");
}

TEST(Composite, CmyRowsTo8BitMatchTheFloatConversion) {
  cv::Mat cmy(5, 33, CV_32FC3);
  cv::randu(cmy, -0.1, 1.1);
  cv::Mat expected;
  cmy_to_rgb(cmy).value().convertTo(expected, CV_8U, 255.0);
  cv::Mat rows(cmy.size(), CV_8UC3);
  for (int y = 0; y < cmy.rows; ++y) cmy_row_to_rgb8(cmy.ptr<cv::Vec3f>(y), cmy.cols, rows.ptr<std::uint8_t>(y));
  EXPECT_EQ(cv::norm(rows, expected, cv::NORM_INF), 0);
}

TEST(Composite, CmyToRgbAndBack) {
  const cv::Mat cmy(1, 1, CV_32FC3, cv::Scalar(0.2, 0.6, 1.0));  // C, M, Y
  const cv::Vec3f rgb = cmy_to_rgb(cmy).value().at<cv::Vec3f>(0, 0);
  EXPECT_NEAR(rgb[0], 0.8, 1e-6);  // R = 1 − C
  EXPECT_NEAR(rgb[1], 0.4, 1e-6);  // G = 1 − M
  EXPECT_NEAR(rgb[2], 0.0, 1e-6);  // B = 1 − Y
  const cv::Mat rgb8(1, 1, CV_8UC3, cv::Scalar(255, 0, 51));  // R, G, B
  const cv::Vec3f back = rgb8_to_cmy(rgb8).value().at<cv::Vec3f>(0, 0);
  EXPECT_NEAR(back[0], 0.0, 1e-6);
  EXPECT_NEAR(back[1], 1.0, 1e-6);
  EXPECT_NEAR(back[2], 0.8, 1e-6);
  EXPECT_FALSE(rgb8_to_cmy(cmy).ok());
  EXPECT_FALSE(cmy_to_rgb(rgb8).ok());
}

TEST(Brighten, FloorGammaAndPercentile) {
  LayerImage layer{cv::Mat(1, 5, CV_32FC1), cv::Mat(1, 5, CV_8UC1)};
  const float d[5] = {0.0f, 0.1f, 0.2f, 0.4f, 0.9f};
  const std::uint8_t m[5] = {0, 255, 255, 255, 255};
  for (int i = 0; i < 5; ++i) layer.density.at<float>(0, i) = d[i], layer.mask.at<std::uint8_t>(0, i) = m[i];
  BrightenOptions o;
  o.floor = 0.5;
  o.gamma = 1.0;
  o.normalise_percentile = 2.0 / 3.0;  // of {0.1, 0.2, 0.4, 0.9}: index round(2/3 · 3) = 2 → 0.4
  const cv::Mat out = brighten(layer, o).value();
  ASSERT_EQ(out.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.0f);            // outside the mask: paper
  EXPECT_NEAR(out.at<float>(0, 1), 0.5 + 0.5 * 0.25, 1e-6);
  EXPECT_NEAR(out.at<float>(0, 2), 0.5 + 0.5 * 0.5, 1e-6);
  EXPECT_NEAR(out.at<float>(0, 3), 1.0, 1e-6);
  EXPECT_NEAR(out.at<float>(0, 4), 1.0, 1e-6);           // clamped
  o.gamma = 0.5;
  EXPECT_NEAR(brighten(layer, o).value().at<float>(0, 1), 0.5 + 0.5 * std::sqrt(0.25), 1e-6);
}

TEST(Brighten, ZeroDensityInsideMaskGetsTheFloor) {
  LayerImage layer{constant(0.0f), cv::Mat(3, 4, CV_8UC1, cv::Scalar(255))};
  const cv::Mat out = brighten(layer, BrightenOptions{}).value();
  EXPECT_NEAR(out.at<float>(2, 3), 0.55, 1e-6);
}

TEST(Brighten, BadInputsAreErrorsAndLeaveTheLayerUntouched) {
  EXPECT_EQ(brighten(LayerImage{}, BrightenOptions{}).error().message(), "failed to brighten: the rendered density is empty");
  LayerImage layer{constant(0.3f), cv::Mat(3, 5, CV_8UC1, cv::Scalar(255))};
  const Status mismatched = brighten_in_place(layer, BrightenOptions{});
  ASSERT_FALSE(mismatched.ok());
  EXPECT_EQ(mismatched.error().message(), "failed to brighten: density is 4x3 but mask is 5x3");
  EXPECT_FLOAT_EQ(layer.density.at<float>(0, 0), 0.3f);
  layer.mask = cv::Mat(3, 4, CV_8UC1, cv::Scalar(255));
  BrightenOptions nan_gamma;
  nan_gamma.gamma = std::nan("");
  EXPECT_FALSE(brighten_in_place(layer, nan_gamma).ok());
  EXPECT_FLOAT_EQ(layer.density.at<float>(0, 0), 0.3f);
  EXPECT_TRUE(brighten_in_place(layer, BrightenOptions{}).ok());
}

}  // namespace
}  // namespace ae::render
