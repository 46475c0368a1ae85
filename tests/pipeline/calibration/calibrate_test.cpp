// SPDX-License-Identifier: GPL-2.0-or-later
// calibrate without a camera: simulated photos of the chart (measured model with a known
// Yule–Nielsen n, random homography, blur, noise, vignetting, white balance off, JPEG 70) must
// give back each light's primaries within 5 %, and every bad photo a clear error naming it.
#include <gtest/gtest.h>

#include <fstream>

#include "optics/ink_file.h"
#include "optics/light.h"
#include "pipeline/calibration/calibrate.h"
#include "pipeline/calibration/chart.h"
#include "pipeline/calibration/ink_file.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/synthetic_photo.h"
#include "tests/support/shared_data.h"

namespace ae::calibration {
namespace {

constexpr double kTrueN = 1.6;
constexpr int kDpi = 100;  // the chart at 100 dpi: 79 px markers, 47 px patches

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

cv::Mat chart_page() {
  auto chart = make_chart(print::PaperSize::a4, kDpi);
  auto cmy = render_chart(*chart);
  return *cmy;
}

std::string chart_photo(const cv::Mat& cmy, const std::string& light_name, std::uint64_t seed) {
  auto light = optics::light_by_name(light_name);
  PhotoConditions conditions;
  conditions.seed = seed;
  auto jpeg = synthetic_photo(cmy, *light, optics::InkModelKind::measured, {kTrueN}, conditions);
  EXPECT_TRUE(jpeg.ok()) << jpeg.error().message();
  return jpeg.ok() ? *jpeg : std::string();
}

TEST(Calibrate, RecoversPrimariesWithin5PercentFromSimulatedPhotos) {
  const test::TempDir dir;
  const cv::Mat cmy = chart_page();
  std::vector<PhotoInput> inputs;
  const std::vector<std::string> lights = {"red-led", "green-led", "blue-led"};
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const auto file = dir / (lights[i] + ".jpg");
    write_bytes(file, chart_photo(cmy, lights[i], 11 + i));
    inputs.push_back({file, ""});
  }
  auto result = calibrate(inputs);
  ASSERT_TRUE(result.ok()) << result.error().message();
  ASSERT_EQ(result->lights.size(), 3U);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const optics::Light truth = *optics::light_by_name(lights[i]);
    const FittedLight& fit = result->lights[i];
    EXPECT_EQ(fit.reveals, truth.reveals);
    EXPECT_EQ(result->photos[i].decided_by, "paper colour");
    for (std::size_t k = 0; k < optics::kPrimaryCount; ++k) {
      // 5 % of the value, or 0.01 of paper for the darkest overprints (8-bit JPEG of a black patch).
      const double tolerance = std::max(0.05 * truth.primaries[k], 0.01);
      EXPECT_NEAR(fit.primaries[k], truth.primaries[k], tolerance)
          << lights[i] << " " << optics::primary_name(static_cast<optics::Primary>(k));
    }
    EXPECT_NEAR(fit.yule_nielsen_n, kTrueN, 0.3) << lights[i];
    EXPECT_LT(fit.rms, 0.02) << lights[i];
  }
  // The ink file `lights = FILE` reads gives the fitted lights back.
  const std::string text = format_calibration(result->lights, "inks");
  auto set = optics::parse_ink_file(text, "inks.toml");
  ASSERT_TRUE(set.ok()) << set.error().message() << "\n" << text;
  EXPECT_EQ(set->name, "inks");
  ASSERT_EQ(set->by_primary.size(), 3U);
  for (const FittedLight& fit : result->lights) {
    const optics::Light& light = set->by_primary.at(fit.reveals);
    EXPECT_EQ(light.name, calibrated_light_name(fit.reveals));
    for (std::size_t k = 0; k < optics::kPrimaryCount; ++k) EXPECT_NEAR(light.primaries[k], fit.primaries[k], 0.6e-4);
    const optics::InkFit& ink_fit = set->fit_by_primary.at(fit.reveals);
    ASSERT_TRUE(ink_fit.yule_nielsen_n.has_value());
    EXPECT_NEAR(*ink_fit.yule_nielsen_n, fit.yule_nielsen_n, 0.006);
    ASSERT_TRUE(ink_fit.tvi_at_50.has_value());                        // C under red, M under green, Y under blue
    for (const double tvi : *ink_fit.tvi_at_50) EXPECT_GT(tvi, 0.05);  // n = 1.6 is dot gain
  }
}

TEST(Calibrate, TellsTheBlueGelByItsPaperColourAndTakesTheFlagOverIt) {
  const cv::Mat cmy = chart_page();
  auto rgb = decode_jpeg(chart_photo(cmy, "blue-gel", 5), "blue-gel photo");
  ASSERT_TRUE(rgb.ok()) << rgb.error().message();
  // Lee 119 makes magenta darker than yellow: only the paper's colour tells it is blue.
  auto photo = read_chart_photo(*rgb, "blue-gel photo", "");
  ASSERT_TRUE(photo.ok()) << photo.error().message();
  EXPECT_EQ(photo->reveals, "blue");
  auto flagged = read_chart_photo(*rgb, "blue-gel photo", "green-led");
  ASSERT_TRUE(flagged.ok());
  EXPECT_EQ(flagged->reveals, "green");
  EXPECT_EQ(flagged->decided_by, "flag");
  for (const char* bad : {"white", "purple", ""}) {
    if (std::string(bad).empty()) continue;
    const auto r = read_chart_photo(*rgb, "blue-gel photo", bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message().find("unknown light"), std::string::npos) << r.error().message();
  }
}

TEST(Calibrate, SaysWhichLightWhenNoneCanBeTold) {
  const cv::Mat cmy = chart_page();
  auto white = optics::light_by_name("white");
  PhotoConditions conditions;
  conditions.white_balance = {1, 1, 1};
  auto jpeg = synthetic_photo(cmy, *white, optics::InkModelKind::measured, {}, conditions);
  ASSERT_TRUE(jpeg.ok());
  auto rgb = decode_jpeg(*jpeg, "white photo");
  ASSERT_TRUE(rgb.ok());
  const auto r = read_chart_photo(*rgb, "\"white.jpg\"", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("--light red=\"white.jpg\""), std::string::npos) << r.error().message();
}

TEST(Calibrate, APhotoWithoutMarkersNamesTheFile) {
  const test::TempDir dir;
  cv::Mat grey(300, 400, CV_8UC3, cv::Scalar::all(128));
  write_bytes(dir / "wall.jpg", *encode_jpeg(grey, 70));
  const auto r = calibrate({{dir / "wall.jpg", ""}});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(r.error().message().find("wall.jpg"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("no calibration chart markers"), std::string::npos) << r.error().message();
}

TEST(Calibrate, ThreeMarkersSayWhichIsMissing) {
  auto chart = make_chart(print::PaperSize::a4, kDpi);
  cv::Mat cmy = *render_chart(*chart);
  print::erase_markers(cmy, {chart->markers[3]}, kDpi);
  auto rgb = decode_jpeg(chart_photo(cmy, "red-led", 3), "photo");
  ASSERT_TRUE(rgb.ok());
  const auto r = read_chart_photo(*rgb, "\"three.jpg\"", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("found 3 of its 4 markers (missing 13)"), std::string::npos)
      << r.error().message();
  EXPECT_NE(r.error().message().find("three.jpg"), std::string::npos);
}

TEST(Calibrate, RefusesFoldersBrokenFilesAndOtherFormats) {
  const test::TempDir dir;
  std::filesystem::create_directory(dir / "folder.jpg");
  const std::string jpeg = *encode_jpeg(cv::Mat(64, 64, CV_8UC3, cv::Scalar::all(200)), 70);
  write_bytes(dir / "truncated.jpg", jpeg.substr(0, jpeg.size() / 3));
  write_bytes(dir / "garbage.jpg", std::string("\xFF\xD8\xFF\xE0") + std::string(200, 'x'));
  write_bytes(dir / "notes.jpg", "just some text, not a photo\n");
  write_bytes(dir / "empty.jpg", "");
  for (const char* name : {"folder.jpg", "truncated.jpg", "garbage.jpg", "notes.jpg", "empty.jpg", "missing.jpg"}) {
    const auto r = calibrate({{dir / name, ""}});
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_NE(r.error().message().find(name), std::string::npos) << r.error().message();
    EXPECT_TRUE(r.error().kind() == ErrorKind::invalid_input || r.error().kind() == ErrorKind::not_found) << name;
  }
  const auto truncated = calibrate({{dir / "truncated.jpg", ""}});
  EXPECT_NE(truncated.error().message().find("truncated"), std::string::npos) << truncated.error().message();
  const auto text = calibrate({{dir / "notes.jpg", ""}});
  EXPECT_NE(text.error().message().find("neither a JPEG nor a PNG"), std::string::npos) << text.error().message();
  EXPECT_FALSE(calibrate({}).ok());
}

TEST(Calibrate, JpegRoundTripAndBadQuality) {
  cv::Mat rgb(40, 50, CV_8UC3, cv::Scalar(10, 200, 90));
  auto bytes = encode_jpeg(rgb, 90);
  ASSERT_TRUE(bytes.ok());
  auto back = decode_jpeg(*bytes, "x");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->size(), rgb.size());
  EXPECT_NEAR(back->at<cv::Vec3b>(20, 25)[1], 200, 4);
  EXPECT_FALSE(encode_jpeg(rgb, 0).ok());
  EXPECT_FALSE(encode_jpeg(rgb, 101).ok());
  EXPECT_FALSE(encode_jpeg(cv::Mat(), 70).ok());
}

TEST(FitLight, NeedsEverySolidAndFiniteReadings) {
  std::vector<PatchReading> readings = {{"paper", 0, 0, 0, 1.0}, {"C", 1, 0, 0, 0.04}};
  auto r = fit_light(readings, "red");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no reading of the M patch"), std::string::npos) << r.error().message();
  readings.push_back({"M", 0, 1, 0, std::nan("")});
  EXPECT_FALSE(fit_light(readings, "red").ok());
}

}  // namespace
}  // namespace ae::calibration
