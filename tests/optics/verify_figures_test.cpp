// SPDX-License-Identifier: GPL-2.0-or-later
// The worked figures of optics/README.md ("Figures on two test prints"): this test prints the
// table's rows (typed into the README from its output) and asserts the key numbers.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>
#include <tuple>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "optics/verify.h"

namespace ae::optics {
namespace {

constexpr int kSize = 200;

struct Print {
  cv::Mat cmy;
  std::vector<LayerSpec> layers;
};

cv::Mat blank_mask() { return cv::Mat::zeros(kSize, kSize, CV_8UC1); }

// verify_test's print: a solid cyan disc, magenta square and yellow triangle that do not touch.
Print apart() {
  Print p{cv::Mat(kSize, kSize, CV_32FC3, cv::Scalar(0, 0, 0)), {}};
  cv::Mat disc = blank_mask(), square = blank_mask(), triangle = blank_mask();
  cv::circle(disc, {55, 55}, 40, 255, cv::FILLED);
  cv::rectangle(square, cv::Rect(110, 20, 70, 70), 255, cv::FILLED);
  const std::vector<cv::Point> tri = {{30, 185}, {100, 115}, {170, 185}};
  cv::fillPoly(triangle, std::vector<std::vector<cv::Point>>{tri}, 255);
  p.cmy.setTo(cv::Scalar(1, 0, 0), disc);
  p.cmy.setTo(cv::Scalar(0, 1, 0), square);
  p.cmy.setTo(cv::Scalar(0, 0, 1), triangle);
  p.layers = {{"bones", Ink::cyan, disc}, {"organs", Ink::magenta, square}, {"skin", Ink::yellow, triangle}};
  return p;
}

// The head's layout, direct: skin (magenta) over the whole figure, airways (yellow) wholly inside
// it, bone (cyan) half inside the skin and half out.
Print head_like() {
  Print p{cv::Mat(kSize, kSize, CV_32FC3, cv::Scalar(0, 0, 0)), {}};
  cv::Mat skin = blank_mask(), airways = blank_mask(), bone = blank_mask();
  cv::rectangle(skin, cv::Rect(20, 20, 140, 160), 255, cv::FILLED);
  cv::circle(airways, {70, 100}, 30, 255, cv::FILLED);
  cv::rectangle(bone, cv::Rect(120, 60, 70, 80), 255, cv::FILLED);
  std::vector<cv::Mat> ch(3);
  for (auto& c : ch) c = cv::Mat::zeros(kSize, kSize, CV_32FC1);
  ch[0].setTo(1.0F, bone);
  ch[1].setTo(1.0F, skin);
  ch[2].setTo(1.0F, airways);
  cv::merge(ch, p.cmy);
  p.layers = {{"bone", Ink::cyan, bone}, {"skin", Ink::magenta, skin}, {"airways", Ink::yellow, airways}};
  return p;
}

Verdict judge(const Print& p, const std::vector<std::string>& lights, InkModelKind kind) {
  auto v = verify_print(p.cmy, p.layers, light_map(lights).value(), kind, {});
  EXPECT_TRUE(v.ok()) << v.error().message();
  return v.ok() ? std::move(v).value() : Verdict{};
}

// "IoU, worst outside ghost (layer), worst matched ghost (layer)" for one row, as in the README.
std::string cell(const LayerFigures& f) {
  const auto worst = [](const std::map<std::string, double>& leaks) {
    std::string text = "0";
    double most = 0;
    for (const auto& [other, g] : leaks) {
      if (g <= most) continue;
      most = g;
      text = fmt::format("{} {:.2f}", other, g);
    }
    return text;
  };
  return fmt::format("{:.2f}, {}, {}", f.iou, worst(f.leak_outside_by_layer), worst(f.leak_matched_by_layer));
}

struct Table {
  Verdict ideal, led, gel;
};

// The three light sets' verdicts on a print, their rows printed as the README's table.
Table table(const char* title, const Print& p) {
  Table t{judge(p, {"red", "green", "blue"}, InkModelKind::ideal),
          judge(p, {"red-led", "green-led", "blue-led"}, InkModelKind::measured),
          judge(p, {"red-gel", "green-gel", "blue-gel"}, InkModelKind::measured)};
  std::cout << title << "\n";
  for (const auto& [label, v] : {std::pair<const char*, const Verdict*>{"any set, ideal", &t.ideal},
                                 {"LEDs, measured", &t.led},
                                 {"gels, measured", &t.gel}}) {
    std::string line = std::string("| ") + label;
    for (const auto& f : v->layers)
      line += " | " + cell(f) + fmt::format(" (bg {:.2f}, t {:.3f})", f.background, f.threshold);
    std::cout << line << " |\n";
  }
  return t;
}

const LayerFigures& row(const Verdict& v, std::string_view layer) {
  for (const auto& f : v.layers)
    if (f.layer == layer) return f;
  ADD_FAILURE() << "no row " << layer;
  return v.layers.front();
}

TEST(OpticsVerifyFigures, ApartPrint) {
  const Table t = table("apart", apart());
  EXPECT_TRUE(t.ideal.pass);
  const Verdict& led = t.led;
  EXPECT_NEAR(row(led, "bones").iou, 1.00, 0.005);
  EXPECT_NEAR(row(led, "organs").iou, 1.00, 0.005);  // cyan (0.465) is lighter than the threshold 0.239
  EXPECT_NEAR(row(led, "organs").leak_outside_by_layer.at("bones"), 0.53, 0.005);
  EXPECT_NEAR(row(led, "skin").iou, 0.51, 0.005);  // magenta (0.232) is darker than the threshold 0.268
  EXPECT_NEAR(row(led, "skin").threshold, 0.268, 0.0005);
  EXPECT_NEAR(row(led, "skin").leak_outside_by_layer.at("organs"), 0.77, 0.005);
  const Verdict& gel = t.gel;
  EXPECT_NEAR(row(gel, "skin").iou, 0.51, 0.005);
  EXPECT_NEAR(row(gel, "skin").leak_outside_by_layer.at("organs"), 0.90, 0.005);
  EXPECT_NEAR(row(gel, "bones").leak_outside_by_layer.at("organs"), 0.19, 0.005);
}

TEST(OpticsVerifyFigures, HeadLikePrint) {
  const Table t = table("head-like", head_like());
  EXPECT_TRUE(t.ideal.pass) << ::testing::PrintToString(t.ideal.failures);
  const Verdict& led = t.led;
  // Under blue, bone over skin (CM 0.175) is as dark as the threshold (0.176): false positives.
  EXPECT_NEAR(row(led, "airways").iou, 0.47, 0.005);
  EXPECT_NEAR(row(led, "airways").leak_outside_by_layer.at("skin"), 0.78, 0.005);
  // Under green the bone's ghost: 0.53 outside the skin, 0.35 inside it (matched).
  EXPECT_NEAR(row(led, "skin").leak_outside_by_layer.at("bone"), 0.53, 0.005);
  EXPECT_NEAR(row(led, "skin").leak_matched_by_layer.at("bone"), 0.35, 0.005);
  EXPECT_NEAR(row(led, "bone").leak_matched_by_layer.at("skin"), 0.03, 0.005);
  const Verdict& gel = t.gel;
  EXPECT_NEAR(row(gel, "airways").iou, 0.13, 0.005);
  EXPECT_NEAR(row(gel, "skin").leak_matched_by_layer.at("bone"), 0.38, 0.005);
}

}  // namespace
}  // namespace ae::optics
