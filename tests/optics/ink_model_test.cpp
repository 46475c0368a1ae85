// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/ink_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ae::optics {
namespace {

Light named(std::string_view n) { return light_by_name(n).value(); }

cv::Mat pixel(float c, float m, float y) { return cv::Mat(1, 1, CV_32FC3, cv::Scalar(c, m, y)); }

float reveal_one(float c, float m, float y, std::string_view light, InkModelKind kind, const ModelOptions& o = {}) {
  auto r = reveal(pixel(c, m, y), named(light), kind, o);
  EXPECT_TRUE(r.ok());
  return r->at<float>(0, 0);
}

TEST(OpticsInkModel, IdealRevealsOneMinusInk) {
  cv::Mat ramp(1, 5, CV_32FC3);
  for (int i = 0; i < 5; ++i) ramp.at<cv::Vec3f>(0, i) = {0.25F * i, 0.5F, 1.0F - 0.25F * i};
  auto red = reveal(ramp, named("red"), InkModelKind::ideal);
  auto green = reveal(ramp, named("green"), InkModelKind::ideal);
  auto blue = reveal(ramp, named("blue-led"), InkModelKind::ideal);  // ideal model: a blue light is a block filter
  ASSERT_TRUE(red.ok() && green.ok() && blue.ok());
  EXPECT_EQ(red->type(), CV_32FC1);
  for (int i = 0; i < 5; ++i) {
    EXPECT_FLOAT_EQ(red->at<float>(0, i), 1.0F - 0.25F * i);
    EXPECT_FLOAT_EQ(green->at<float>(0, i), 0.5F);
    EXPECT_FLOAT_EQ(blue->at<float>(0, i), 0.25F * i);
  }
}

TEST(OpticsInkModel, IdealWhiteIsRec709LuminanceOfInkComplement) {
  EXPECT_NEAR(reveal_one(1, 0, 0, "white", InkModelKind::ideal), 0.7152 + 0.0722, 1e-6);
  EXPECT_NEAR(reveal_one(0, 1, 0, "white", InkModelKind::ideal), 0.2126 + 0.0722, 1e-6);
  EXPECT_NEAR(reveal_one(0, 0, 0.5F, "white", InkModelKind::ideal), 1 - 0.5 * 0.0722, 1e-6);
}

// Solids under the measured model give color.md §2 exactly (Demichel weights are 0/1 there).
TEST(OpticsInkModel, MeasuredSolidsAreTheTableValues) {
  const auto k = InkModelKind::measured;
  EXPECT_NEAR(reveal_one(0, 0, 0, "red-gel", k), 1.0, 1e-6);
  EXPECT_NEAR(reveal_one(1, 0, 0, "red-gel", k), 0.042, 1e-6);
  EXPECT_NEAR(reveal_one(0, 1, 0, "red-gel", k), 0.811, 1e-6);
  EXPECT_NEAR(reveal_one(0, 1, 1, "red-gel", k), 0.758, 1e-6);  // MY
  EXPECT_NEAR(reveal_one(1, 0, 1, "green-led", k), 0.399, 1e-6);  // CY
  EXPECT_NEAR(reveal_one(1, 1, 0, "blue-led", k), 0.175, 1e-6);   // CM
  EXPECT_NEAR(reveal_one(1, 1, 1, "blue-gel", k), 0.028, 1e-6);   // CMY
}

TEST(OpticsInkModel, MeasuredMidtonesMixByDemichel) {
  const auto k = InkModelKind::measured;
  // Half cyan: half paper (1) and half solid cyan (0.042 under Lee 106).
  EXPECT_NEAR(reveal_one(0.5F, 0, 0, "red-gel", k), 0.5 * (1 + 0.042), 1e-6);
  // Half cyan over half magenta: ¼ paper, ¼ C, ¼ M, ¼ CM (green LED row).
  EXPECT_NEAR(reveal_one(0.5F, 0.5F, 0, "green-led", k), 0.25 * (1 + 0.465 + 0.057 + 0.037), 1e-6);
}

TEST(OpticsInkModel, YuleNielsenKeepsSolidsAndLightensNothingAtPaper) {
  const ModelOptions yn{2.0};
  const auto k = InkModelKind::measured;
  EXPECT_NEAR(reveal_one(1, 0, 0, "red-gel", k, yn), 0.042, 1e-6);
  EXPECT_NEAR(reveal_one(0, 0, 0, "red-gel", k, yn), 1.0, 1e-6);
  // (½·1 + ½·√0.042)² is darker than the Murray–Davies mean: optical dot gain.
  const double expected = std::pow(0.5 + 0.5 * std::sqrt(0.042), 2);
  EXPECT_NEAR(reveal_one(0.5F, 0, 0, "red-gel", k, yn), expected, 1e-6);
  EXPECT_LT(expected, 0.5 * (1 + 0.042));
}

// color.md §3: Lee 119 passes light where yellow already reflects, so magenta looks darker than yellow.
TEST(OpticsInkModel, Lee119MakesMagentaDarkerThanYellow) {
  const float magenta = reveal_one(0, 1, 0, "blue-gel", InkModelKind::measured);
  const float yellow = reveal_one(0, 0, 1, "blue-gel", InkModelKind::measured);
  EXPECT_LT(magenta, yellow);
  // A blue LED gets it right way round, but the magenta ghost stays (0.232 vs 0.072).
  EXPECT_GT(reveal_one(0, 1, 0, "blue-led", InkModelKind::measured),
            reveal_one(0, 0, 1, "blue-led", InkModelKind::measured));
  // The ideal model never sees it.
  EXPECT_FLOAT_EQ(reveal_one(0, 1, 0, "blue-gel", InkModelKind::ideal), 1.0F);
}

TEST(OpticsInkModel, RedPreviewGoesBlackToRed) {
  cv::Mat print(1, 3, CV_32FC3);
  print.at<cv::Vec3f>(0, 0) = {0, 0, 0};
  print.at<cv::Vec3f>(0, 1) = {1, 0, 0};
  print.at<cv::Vec3f>(0, 2) = {0, 1, 1};
  auto p = preview_rgb(print, named("red-gel"), InkModelKind::ideal);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->type(), CV_32FC3);
  EXPECT_EQ(p->at<cv::Vec3f>(0, 0), cv::Vec3f(1, 0, 0));  // paper is full red (R, G, B order)
  EXPECT_EQ(p->at<cv::Vec3f>(0, 1), cv::Vec3f(0, 0, 0));  // cyan is black
  EXPECT_EQ(p->at<cv::Vec3f>(0, 2), cv::Vec3f(1, 0, 0));  // magenta + yellow vanish
  auto m = preview_rgb(print, named("red-gel"), InkModelKind::measured);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->at<cv::Vec3f>(0, 1)[0], srgb_encode(0.042), 1e-6);  // sRGB-encoded
  EXPECT_EQ(m->at<cv::Vec3f>(0, 1)[1], 0.0F);
}

TEST(OpticsInkModel, WhitePreviewShowsInkColours) {
  cv::Mat print(1, 2, CV_32FC3);
  print.at<cv::Vec3f>(0, 0) = {1, 0, 0};
  print.at<cv::Vec3f>(0, 1) = {0, 0, 1};
  auto ideal = preview_rgb(print, named("white"), InkModelKind::ideal);
  ASSERT_TRUE(ideal.ok());
  EXPECT_EQ(ideal->at<cv::Vec3f>(0, 0), cv::Vec3f(0, 1, 1));  // cyan
  EXPECT_EQ(ideal->at<cv::Vec3f>(0, 1), cv::Vec3f(1, 1, 0));  // yellow
  auto measured = preview_rgb(print, named("white"), InkModelKind::measured);
  ASSERT_TRUE(measured.ok());
  const cv::Vec3f cyan = measured->at<cv::Vec3f>(0, 0);
  EXPECT_LT(cyan[0], 0.3F);  // little red
  EXPECT_GT(cyan[1], 0.5F);  // some green lost to cyan's unwanted absorption, still bright
  EXPECT_LT(cyan[1], 1.0F);
}

TEST(OpticsInkModel, ClampsInkAmounts) {
  EXPECT_FLOAT_EQ(reveal_one(1.5F, 0, 0, "red", InkModelKind::ideal), 0.0F);
  EXPECT_FLOAT_EQ(reveal_one(-0.5F, 0, 0, "red", InkModelKind::ideal), 1.0F);
}

TEST(OpticsInkModel, BadPrintsAreErrors) {
  auto wrong = reveal(cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 0)), named("red-gel"), InkModelKind::ideal);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().message(),
            "failed to reveal under red-gel: print must be CV_32FC3 (C, M, Y ink amounts), got depth 0 with 3 channels");
  auto empty = preview_rgb(cv::Mat(), named("white"), InkModelKind::measured);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().message(), "failed to preview under white: print is empty");
  auto nan = reveal(pixel(std::nanf(""), 0, 0), named("red"), InkModelKind::ideal);
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().message(), "failed to reveal under red: print contains NaN or infinite ink amounts");
}

TEST(OpticsInkModel, PreviewRowsMatchTheWholePreview) {
  cv::Mat cmy(7, 41, CV_32FC3);
  cv::randu(cmy, -0.2, 1.2);                                 // out of range is clamped
  cmy(cv::Rect(0, 0, 41, 2)).setTo(cv::Scalar::all(0));       // bare paper takes the fast path
  for (const char* name : {"red-led", "green-gel", "white"}) {
    for (InkModelKind kind : {InkModelKind::ideal, InkModelKind::measured}) {
      auto whole = preview_rgb(cmy, named(name), kind);
      ASSERT_TRUE(whole.ok());
      cv::Mat whole8;
      whole->convertTo(whole8, CV_8U, 255.0);
      const PreviewPainter painter(named(name), kind);
      cv::Mat rows8(cmy.size(), CV_8UC3);
      cv::Mat rowsf(cmy.size(), CV_32FC3);
      for (int y = 0; y < cmy.rows; ++y) {
        painter.paint_row(cmy.ptr<cv::Vec3f>(y), cmy.cols, rows8.ptr<std::uint8_t>(y));
        painter.paint_row(cmy.ptr<cv::Vec3f>(y), cmy.cols, rowsf.ptr<cv::Vec3f>(y));
      }
      EXPECT_EQ(cv::norm(rows8, whole8, cv::NORM_INF), 0) << name;
      EXPECT_EQ(cv::norm(rowsf, *whole, cv::NORM_INF), 0) << name;
    }
  }
}

// Dot gain: the printed coverage of a file amount, a + 4·tvi·a(1−a); exact at 0 and 1.
TEST(OpticsInkModel, EffectiveCoverageAddsTheTviAtFiftyPercent) {
  EXPECT_DOUBLE_EQ(effective_coverage(0.0, 0.14), 0.0);
  EXPECT_DOUBLE_EQ(effective_coverage(1.0, 0.14), 1.0);
  EXPECT_DOUBLE_EQ(effective_coverage(0.5, 0.14), 0.64);
  EXPECT_DOUBLE_EQ(effective_coverage(-1.0, 0.14), 0.0);  // clamped
  EXPECT_DOUBLE_EQ(effective_coverage(2.0, 0.14), 1.0);
  // color.md §4's FOGRA39 figures, which the defaults are fitted to: within 1 % at 40 and 55 %.
  const std::array<std::array<double, 2>, 3> fogra = {{{0.105, 0.116}, {0.123, 0.139}, {0.131, 0.146}}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(effective_coverage(0.40, kFogra39TviAt50[i]) - 0.40, fogra[i][0], 0.01) << i;
    EXPECT_NEAR(effective_coverage(0.55, kFogra39TviAt50[i]) - 0.55, fogra[i][1], 0.01) << i;
  }
}

TEST(OpticsInkModel, TviDarkensMidtonesConsistentlyInEveryPath) {
  const ModelOptions gain = printed_sheet_model();
  EXPECT_EQ(gain.tvi_at_50, kFogra39TviAt50);
  EXPECT_EQ(ModelOptions{}.tvi_at_50, (std::array<double, 3>{0, 0, 0}));  // the default: no dot gain
  const Light blue = named("blue-led");
  const double printed_y = effective_coverage(0.5, kFogra39TviAt50[2]);
  EXPECT_NEAR(luminance(0, 0, 0.5, blue, InkModelKind::measured, gain),
              luminance(0, 0, printed_y, blue, InkModelKind::measured), 1e-12);
  EXPECT_LT(luminance(0, 0, 0.5, blue, InkModelKind::measured, gain),
            luminance(0, 0, 0.5, blue, InkModelKind::measured));
  // Solids and paper do not change.
  EXPECT_NEAR(luminance(1, 0, 1, blue, InkModelKind::measured, gain), 0.058, 1e-9);
  EXPECT_NEAR(reveal_one(0.3F, 0.6F, 0.5F, "green-led", InkModelKind::measured, gain),
              luminance(0.3, 0.6, 0.5, named("green-led"), InkModelKind::measured, gain), 1e-6);
  // The ideal model has no dots: no gain.
  EXPECT_NEAR(reveal_one(0, 0, 0.5F, "blue", InkModelKind::ideal, gain), 0.5, 1e-6);
  // Previews follow the same model.
  const cv::Mat p = pixel(0, 0.5F, 0);
  const cv::Mat with = preview_rgb(p, named("green-led"), InkModelKind::measured, gain).value();
  const cv::Mat without = preview_rgb(p, named("green-led"), InkModelKind::measured).value();
  EXPECT_LT(with.at<cv::Vec3f>(0, 0)[1], without.at<cv::Vec3f>(0, 0)[1]);
  const PreviewPainter painter(named("green-led"), InkModelKind::measured, gain);
  cv::Vec3f row{};
  painter.paint_row(p.ptr<cv::Vec3f>(0), 1, &row);
  EXPECT_NEAR(row[1], with.at<cv::Vec3f>(0, 0)[1], 1e-6);
}

TEST(OpticsInkModel, BadModelOptionsAreErrorsNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double t : {nan, -0.01, 0.26, 1.0}) {
    ModelOptions o;
    o.tvi_at_50 = {0.1, 0.1, t};
    const auto s = check_model_options(o);
    ASSERT_FALSE(s.ok()) << t;
    EXPECT_NE(s.error().message().find("yellow tone value increase"), std::string::npos) << s.error().message();
    EXPECT_FALSE(reveal(pixel(0, 0, 0.5F), named("blue-led"), InkModelKind::measured, o).ok());
    EXPECT_FALSE(preview_rgb(pixel(0, 0, 0.5F), named("blue-led"), InkModelKind::measured, o).ok());
  }
  for (const double n : {nan, 0.5, 11.0}) {
    ModelOptions o;
    o.yule_nielsen_n = n;
    const auto s = check_model_options(o);
    ASSERT_FALSE(s.ok()) << n;
    EXPECT_NE(s.error().message().find("Yule-Nielsen n"), std::string::npos) << s.error().message();
  }
  EXPECT_TRUE(check_model_options(printed_sheet_model()).ok());
}

}  // namespace
}  // namespace ae::optics
