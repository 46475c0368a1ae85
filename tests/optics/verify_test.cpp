// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>
#include <opencv2/quality/qualityssim.hpp>

namespace ae::optics {
namespace {

constexpr int kSize = 200;

// Three structures that do not touch: a cyan disc, a magenta square, a yellow triangle.
struct Synthetic {
  cv::Mat cmy;
  std::vector<LayerSpec> layers;
};

cv::Mat blank_mask() { return cv::Mat::zeros(kSize, kSize, CV_8UC1); }

Synthetic synthetic_print(float coverage = 1.0F) {
  Synthetic s;
  s.cmy = cv::Mat(kSize, kSize, CV_32FC3, cv::Scalar(0, 0, 0));
  cv::Mat disc = blank_mask(), square = blank_mask(), triangle = blank_mask();
  cv::circle(disc, {55, 55}, 40, 255, cv::FILLED);
  cv::rectangle(square, cv::Rect(110, 20, 70, 70), 255, cv::FILLED);
  const std::vector<cv::Point> tri = {{30, 185}, {100, 115}, {170, 185}};
  cv::fillPoly(triangle, std::vector<std::vector<cv::Point>>{tri}, 255);
  s.cmy.setTo(cv::Scalar(coverage, 0, 0), disc);
  s.cmy.setTo(cv::Scalar(0, coverage, 0), square);
  s.cmy.setTo(cv::Scalar(0, 0, coverage), triangle);
  s.layers = {{"bones", Ink::cyan, disc}, {"organs", Ink::magenta, square}, {"skin", Ink::yellow, triangle}};
  return s;
}

std::map<std::string, Light> lights(const std::vector<std::string>& names) { return light_map(names).value(); }

const LayerFigures& row(const Verdict& v, std::string_view layer, std::string_view light) {
  for (const auto& f : v.layers)
    if (f.layer == layer && f.light == light) return f;
  ADD_FAILURE() << "no row " << layer << " / " << light;
  return v.layers.front();
}

TEST(OpticsVerify, IdealModelRevealsEachShape_IoU099_ZeroLeak) {
  const Synthetic s = synthetic_print();
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  ASSERT_EQ(v->layers.size(), 3U);
  EXPECT_TRUE(v->pass);
  EXPECT_TRUE(v->failures.empty());
  for (const auto& f : v->layers) {
    SCOPED_TRACE(f.layer);
    EXPECT_GE(f.iou, 0.99);
    EXPECT_GE(f.dice, 0.99);
    EXPECT_GE(f.iou_single, 0.99);
    EXPECT_NEAR(f.ssim, 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(f.coverage, 1.0);
    EXPECT_DOUBLE_EQ(f.ink_luminance, 0.0);
    EXPECT_DOUBLE_EQ(f.background, 1.0);  // paper between the shapes
    EXPECT_DOUBLE_EQ(f.structure_luminance, 0.0);
    EXPECT_DOUBLE_EQ(f.threshold, 0.01);  // midway in density between paper and black, black taken as density 4
    EXPECT_DOUBLE_EQ(f.contrast, 1e4);
    EXPECT_TRUE(f.revealed);
    EXPECT_TRUE(f.leak_ok);
    EXPECT_EQ(f.leak_by_layer.size(), 2U);
    for (const auto& [other, leak] : f.leak_by_layer) EXPECT_DOUBLE_EQ(leak, 0.0) << other;
    EXPECT_EQ(f.leak_outside_by_layer, f.leak_by_layer);
    EXPECT_EQ(f.leak_matched_by_layer, f.leak_by_layer);
  }
  EXPECT_EQ(row(*v, "bones", "red").rule, "dark under red");
  EXPECT_EQ(row(*v, "skin", "blue").rule, "dark under blue");
  EXPECT_EQ(v->revealed.size(), 3U);
  EXPECT_EQ(v->model, "ideal");
}

TEST(OpticsVerify, HalfCoverageMovesTheThresholdMidwayInDensity) {
  const Synthetic s = synthetic_print(0.5F);
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& bones = row(*v, "bones", "red");
  EXPECT_DOUBLE_EQ(bones.coverage, 0.5);
  EXPECT_DOUBLE_EQ(bones.ink_luminance, 0.5);
  EXPECT_DOUBLE_EQ(bones.structure_luminance, 0.5);
  EXPECT_DOUBLE_EQ(bones.threshold, std::sqrt(0.5));  // density 0.15: midway between paper (0) and the ink (0.30)
  EXPECT_DOUBLE_EQ(bones.contrast, 2.0);
  EXPECT_TRUE(v->pass);
}

TEST(OpticsVerify, MeasuredBlueLedReportsMagentaGhostHonestly) {
  const Synthetic s = synthetic_print();
  auto v = verify_print(s.cmy, s.layers, lights({"red-led", "green-led", "blue-led"}), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& skin = row(*v, "skin", "blue-led");
  // color.md §2 blue LED row: M 0.232, C 0.736 → ghost contrasts 1 − L.
  EXPECT_NEAR(skin.leak_by_layer.at("organs"), 1 - 0.232, 1e-4);
  EXPECT_NEAR(skin.leak_by_layer.at("bones"), 1 - 0.736, 1e-4);
  EXPECT_GT(skin.leak_by_layer.at("organs"), 0.15);
  EXPECT_FALSE(skin.leak_ok);
  // Magenta's ghost (0.232) is darker than midway in density between paper and yellow (0.072):
  // sqrt(0.072) = 0.268. The square counts against the triangle's reveal as a false positive.
  EXPECT_NEAR(skin.threshold, std::sqrt(0.072), 1e-4);
  EXPECT_FALSE(skin.revealed);
  EXPECT_LT(skin.iou, 0.6);
  EXPECT_FALSE(v->pass);
  const auto has = [&](const std::string& msg) {
    return std::find(v->failures.begin(), v->failures.end(), msg) != v->failures.end();
  };
  EXPECT_TRUE(has("organs leaks under blue-led: 0.77 > 0.15"));
  EXPECT_TRUE(has("bones leaks under blue-led: 0.26 > 0.15"));
  EXPECT_TRUE(has("bones leaks under green-led: 0.53 > 0.15"));  // cyan's green tail, 1 − 0.465
  // The red LED is clean: magenta 0.948, yellow 0.937.
  const auto& bones = row(*v, "bones", "red-led");
  EXPECT_TRUE(bones.leak_ok);
  EXPECT_NEAR(bones.leak_by_layer.at("organs"), 1 - 0.948, 1e-4);
  EXPECT_GE(bones.iou, 0.99);
  EXPECT_LT(bones.ssim, 1.0);
  EXPECT_GT(bones.ssim, 0.9);
}

// Lee 119: magenta is darker than yellow (color.md §3 "bad"). Dark-under-blue takes the magenta
// square for the yellow structure: no rule hides it, it counts against the reveal and as a leak.
TEST(OpticsVerify, Lee119MagentaGhostCountsAgainstTheYellowReveal) {
  const Synthetic s = synthetic_print();
  auto v = verify_print(s.cmy, s.layers, lights({"red-gel", "green-gel", "blue-gel"}), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& skin = row(*v, "skin", "blue-gel");
  EXPECT_DOUBLE_EQ(skin.ink_luminance, 0.352);
  EXPECT_LT(skin.iou_single, 0.9);
  EXPECT_LT(skin.iou, 0.9);
  EXPECT_FALSE(skin.revealed);
  EXPECT_GT(skin.leak_by_layer.at("organs"), 0.85);  // 1 − 0.102
  EXPECT_FALSE(v->pass);
}

TEST(OpticsVerify, MixedInkNeedsBothLights) {
  Synthetic s = synthetic_print();
  cv::Mat vessels = blank_mask();
  cv::rectangle(vessels, cv::Rect(10, 100, 60, 10), 255, cv::FILLED);
  s.cmy.setTo(cv::Scalar(1, 1, 0), vessels);  // blue = cyan + magenta
  s.layers.push_back({"vessels", Ink::blue, vessels});
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& under_red = row(*v, "vessels", "red");
  const auto& under_green = row(*v, "vessels", "green");
  EXPECT_EQ(under_red.rule, "dark under red and green");
  EXPECT_GE(under_red.iou, 0.99);
  EXPECT_GE(under_green.iou, 0.99);
  // The cyan disc is dark under red by design: left out of the vessels' comparison, and the
  // vessels are left out of the disc's.
  EXPECT_GE(under_red.iou_single, 0.99);
  EXPECT_GE(row(*v, "bones", "red").iou, 0.99);
  // Layers meant to show under red (bones) are no leak for red; skin is checked.
  EXPECT_EQ(under_red.leak_by_layer.count("bones"), 0U);
  EXPECT_EQ(under_red.leak_by_layer.count("skin"), 1U);
  // The disc's red row no longer sees the vessels as a leak either (both belong to red).
  EXPECT_EQ(row(*v, "bones", "red").leak_by_layer.count("vessels"), 0U);
  EXPECT_EQ(row(*v, "skin", "blue").leak_by_layer.at("vessels"), 0.0);
  EXPECT_TRUE(v->pass) << (v->failures.empty() ? "" : v->failures.front());
}

// Cyan printed outside every listed layer (an unlisted structure) is dark under red; the mixed
// layer's rule (dark under red AND green) still finds only the vessels.
TEST(OpticsVerify, MixedInkRuleRejectsUnlistedCyan) {
  Synthetic s = synthetic_print();
  cv::Mat vessels = blank_mask();
  cv::rectangle(vessels, cv::Rect(10, 100, 60, 10), 255, cv::FILLED);
  s.cmy.setTo(cv::Scalar(1, 1, 0), vessels);
  const std::vector<LayerSpec> only = {{"vessels", Ink::blue, vessels}};
  auto v = verify_print(s.cmy, only, lights({"red", "green"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& under_red = row(*v, "vessels", "red");
  EXPECT_LT(under_red.iou_single, 0.5);  // the cyan disc is dark under red too
  EXPECT_GE(under_red.iou, 0.99);
  EXPECT_TRUE(v->pass);
}

// A yellow vessel behind a magenta muscle is dark under green too; with ideal dyes it is still
// revealed in full by the blue light (the pelvis scene has exactly this).
TEST(OpticsVerify, IdealYellowBehindMagentaIsRevealedInFull_IoU099) {
  Synthetic s = synthetic_print();
  cv::Mat muscle = blank_mask();
  cv::rectangle(muscle, cv::Rect(60, 120, 120, 70), 255, cv::FILLED);  // over most of the triangle
  std::vector<cv::Mat> channels;
  cv::split(s.cmy, channels);
  channels[1].setTo(1.0F, muscle);
  cv::merge(channels, s.cmy);
  s.layers[1].mask |= muscle;
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_GE(row(*v, "skin", "blue").iou, 0.99);
  EXPECT_TRUE(v->pass);
}

TEST(OpticsVerify, YellowNeedsOnlyTheBlueLight) {
  const Synthetic s = synthetic_print();
  const std::vector<LayerSpec> skin = {s.layers[2]};
  auto v = verify_print(s.cmy, skin, lights({"blue-led"}), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->layers.front().rule, "dark under blue-led");
  // Unlisted cyan and magenta are dark under blue too: honest false positives (IoU < 0.9).
  EXPECT_FALSE(v->layers.front().revealed);
}

TEST(OpticsVerify, MissingStructureIsNotRevealed) {
  Synthetic s = synthetic_print();
  s.cmy.setTo(cv::Scalar(0, 0, 0), s.layers[0].mask);  // the bones were never printed
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok());
  EXPECT_FALSE(row(*v, "bones", "red").revealed);
  ASSERT_FALSE(v->failures.empty());
  EXPECT_EQ(v->failures.front(), "bones not revealed under red: IoU 0.00 < 0.90");
}

TEST(OpticsVerify, ToleranceIsOnePixel) {
  cv::Mat a = blank_mask(), b = blank_mask(), c = blank_mask();
  cv::rectangle(a, cv::Rect(50, 50, 40, 40), 255, cv::FILLED);
  cv::rectangle(b, cv::Rect(51, 51, 40, 40), 255, cv::FILLED);  // 1 px off diagonally
  cv::rectangle(c, cv::Rect(53, 50, 40, 40), 255, cv::FILLED);  // 3 px off
  EXPECT_DOUBLE_EQ(tolerant_overlap(a, b).iou, 1.0);
  const Overlap off3 = tolerant_overlap(a, c);
  // Columns 2 px beyond the tolerance band on each side miss: Dice = (38 + 38) / 80 columns.
  EXPECT_NEAR(off3.dice, 76.0 / 80.0, 1e-12);
  EXPECT_NEAR(off3.iou, off3.dice / (2 - off3.dice), 1e-12);
  EXPECT_DOUBLE_EQ(tolerant_overlap(blank_mask(), blank_mask()).iou, 1.0);  // 0/0 passes
  EXPECT_DOUBLE_EQ(tolerant_overlap(a, blank_mask()).iou, 0.0);
}

TEST(OpticsVerify, SsimScalesInputsTo255) {
  cv::Mat ref(64, 64, CV_32FC1, cv::Scalar(1.0));
  cv::rectangle(ref, cv::Rect(16, 16, 32, 32), 0.2, cv::FILLED);
  cv::Mat noisy = ref.clone();
  cv::Mat noise(64, 64, CV_32FC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.05);
  noisy += noise;
  const double ours = ssim01(ref, noisy);
  cv::Mat ref255, noisy255;
  ref.convertTo(ref255, CV_32F, 255.0);
  noisy.convertTo(noisy255, CV_32F, 255.0);
  EXPECT_NEAR(ours, cv::quality::QualitySSIM::compute(ref255, noisy255, cv::noArray())[0], 1e-9);
  // On the 0–1 scale the constants swamp the signal and SSIM reads close to 1: the bug we avoid.
  const double unscaled = cv::quality::QualitySSIM::compute(ref, noisy, cv::noArray())[0];
  EXPECT_GT(unscaled, ours + 0.1);
  EXPECT_LT(ours, 0.9);
  // Large images are area-downscaled first (averaging the noise away raises SSIM); same stays 1.
  EXPECT_GT(ssim01(ref, noisy, 32), ours);
  EXPECT_NEAR(ssim01(ref, ref, 32), 1.0, 1e-9);
}

TEST(OpticsVerify, VerdictJsonRoundTrip) {
  const Synthetic s = synthetic_print();
  auto v =
      verify_print(s.cmy, s.layers, lights({"red-led", "green-led", "blue-led"}), InkModelKind::measured, {0.8, 0.2});
  ASSERT_TRUE(v.ok());
  const nlohmann::json j = to_json(*v);
  EXPECT_EQ(j["model"], "measured");
  EXPECT_EQ(j["thresholds"]["min_iou"], 0.8);
  auto back = verdict_from_json(nlohmann::json::parse(j.dump()));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(to_json(*back), j);
  EXPECT_EQ(back->failures, v->failures);
  EXPECT_EQ(back->layers.size(), v->layers.size());
  EXPECT_EQ(back->layers[2].leak_by_layer, v->layers[2].leak_by_layer);
}

TEST(OpticsVerify, VerdictJsonErrorsNameTheField) {
  const Synthetic s = synthetic_print();
  nlohmann::json j =
      to_json(verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {}).value());
  j["layers"][1].erase("iou");
  auto missing = verdict_from_json(j);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(), "failed to read verdict: layers[1]: missing \"iou\"");
  j["layers"][1]["iou"] = "high";
  EXPECT_EQ(verdict_from_json(j).error().message(), "failed to read verdict: layers[1]: \"iou\" must be a number");
  EXPECT_EQ(verdict_from_json(nlohmann::json::array()).error().message(), "failed to read verdict: must be an object");
}

TEST(OpticsVerify, BadInputsAreClearErrors) {
  const Synthetic s = synthetic_print();
  const auto rgb = lights({"red", "green", "blue"});
  const auto message = [](const Result<Verdict>& r) { return r.ok() ? std::string("ok") : r.error().message(); };

  cv::Mat as_8bit;
  s.cmy.convertTo(as_8bit, CV_8UC3, 255);
  EXPECT_EQ(message(verify_print(as_8bit, s.layers, rgb, InkModelKind::ideal, {})),
            "failed to verify print: print must be CV_32FC3 (C, M, Y ink amounts), got depth 0 with 3 channels");

  auto small = s.layers;
  small[1].mask = cv::Mat::zeros(100, 120, CV_8UC1);
  EXPECT_EQ(message(verify_print(s.cmy, small, rgb, InkModelKind::ideal, {})),
            "failed to verify print: layer \"organs\": mask is 120x100 but the print is 200x200");

  auto wrong_type = s.layers;
  wrong_type[0].mask.convertTo(wrong_type[0].mask, CV_32F);
  EXPECT_EQ(message(verify_print(s.cmy, wrong_type, rgb, InkModelKind::ideal, {})),
            "failed to verify print: layer \"bones\": mask must be CV_8UC1, got depth 5 with 1 channels");

  auto twice = s.layers;
  twice[2].name = "bones";
  EXPECT_EQ(message(verify_print(s.cmy, twice, rgb, InkModelKind::ideal, {})),
            "failed to verify print: layer \"bones\" given twice");

  auto no_blue = rgb;
  no_blue.erase("blue");
  EXPECT_EQ(message(verify_print(s.cmy, s.layers, no_blue, InkModelKind::ideal, {})),
            "failed to verify print: layer \"skin\" (yellow) needs a blue light (have: green, red)");

  auto swapped = rgb;
  swapped["red"] = light_by_name("green-led").value();
  EXPECT_EQ(message(verify_print(s.cmy, s.layers, swapped, InkModelKind::ideal, {})),
            "failed to verify print: light \"green-led\" is given as the red light but reveals green");

  EXPECT_EQ(
      light_by_name("purple-gel").error().message().rfind("failed to find light \"purple-gel\" (known lights: ", 0),
      0U);
}

TEST(OpticsVerify, LayerThatCoversNothingIsNotRevealed) {
  // One triangle seen edge-on: the layer's mask is empty. Empty against empty used to give IoU 1.
  Synthetic s = synthetic_print();
  s.layers[0].mask = blank_mask();
  s.cmy.setTo(cv::Scalar(0, 0, 0), s.layers[0].mask);
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);
  EXPECT_FALSE(row(*v, "bones", "red").revealed);
  EXPECT_TRUE(row(*v, "organs", "green").revealed);
  ASSERT_FALSE(v->failures.empty());
  EXPECT_EQ(v->failures.front(), "bones covers nothing in the view: its mask is empty");
}

TEST(OpticsVerify, PageWithoutInkFails) {
  Synthetic s = synthetic_print();
  s.cmy.setTo(cv::Scalar(0, 0, 0));
  for (auto& layer : s.layers) layer.mask = blank_mask();
  auto v = verify_print(s.cmy, s.layers, lights({"red", "green", "blue"}), InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);
  ASSERT_FALSE(v->failures.empty());
  EXPECT_EQ(v->failures.front(), "the page has no ink: nothing can be revealed");
}

TEST(OpticsVerify, NonFiniteFigureIsAFailure) {
  const Synthetic s = synthetic_print();
  auto rgb = lights({"red-led", "green-led", "blue-led"});
  rgb["red"].primaries[1] = std::numeric_limits<double>::quiet_NaN();  // C under red  // a broken measurement
  auto v = verify_print(s.cmy, s.layers, rgb, InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->pass);
  EXPECT_FALSE(row(*v, "bones", "red-led").revealed);
  bool named = false;
  for (const auto& f : v->failures) named |= f == "bones under red-led: a figure is not a finite number";
  EXPECT_TRUE(named) << ::testing::PrintToString(v->failures);
}

TEST(OpticsVerify, ThresholdsOutsideTheUnitRangeAreRefused) {
  const Synthetic s = synthetic_print();
  const auto rgb = lights({"red", "green", "blue"});
  for (const Thresholds t : {Thresholds{std::numeric_limits<double>::quiet_NaN(), 0.15}, Thresholds{0.9, -1},
                             Thresholds{std::numeric_limits<double>::infinity(), 0.15}}) {
    auto v = verify_print(s.cmy, s.layers, rgb, InkModelKind::ideal, t);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(v.error().message().find("thresholds must be numbers in [0, 1]"), std::string::npos);
  }
}

}  // namespace
}  // namespace ae::optics
