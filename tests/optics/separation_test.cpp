// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/separation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <numeric>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace ae::optics {
namespace {

LightSet leds() { return builtin_light_set("led").value(); }

constexpr auto kMeasured = InkModelKind::measured;

// A head-like print of 64 × 64 px, the direct composite's coverages: skin (magenta, 0.8) covers the
// figure, bone (cyan, 1.0) a disc inside it, airways (yellow, 0.9) a bar inside the skin that
// crosses the bone. Around the figure: nothing.
struct HeadPrint {
  cv::Mat cmy{64, 64, CV_32FC3, cv::Scalar::all(0)};
  cv::Mat skin{64, 64, CV_8UC1, cv::Scalar(0)}, bone = skin.clone(), airways = skin.clone();
  HeadPrint(float bone_cov = 1.0F, float skin_cov = 0.8F, float airways_cov = 0.9F) {
    cv::rectangle(skin, cv::Rect(8, 8, 48, 48), cv::Scalar(255), cv::FILLED);
    cv::circle(bone, {24, 32}, 10, cv::Scalar(255), cv::FILLED);
    cv::rectangle(airways, cv::Rect(20, 28, 28, 8), cv::Scalar(255), cv::FILLED);
    cmy.setTo(cv::Scalar(0, skin_cov, 0), skin);
    for (int r = 0; r < 64; ++r)
      for (int c = 0; c < 64; ++c) {
        auto& p = cmy.at<cv::Vec3f>(r, c);
        if (bone.at<std::uint8_t>(r, c)) p[0] = bone_cov;
        if (airways.at<std::uint8_t>(r, c)) p[2] = airways_cov;
      }
  }
  // The region of pixels holding exactly these layers.
  cv::Mat region(bool with_bone, bool with_skin, bool with_airways) const {
    cv::Mat out(64, 64, CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < 64; ++r)
      for (int c = 0; c < 64; ++c)
        out.at<std::uint8_t>(r, c) = (bone.at<std::uint8_t>(r, c) != 0) == with_bone &&
                                             (skin.at<std::uint8_t>(r, c) != 0) == with_skin &&
                                             (airways.at<std::uint8_t>(r, c) != 0) == with_airways
                                         ? 255
                                         : 0;
    return out;
  }
};

// The largest relative luminance difference between regions that differ only in layers the light
// is not meant to show: for each setting of the shown layer, max |L_i − L_j| / max(L_i, L_j).
double worst_leak(const HeadPrint& print, const cv::Mat& revealed, int shown /*0 bone, 1 skin, 2 airways*/) {
  double worst = 0;
  for (int on = 0; on < 2; ++on) {
    std::vector<double> means;
    for (int combo = 0; combo < 8; ++combo) {
      const bool layers[3] = {(combo & 1) != 0, (combo & 2) != 0, (combo & 4) != 0};
      if (layers[shown] != (on != 0)) continue;
      const cv::Mat where = print.region(layers[0], layers[1], layers[2]);
      if (cv::countNonZero(where) == 0) continue;
      means.push_back(cv::mean(revealed, where)[0]);
    }
    for (double a : means)
      for (double b : means) worst = std::max(worst, std::abs(a - b) / std::max(a, b));
  }
  return worst;
}

class SeparationModels : public ::testing::TestWithParam<bool> {};

// The other layers vanish under each LED once compensated; directly printed they do not.
TEST_P(SeparationModels, HeadLikePrintSeparatesUnderEveryLed) {
  const ModelOptions model = GetParam() ? printed_sheet_model() : ModelOptions{};
  SeparationOptions options;
  options.min_contrast = {2.0, 2.0, 2.0};
  auto sep = build_separation(leds(), kMeasured, model, options);
  ASSERT_TRUE(sep.ok()) << sep.error().message();
  EXPECT_TRUE(sep->meets_request());
  for (const bool partial : {false, true}) {
    const HeadPrint print = partial ? HeadPrint(0.6F, 0.5F, 0.7F) : HeadPrint();
    cv::Mat cmy = print.cmy.clone();
    const auto applied = apply_separation(*sep, cmy);
    ASSERT_TRUE(applied.ok()) << applied.error().message();
    EXPECT_EQ(applied->unreachable_pixels, 0U);
    for (int l = 0; l < 3; ++l) {
      const Light light = leds().by_primary.at(kSeparationPrimaries[l]);
      const cv::Mat compensated = reveal(cmy, light, kMeasured, model).value();
      const cv::Mat direct = reveal(print.cmy, light, kMeasured, model).value();
      const int shown = l == 0 ? 0 : l == 1 ? 1 : 2;
      EXPECT_LE(worst_leak(print, compensated, shown), 0.01) << light.name << (partial ? " partial" : " solid");
      if (l > 0 && !partial) {
        EXPECT_GT(worst_leak(print, direct, shown), 0.1) << light.name << ": a check that cannot fail";
      }
    }
    // The airways' contrast under blue: the background over the airways (inside the skin, off the bone).
    const cv::Mat blue = reveal(cmy, leds().by_primary.at("blue"), kMeasured, model).value();
    const double background = cv::mean(blue, print.region(false, false, false))[0];
    const double airways = cv::mean(blue, print.region(false, true, true))[0];
    const double coverage = partial ? 0.7 : 0.9;
    EXPECT_GE(background / airways, std::pow(2.0, coverage) * std::pow(10.0, -0.01)) << (partial ? "partial" : "solid");
  }
}

INSTANTIATE_TEST_SUITE_P(DotGain, SeparationModels, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "Fogra39Tvi" : "NoTvi"; });

// The pedestal for the head's assignment with the LEDs, near what issue 7's prototype found
// (C 0.05, M 0–0.025, Y 0.475–0.625 for contrasts 1.8–2.6), and its figures.
TEST(OpticsSeparation, PedestalForTheLedsIsNearThePrototype) {
  for (const double k : {1.8, 2.0, 2.6}) {
    for (const bool tvi : {false, true}) {
      SeparationOptions options;
      options.min_contrast = {k, k, k};
      options.max_pedestal = 0.8;
      const auto start = std::chrono::steady_clock::now();
      const CoverageUse use = coverage_use(HeadPrint(1.0F, 0.8F, 0.9F).cmy, 33).value();
      auto sep = build_separation(leds(), kMeasured, tvi ? printed_sheet_model() : ModelOptions{}, options, &use);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ASSERT_TRUE(sep.ok()) << sep.error().message();
      const auto& p = sep->pedestal;
      std::cout << fmt::format(
          "contrast {} {}: pedestal C {:.3f} M {:.3f} Y {:.3f}, backgrounds {:.2f} / {:.2f} / "
          "{:.2f}, contrasts {:.2f} / {:.2f} / {:.2f}, unreachable {:.4f} (needed {:.4f}), "
          "{:.1f} ms\n",
          k, tvi ? "FOGRA39 TVI" : "no TVI", p[0], p[1], p[2], sep->background[0], sep->background[1],
          sep->background[2], sep->contrast[0], sep->contrast[1], sep->contrast[2], sep->unreachable_entries,
          sep->unreachable_needed, seconds * 1e3);
      EXPECT_TRUE(sep->meets_request());
      EXPECT_LE(p[0], 0.1);
      EXPECT_LE(p[1], 0.15);
      EXPECT_GE(p[2], 0.25);
      EXPECT_LE(p[2], 0.6);
      for (int l = 0; l < 3; ++l) EXPECT_GE(sep->background[l], 0.4);
      for (int l = 0; l < 3; ++l) EXPECT_NEAR(sep->contrast[l], k, 0.03 * k);
    }
  }
}

// 33³ entries in well under 100 ms (measured, not assumed: this is the table print2d builds).
// How long a table takes is a benchmark figure (docs/performance.md), never a unit test's check:
// this test checks what a table and a search give, not their speed.
TEST(OpticsSeparation, TableAndSearchCoverTheGrid) {
  auto sep = build_separation_table(leds(), kMeasured, printed_sheet_model(), {0.05, 0.0, 0.5}, {2.0, 2.0, 2.0});
  ASSERT_TRUE(sep.ok()) << sep.error().message();
  EXPECT_EQ(sep->table.size(), 33U * 33U * 33U);
  EXPECT_EQ(sep->reached.size(), 33U * 33U * 33U);
  const CoverageUse use = coverage_use(HeadPrint().cmy, 33).value();
  auto searched = build_separation(leds(), kMeasured, printed_sheet_model(), {}, &use);
  ASSERT_TRUE(searched.ok()) << searched.error().message();
  EXPECT_EQ(searched->table.size(), 33U * 33U * 33U);
  EXPECT_EQ(searched->unreachable_needed, 0.0);
}

// Under block dyes a light sees only its own ink: the table is the direct print's tone curve,
// c = 1 − k^(−a_r), independent of the other coverages, on an empty pedestal.
TEST(OpticsSeparation, IdealModelIsTheDirectPrintOnAnEmptyPedestal) {
  SeparationOptions options;
  options.min_contrast = {4.0, 3.0, 2.0};
  options.grid = 9;
  auto sep = build_separation(builtin_light_set("ideal").value(), InkModelKind::ideal, {}, options);
  ASSERT_TRUE(sep.ok()) << sep.error().message();
  EXPECT_EQ(sep->pedestal, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(sep->unreachable_entries, 0.0);
  for (int b = 0; b < 9; ++b)
    for (int g = 0; g < 9; ++g)
      for (int r = 0; r < 9; ++r) {
        const cv::Vec3f x = sep->table[(std::size_t(b) * 9 + g) * 9 + r];
        const std::array<double, 3> a = {r / 8.0, g / 8.0, b / 8.0};
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(x[k], 1.0 - std::pow(options.min_contrast[k], -a[k]), 2e-3) << r << g << b << " ink " << k;
      }
  for (int l = 0; l < 3; ++l) {
    EXPECT_NEAR(sep->background[l], 1.0, 1e-9);
    EXPECT_NEAR(sep->contrast[l], options.min_contrast[l], 0.03);
  }
}

TEST(OpticsSeparation, LookupInterpolatesTheTableAndClamps) {
  auto sep = build_separation_table(leds(), kMeasured, {}, {0.05, 0.0, 0.5}, {2.0, 2.0, 2.0}, {.grid = 5});
  ASSERT_TRUE(sep.ok());
  const auto entry = [&](int r, int g, int b) { return sep->table[(std::size_t(b) * 5 + g) * 5 + r]; };
  EXPECT_EQ(separate_pixel(*sep, {0, 0, 0}), entry(0, 0, 0));
  EXPECT_EQ(separate_pixel(*sep, {1, 1, 1}), entry(4, 4, 4));
  EXPECT_EQ(separate_pixel(*sep, {2, -1, 1}), entry(4, 0, 4));  // clamped to the cube
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const cv::Vec3f odd = separate_pixel(*sep, {nan, inf, -inf});  // NaN reads as 0, never as an index
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(odd[k], entry(0, 4, 0)[k], 1e-6);
  const cv::Vec3f mid = separate_pixel(*sep, {0.125F, 0, 0});  // halfway between entries 0 and 1 along red
  const cv::Vec3f expect = 0.5F * (entry(0, 0, 0) + entry(1, 0, 0));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k], expect[k], 1e-6);
}

TEST(OpticsSeparation, ApplyWorksOnAViewAndLeavesTheRestAlone) {
  auto sep = build_separation_table(leds(), kMeasured, {}, {0.05, 0.0, 0.5}, {2.0, 2.0, 2.0}, {.grid = 5});
  ASSERT_TRUE(sep.ok());
  cv::Mat page(20, 30, CV_32FC3, cv::Scalar::all(0));
  auto applied = apply_separation(*sep, page(cv::Rect(5, 5, 10, 10)));
  ASSERT_TRUE(applied.ok());
  EXPECT_EQ(applied->pixels, 100U);
  EXPECT_EQ(page.at<cv::Vec3f>(0, 0), cv::Vec3f(0, 0, 0));  // the margin stays bare paper
  EXPECT_EQ(page.at<cv::Vec3f>(6, 6), sep->table[0]);       // the area gets the pedestal
  EXPECT_NEAR(page.at<cv::Vec3f>(6, 6)[2], 0.5F, 1e-3);
  EXPECT_EQ(page.at<cv::Vec3f>(15, 15), cv::Vec3f(0, 0, 0));
}

TEST(OpticsSeparation, ApplyRefusesBadImages) {
  auto sep = build_separation_table(leds(), kMeasured, {}, {0.05, 0.0, 0.5}, {2.0, 2.0, 2.0}, {.grid = 3});
  ASSERT_TRUE(sep.ok());
  EXPECT_FALSE(apply_separation(*sep, cv::Mat()).ok());
  const auto gray = apply_separation(*sep, cv::Mat(4, 4, CV_32FC1, cv::Scalar(0)));
  ASSERT_FALSE(gray.ok());
  EXPECT_NE(gray.error().message().find("CV_32FC3"), std::string::npos) << gray.error().message();
  cv::Mat nan(4, 4, CV_32FC3, cv::Scalar::all(0.5));
  nan.at<cv::Vec3f>(2, 2)[1] = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat before = nan.clone();
  const auto bad = apply_separation(*sep, nan);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("NaN"), std::string::npos) << bad.error().message();
  EXPECT_EQ(nan.at<cv::Vec3f>(0, 0), before.at<cv::Vec3f>(0, 0));  // untouched
  Separation empty;
  EXPECT_FALSE(apply_separation(empty, cv::Mat(2, 2, CV_32FC3, cv::Scalar::all(0))).ok());
}

// An unreachable request is not an error: the best contrast that can be reached, with the
// shortfall visible, and unreached pixels counted.
TEST(OpticsSeparation, UnreachableContrastFallsBackToTheBestReachable) {
  SeparationOptions options;
  options.min_contrast = {20.0, 20.0, 20.0};
  options.max_pedestal = 0.3;
  options.grid = 9;
  auto sep = build_separation(leds(), kMeasured, {}, options);
  ASSERT_TRUE(sep.ok()) << sep.error().message();
  EXPECT_FALSE(sep->meets_request());
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(sep->contrast_asked[l], 20.0);
    EXPECT_LT(sep->contrast[l], 20.0);
    EXPECT_GE(sep->contrast[l], 1.05);
  }
  // A table asked for more than the inks can give has unreached entries, and they are counted.
  auto too_much = build_separation_table(leds(), kMeasured, {}, {0, 0, 0}, {20.0, 20.0, 20.0}, {.grid = 5});
  ASSERT_TRUE(too_much.ok());
  EXPECT_GT(too_much->unreachable_entries, 0.0);
  cv::Mat full(2, 2, CV_32FC3, cv::Scalar(1.0, 0.0, 0.0));  // cyan alone: its green density cannot cancel
  auto applied = apply_separation(*too_much, full);
  ASSERT_TRUE(applied.ok());
  EXPECT_EQ(applied->unreachable_pixels, 4U);
}

TEST(OpticsSeparation, NothingReachableIsAnErrorNamingTheLightsAndContrast) {
  SeparationOptions options;
  options.min_contrast = {2.0, 2.0, 2.0};
  options.max_pedestal = 0.0;  // no pedestal: magenta's blue density cannot be cancelled
  options.grid = 5;
  auto sep = build_separation(leds(), kMeasured, {}, options);
  ASSERT_FALSE(sep.ok());
  const std::string m = sep.error().message();
  EXPECT_NE(m.find("red-led, green-led, blue-led"), std::string::npos) << m;
  EXPECT_NE(m.find("2.00"), std::string::npos) << m;
  EXPECT_EQ(sep.error().kind(), ErrorKind::invalid_input);
}

void expect_refused(const SeparationOptions& options, const std::string& names, const ModelOptions& model = {}) {
  auto sep = build_separation(leds(), kMeasured, model, options);
  ASSERT_FALSE(sep.ok()) << names;
  EXPECT_EQ(sep.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(sep.error().message().find(names), std::string::npos) << sep.error().message();
}

TEST(OpticsSeparation, BadOptionsAreErrorsNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double k : {nan, -2.0, 0.5, 1.0, 1e6, std::numeric_limits<double>::infinity()}) {
    SeparationOptions o;
    o.min_contrast = {2.0, 2.0, k};
    expect_refused(o, "min_contrast under the blue light");
    expect_refused(o, fmt::format("got {}", k));
  }
  for (const double p : {nan, -0.1, 1.5}) {
    SeparationOptions o;
    o.max_pedestal = p;
    expect_refused(o, fmt::format("max_pedestal must be an amount in [0, 1], got {}", p));
  }
  for (const int n : {-1, 0, 1, 130, 100000}) {
    SeparationOptions o;
    o.grid = n;
    expect_refused(o, fmt::format("got {}", n));
  }
  for (const double t : {nan, 0.0, -1.0, 1.0}) {
    SeparationOptions o;
    o.tolerance = t;
    expect_refused(o, "tolerance");
  }
  for (const double s : {nan, 0.0, 2.0}) {
    SeparationOptions o;
    o.pedestal_step = s;
    expect_refused(o, "pedestal step");
  }
  ModelOptions tvi;
  tvi.tvi_at_50 = {0.1, 0.3, 0.1};
  expect_refused({}, "magenta tone value increase", tvi);
  ModelOptions yn;
  yn.yule_nielsen_n = nan;
  expect_refused({}, "Yule-Nielsen n", yn);
  auto table = build_separation_table(leds(), kMeasured, {}, {0.0, nan, 0.0}, {2, 2, 2});
  ASSERT_FALSE(table.ok());
  EXPECT_NE(table.error().message().find("magenta"), std::string::npos) << table.error().message();
}

TEST(OpticsSeparation, ASetMissingALightIsAnError) {
  LightSet set = leds();
  set.by_primary.erase("green");
  auto sep = build_separation(set, kMeasured, {});
  ASSERT_FALSE(sep.ok());
  EXPECT_NE(sep.error().message().find("no green light"), std::string::npos) << sep.error().message();
  LightSet wrong = leds();
  wrong.by_primary["blue"] = light_by_name("red-led").value();
  auto w = build_separation(wrong, kMeasured, {});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message().find("red-led"), std::string::npos) << w.error().message();
}

TEST(OpticsSeparation, CoverageUseMarksTheCellsAPrintUses) {
  cv::Mat cmy(2, 2, CV_32FC3, cv::Scalar::all(0));
  cmy.at<cv::Vec3f>(0, 1) = {1.0F, 0.8F, 0.0F};   // a_r = 1 lies in the last cell
  cmy.at<cv::Vec3f>(1, 1) = {0.3F, 2.0F, -1.0F};  // clamped
  auto use = coverage_use(cmy, 5);
  ASSERT_TRUE(use.ok()) << use.error().message();
  ASSERT_EQ(use->cells.size(), 64U);
  const auto cell = [&](int r, int g, int b) { return use->cells[(std::size_t(b) * 4 + g) * 4 + r]; };
  EXPECT_EQ(cell(0, 0, 0), 1);
  EXPECT_EQ(cell(3, 3, 0), 1);
  EXPECT_EQ(cell(1, 3, 0), 1);
  EXPECT_EQ(std::accumulate(use->cells.begin(), use->cells.end(), 0), 3);
  for (const int n : {-3, 0, 1, 130}) {
    const auto bad = coverage_use(cmy, n);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message().find(fmt::format("got {}", n)), std::string::npos) << bad.error().message();
  }
  EXPECT_FALSE(coverage_use(cv::Mat(), 5).ok());
  EXPECT_FALSE(coverage_use(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)), 5).ok());
  cmy.at<cv::Vec3f>(0, 0)[2] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(coverage_use(cmy, 5).ok());
  // A malformed use is refused by the search.
  CoverageUse wrong{5, std::vector<std::uint8_t>(10, 1)};
  EXPECT_FALSE(build_separation(leds(), kMeasured, {}, {}, &wrong).ok());
}

TEST(OpticsSeparation, ResultNamesItsLights) {
  auto sep = build_separation_table(leds(), kMeasured, {}, {0.05, 0.0, 0.5}, {2.0, 2.0, 2.0}, {.grid = 3});
  ASSERT_TRUE(sep.ok());
  EXPECT_EQ(sep->light_set, "led");
  EXPECT_EQ(sep->light_set_label, "LEDs (630, 525, 460 nm)");
  EXPECT_EQ(sep->lights, (std::array<std::string, 3>{"red-led", "green-led", "blue-led"}));
  // Backgrounds are the pedestal's luminance under each light, from the model itself.
  for (int l = 0; l < 3; ++l)
    EXPECT_NEAR(sep->background[l], luminance(0.05, 0.0, 0.5, leds().by_primary.at(kSeparationPrimaries[l]), kMeasured),
                1e-9);
}

}  // namespace
}  // namespace ae::optics
