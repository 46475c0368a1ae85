// SPDX-License-Identifier: GPL-2.0-or-later
// The verifier on prints whose layers overlap or lie on a tinted background: what a compensated
// separation makes, and what the head example has (airways inside the skin, bone over skin).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "optics/verify.h"

namespace ae::optics {
namespace {

constexpr int kSize = 160;

cv::Mat blank_mask() { return cv::Mat::zeros(kSize, kSize, CV_8UC1); }
cv::Mat blank_print() { return cv::Mat(kSize, kSize, CV_32FC3, cv::Scalar(0, 0, 0)); }
cv::Mat square_mask() {
  cv::Mat m = blank_mask();
  cv::rectangle(m, cv::Rect(20, 20, 120, 120), 255, cv::FILLED);
  return m;
}
cv::Mat disc_mask(cv::Point centre, int radius) {
  cv::Mat m = blank_mask();
  cv::circle(m, centre, radius, 255, cv::FILLED);
  return m;
}

std::map<std::string, Light> leds() { return light_map({"red-led", "green-led", "blue-led"}).value(); }
const Light& led(const char* primary) {
  static const auto set = leds();
  return set.at(primary);
}

double measured_l(double c, double m, double y, const char* primary) {
  return luminance(c, m, y, led(primary), InkModelKind::measured);
}

const LayerFigures& row(const Verdict& v, std::string_view layer, std::string_view light) {
  for (const auto& f : v.layers)
    if (f.layer == layer && f.light == light) return f;
  ADD_FAILURE() << "no row " << layer << " / " << light;
  return v.layers.front();
}

bool has_failure(const Verdict& v, const std::string& message) {
  return std::find(v.failures.begin(), v.failures.end(), message) != v.failures.end();
}

// The head's layout: airways (yellow) wholly inside the skin (magenta). The old "bright under
// green" rule dropped every airway pixel (IoU 0); now they are revealed, and the skin's ghost
// under blue is reported as the leak it is.
TEST(OpticsVerifyOverlap, YellowWhollyInsideMagentaIsRevealedUnderBlueLed) {
  const cv::Mat skin = square_mask(), airways = disc_mask({80, 80}, 30);
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  cmy.setTo(cv::Scalar(0, 1, 1), airways);
  const std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin}, {"airways", Ink::yellow, airways}};
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const LayerFigures& f = row(*v, "airways", "blue-led");
  EXPECT_EQ(f.rule, "dark under blue-led");
  EXPECT_GE(f.iou, 0.99);
  EXPECT_TRUE(f.revealed);
  EXPECT_NEAR(f.structure_luminance, measured_l(0, 1, 1, "blue"), 1e-6);  // MY, 0.031
  EXPECT_DOUBLE_EQ(f.background, 1.0);                                    // paper around the square
  // The skin is 0.232 under blue: a ghost of 0.77 outside the airways. Inside them there is no
  // airway pixel without skin to compare with, so the matched leak cannot be measured (0).
  EXPECT_NEAR(f.leak_outside_by_layer.at("skin"), 1 - measured_l(0, 1, 0, "blue"), 1e-6);
  EXPECT_DOUBLE_EQ(f.leak_matched_by_layer.at("skin"), 0.0);
  EXPECT_DOUBLE_EQ(f.leak_by_layer.at("skin"), f.leak_outside_by_layer.at("skin"));
  EXPECT_FALSE(f.leak_ok);
  EXPECT_TRUE(has_failure(*v, "skin leaks under blue-led: 0.77 > 0.15"));
  EXPECT_FALSE(has_failure(*v, "airways not revealed under blue-led: IoU 0.00 < 0.90"));
}

// A pedestal (a light uniform tint over the whole figure) is the background, not a dark region.
TEST(OpticsVerifyOverlap, TintedBackgroundDoesNotCountAsDark) {
  const cv::Vec3f pedestal(0.05F, 0.0F, 0.6F);
  cv::Mat cmy = blank_print();
  cmy(cv::Rect(10, 10, 140, 140)).setTo(cv::Scalar(pedestal[0], pedestal[1], pedestal[2]));  // the figure area
  const cv::Mat airways = disc_mask({80, 80}, 30);
  cmy.setTo(cv::Scalar(pedestal[0], 0, 1), airways);
  const std::vector<LayerSpec> layers = {{"airways", Ink::yellow, airways}};
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const LayerFigures& f = row(*v, "airways", "blue-led");
  const double tint = measured_l(pedestal[0], pedestal[1], pedestal[2], "blue");
  EXPECT_NEAR(f.background, tint, 1e-6);
  EXPECT_NEAR(f.structure_luminance, measured_l(pedestal[0], 0, 1, "blue"), 1e-6);
  EXPECT_NEAR(f.threshold, std::sqrt(f.background * f.structure_luminance), 1e-9);
  // Referenced to paper (the old threshold (1 + ink) / 2) the whole tint would be dark.
  ASSERT_LT(tint, 0.5 * (1.0 + f.ink_luminance));
  EXPECT_GE(f.iou, 0.99);
  EXPECT_TRUE(f.revealed);
  EXPECT_NEAR(f.contrast, f.background / f.structure_luminance, 1e-9);
  EXPECT_NEAR(f.contrast, tint / measured_l(pedestal[0], 0, 1, "blue"), 1e-5);  // L is a float image
  EXPECT_TRUE(v->pass) << ::testing::PrintToString(v->failures);
}

// Bone (cyan) over skin (magenta) under green: the bone's ghost is inside the skin, where the old
// leak (outside the revealed layer only) saw nothing.
TEST(OpticsVerifyOverlap, BoneOverMagentaShowsItsMatchedGhostUnderGreen) {
  const cv::Mat skin = square_mask(), bone = disc_mask({80, 80}, 30);
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  cmy.setTo(cv::Scalar(1, 1, 0), bone);
  const std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin}, {"bone", Ink::cyan, bone}};
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const LayerFigures& f = row(*v, "skin", "green-led");
  const double expected = 1 - measured_l(1, 1, 0, "green") / measured_l(0, 1, 0, "green");  // 1 − L_CM / L_M
  EXPECT_NEAR(expected, 1 - 0.037 / 0.057, 0.01);  // color.md §2, green LED row
  EXPECT_NEAR(f.leak_matched_by_layer.at("bone"), expected, 1e-6);
  EXPECT_GT(f.leak_matched_by_layer.at("bone"), 0.15);
  EXPECT_DOUBLE_EQ(f.leak_outside_by_layer.at("bone"), 0.0);  // what the old leak reported
  EXPECT_DOUBLE_EQ(f.leak_by_layer.at("bone"), f.leak_matched_by_layer.at("bone"));
  EXPECT_FALSE(f.leak_ok);
  EXPECT_TRUE(has_failure(*v, "bone leaks under green-led: 0.35 > 0.15"));
  EXPECT_TRUE(row(*v, "bone", "red-led").revealed);
}

// Magenta amount that makes cyan + magenta look like `target` under green (bisection: L falls
// as magenta rises).
double magenta_matching(double target) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (measured_l(1, mid, 0, "green") > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A compensated-like print made by hand: inside the bone the magenta is lowered so that under
// green the bone is invisible in the skin. The skin is shaded (left full, right 80 %; cyan alone
// is darker than less magenta under green, 0.465), and the bone lies mostly on the full part, so
// only matching by coverage sees that nothing leaks.
TEST(OpticsVerifyOverlap, CompensatedLikePrintHasNoMatchedGhost) {
  const cv::Mat skin = square_mask(), bone = disc_mask({62, 80}, 30);
  cv::Mat coverage = blank_mask();
  coverage(cv::Rect(20, 20, 60, 120)).setTo(255);
  coverage(cv::Rect(80, 20, 60, 120)).setTo(204);
  cv::Mat cmy = blank_print();
  for (const int level : {255, 204}) {
    cv::Mat part;
    cv::compare(coverage, level, part, cv::CMP_EQ);
    const double amount = level / 255.0;
    cmy.setTo(cv::Scalar(0, amount, 0), part);
    const double target = measured_l(0, amount, 0, "green");
    const double m = magenta_matching(target);
    ASSERT_NEAR(measured_l(1, m, 0, "green"), target, 1e-9);  // reachable
    cmy.setTo(cv::Scalar(1, m, 0), part & bone);
  }
  std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin, coverage}, {"bone", Ink::cyan, bone}};
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const LayerFigures& f = row(*v, "skin", "green-led");
  EXPECT_LT(f.leak_matched_by_layer.at("bone"), 0.005);
  EXPECT_TRUE(f.leak_ok);
  EXPECT_GE(f.iou, 0.99);
  EXPECT_TRUE(row(*v, "bone", "red-led").revealed);

  // Without the coverage the printed magenta stands in for it: no skin pixel outside the bone has
  // the lowered amounts, so there is nothing to compare. A compensated print needs its coverage.
  layers[0].coverage = cv::Mat();
  auto by_ink = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(by_ink.ok()) << by_ink.error().message();
  EXPECT_DOUBLE_EQ(row(*by_ink, "skin", "green-led").leak_matched_by_layer.at("bone"), 0.0);
}

// A direct print with a shaded layer and no coverage map: the printed amount of the layer's ink is
// its coverage. Ideal dyes: cyan does not touch green, so the bone shows no ghost in the skin,
// however the skin is shaded; compared as one group, the darker ink under the bone would read as a ghost.
TEST(OpticsVerifyOverlap, ShadedDirectPrintIsMatchedByItsPrintedInk) {
  const cv::Mat skin = square_mask(), bone = disc_mask({110, 80}, 25);
  std::vector<cv::Mat> ch(3);
  for (auto& c : ch) c = cv::Mat::zeros(kSize, kSize, CV_32FC1);
  for (int x = 20; x < 140; ++x)  // magenta from 0.6 at the left to 1 at the right
    ch[1](cv::Rect(x, 20, 1, 120)).setTo(0.6 + 0.4 * (x - 20) / 119.0);
  ch[0].setTo(1.0F, bone);
  cv::Mat cmy;
  cv::merge(ch, cmy);
  const std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin}, {"bone", Ink::cyan, bone}};
  const auto ideal = light_map({"red", "green", "blue"}).value();
  auto v = verify_print(cmy, layers, ideal, InkModelKind::ideal, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_LT(row(*v, "skin", "green").leak_matched_by_layer.at("bone"), 0.001);  // bins of 1/4095
  EXPECT_TRUE(v->pass) << ::testing::PrintToString(v->failures);
  std::vector<LayerSpec> one_bin = layers;  // a constant coverage: the whole skin is one group
  one_bin[0].coverage = cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(255));
  auto lumped = verify_print(cmy, one_bin, ideal, InkModelKind::ideal, {});
  ASSERT_TRUE(lumped.ok()) << lumped.error().message();
  EXPECT_GT(row(*lumped, "skin", "green").leak_matched_by_layer.at("bone"), 0.15);
  // The measured model does see cyan under green: 1 − L_CM / L_M at every shade, ≥ 0.15.
  auto measured = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(measured.ok()) << measured.error().message();
  EXPECT_GT(row(*measured, "skin", "green-led").leak_matched_by_layer.at("bone"), 0.15);
}

// Pixels that differ in a third layer too are not compared: airways (yellow) fill the bone's left
// half only, so "bone present" and "bone absent" are matched within airways and outside them.
TEST(OpticsVerifyOverlap, MatchedLeakComparesOnlyPixelsThatDifferInOneLayer) {
  const cv::Mat skin = square_mask(), bone = disc_mask({80, 80}, 30);
  cv::Mat airways = blank_mask();
  cv::rectangle(airways, cv::Rect(20, 20, 60, 120), 255, cv::FILLED);
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  cmy.setTo(cv::Scalar(0, 1, 1), airways);
  cmy.setTo(cv::Scalar(1, 1, 0), bone & ~airways);
  cmy.setTo(cv::Scalar(1, 1, 1), bone & airways);
  const std::vector<LayerSpec> layers = {
      {"skin", Ink::magenta, skin}, {"bone", Ink::cyan, bone}, {"airways", Ink::yellow, airways}};
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  const double with_air = 1 - measured_l(1, 1, 1, "green") / measured_l(0, 1, 1, "green");
  const double without_air = 1 - measured_l(1, 1, 0, "green") / measured_l(0, 1, 0, "green");
  const double matched = row(*v, "skin", "green-led").leak_matched_by_layer.at("bone");
  // Equal halves of the bone on either side (less the ±1 px edges): the mean of the two.
  EXPECT_NEAR(matched, 0.5 * (with_air + without_air), 0.01);
  EXPECT_GT(matched, std::min(with_air, without_air) - 1e-9);
  EXPECT_LT(matched, std::max(with_air, without_air) + 1e-9);
}

TEST(OpticsVerifyOverlap, CoverageOfTheWrongSizeOrTypeIsInvalidInput) {
  const cv::Mat skin = square_mask();
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  const auto check = [&](const cv::Mat& coverage, const std::string& expected) {
    const std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin, coverage}};
    auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.error().kind(), ErrorKind::invalid_input);
    EXPECT_EQ(v.error().message(), expected);
    auto prepared = prepare_print(cmy, layers);
    ASSERT_FALSE(prepared.ok());
    EXPECT_EQ(prepared.error().kind(), ErrorKind::invalid_input);
  };
  check(cv::Mat::zeros(kSize, kSize + 1, CV_8UC1),
        "failed to verify print: layer \"skin\": coverage is 161x160 but the print is 160x160");
  check(cv::Mat::zeros(1, 1, CV_8UC1),
        "failed to verify print: layer \"skin\": coverage is 1x1 but the print is 160x160");
  check(cv::Mat::zeros(kSize, kSize, CV_32FC1),
        "failed to verify print: layer \"skin\": coverage must be CV_8UC1 (0–255), got depth 5 with 1 channels");
  check(cv::Mat::zeros(kSize, kSize, CV_8UC3),
        "failed to verify print: layer \"skin\": coverage must be CV_8UC1 (0–255), got depth 0 with 3 channels");
  check(cv::Mat::zeros(kSize, kSize, CV_16UC1),
        "failed to verify print: layer \"skin\": coverage must be CV_8UC1 (0–255), got depth 2 with 1 channels");
}

TEST(OpticsVerifyOverlap, MoreLayersThanPatternBitsIsInvalidInput) {
  const cv::Mat skin = square_mask();
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  std::vector<LayerSpec> layers;
  for (int i = 0; i < 65; ++i) layers.push_back({"layer" + std::to_string(i), Ink::magenta, skin});
  auto v = verify_print(cmy, layers, leds(), InkModelKind::measured, {});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().kind(), ErrorKind::invalid_input);
  EXPECT_EQ(v.error().message(), "failed to verify print: 65 layers given, at most 64 can be checked together");
  layers.pop_back();  // 64 are fine
  EXPECT_TRUE(prepare_print(cmy, layers).ok());
}

TEST(OpticsVerifyOverlap, JsonCarriesTheNewFigures) {
  const cv::Mat skin = square_mask(), bone = disc_mask({80, 80}, 30);
  cv::Mat cmy = blank_print();
  cmy.setTo(cv::Scalar(0, 1, 0), skin);
  cmy.setTo(cv::Scalar(1, 1, 0), bone);
  const std::vector<LayerSpec> layers = {{"skin", Ink::magenta, skin}, {"bone", Ink::cyan, bone}};
  const Verdict v = verify_print(cmy, layers, leds(), InkModelKind::measured, {}).value();
  const nlohmann::json j = to_json(v);
  const nlohmann::json& skin_green = j["layers"][0];
  ASSERT_EQ(skin_green["layer"], "skin");
  EXPECT_DOUBLE_EQ(skin_green["leak_matched_by_layer"]["bone"].get<double>(),
                   row(v, "skin", "green-led").leak_matched_by_layer.at("bone"));
  EXPECT_DOUBLE_EQ(skin_green["leak_outside_by_layer"]["bone"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(skin_green["leak_by_layer"]["bone"].get<double>(),
                   skin_green["leak_matched_by_layer"]["bone"].get<double>());
  for (const char* key : {"background", "structure_luminance", "contrast", "threshold"})
    EXPECT_TRUE(skin_green[key].is_number()) << key;
  auto back = verdict_from_json(nlohmann::json::parse(j.dump()));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(to_json(*back), j);

  nlohmann::json broken = j;
  broken["layers"][1].erase("leak_matched_by_layer");
  EXPECT_EQ(verdict_from_json(broken).error().message(),
            "failed to read verdict: layers[1]: \"leak_matched_by_layer\" must be an object");
  broken = j;
  broken["layers"][0]["leak_outside_by_layer"]["bone"] = "none";
  EXPECT_EQ(verdict_from_json(broken).error().message(),
            "failed to read verdict: layers[0]: leak_outside_by_layer \"bone\" must be a number");
  broken = j;
  broken["layers"][0].erase("background");
  EXPECT_EQ(verdict_from_json(broken).error().message(), "failed to read verdict: layers[0]: missing \"background\"");
  broken = j;
  broken["layers"][0]["structure_luminance"] = true;
  EXPECT_EQ(verdict_from_json(broken).error().message(),
            "failed to read verdict: layers[0]: \"structure_luminance\" must be a number");
}

}  // namespace
}  // namespace ae::optics
