// SPDX-License-Identifier: GPL-2.0-or-later
// The chart, calibrate and photocheck commands as a user runs them, and print2d --markers end
// to end: the markers are on the sheet and in report.json, verify judges the page without them,
// and a simulated photo of the sheet passes photocheck.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "optics/light.h"
#include "pipeline/app/progress.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/synthetic_photo.h"
#include "pipeline/cli/calibration_commands.h"
#include "pipeline/cli/commands.h"
#include "pipeline/print/read_cmyk_pdf.h"
#include "pipeline/print/read_png.h"
#include "pipeline/render/composite.h"
#include "tests/support/icosphere.h"
#include "tests/support/mesh_obj.h"
#include "tests/support/shared_data.h"

namespace ae::cli {
namespace {

// `edutainer verify DIR --model measured`, every other flag at its default.
VerifyFlags measured_flags(const std::filesystem::path& dir) {
  VerifyFlags flags;
  flags.dir = dir.string();
  flags.model = "measured";
  return flags;
}

namespace fs = std::filesystem;
using test::write_obj;
using ::testing::HasSubstr;

TEST(ChartCommand, WritesAPdfWithoutBlackAPngAndTheLayout) {
  const test::TempDir dir;
  std::ostringstream out, err;
  ChartFlags flags;
  flags.out = (dir / "chart").string();
  flags.dpi = 72;
  ASSERT_EQ(run_chart_command(flags, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), HasSubstr("markers 10 to 13"));
  auto cmyk = print::read_cmyk_pdf_image(dir / "chart" / "chart.pdf");
  ASSERT_TRUE(cmyk.ok()) << cmyk.error().message();
  std::vector<cv::Mat> planes;
  cv::split(*cmyk, planes);
  EXPECT_EQ(cv::countNonZero(planes[3]), 0);  // K = 0 everywhere
  EXPECT_GT(cv::countNonZero(planes[0]), 0);
  EXPECT_TRUE(print::read_png(dir / "chart" / "chart.png", print::PngPixels::rgb).ok());
  std::ifstream json_file(dir / "chart" / "chart.json");
  const nlohmann::json json = nlohmann::json::parse(json_file);
  EXPECT_EQ(json["patches"].size(), 55U);

  flags.page = "B5";
  EXPECT_EQ(run_chart_command(flags, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("--page \"B5\""));
  flags.page = "letter";
  flags.dpi = 20;
  EXPECT_EQ(run_chart_command(flags, out, err), 2);
}

TEST(CalibrateCommand, RefusesBadFlagsAndOutputs) {
  const test::TempDir dir;
  std::ostringstream out, err;
  CalibrateFlags flags;
  flags.out = (dir / "inks.toml").string();
  EXPECT_EQ(run_calibrate_command(flags, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("at least one photo"));
  for (const char* bad : {"red", "=a.jpg", "red="}) {
    flags.lights = {bad};
    EXPECT_EQ(run_calibrate_command(flags, out, err), 2) << bad;
    EXPECT_THAT(err.str(), HasSubstr("expected NAME=PHOTO"));
  }
  flags.lights = {};
  flags.photos = {(dir / "missing.jpg").string()};
  err.str("");
  EXPECT_EQ(run_calibrate_command(flags, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("missing.jpg"));
  EXPECT_FALSE(fs::exists(dir / "inks.toml"));
}

TEST(Print2dMarkers, SheetCarriesMarkersVerifyIgnoresThemAndPhotocheckPasses) {
  const test::TempDir dir;
  write_obj(dir / "ball.obj", test::icosphere(3, 40));
  write_obj(dir / "skin.obj", test::icosphere(3, 20, {45, 0, 0}));
  app::NullProgress progress;
  std::ostringstream out, err;
  Print2dFlags p;
  p.layers = {"ball:cyan:" + (dir / "ball.obj").string(), "skin:magenta:" + (dir / "skin.obj").string()};
  p.dpi = 100;
  p.margin_mm = 20;
  p.backend = "cpu";
  p.quiet = true;
  p.out = (dir / "plain").string();
  ASSERT_EQ(run_print2d_command(p, progress, out, err), 0) << err.str();
  p.markers = true;
  p.out = (dir / "marked").string();
  ASSERT_EQ(run_print2d_command(p, progress, out, err), 0) << err.str();

  std::ifstream report_file(dir / "marked" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  ASSERT_TRUE(report.contains("markers"));
  EXPECT_EQ(report["markers"].size(), 4U);
  EXPECT_DOUBLE_EQ(report["markers"][0]["size_mm"].get<double>(), 15.0);
  // The same verdict as without markers, in print2d's report and in verify.
  std::ifstream plain_file(dir / "plain" / "report.json");
  const nlohmann::json plain = nlohmann::json::parse(plain_file);
  EXPECT_EQ(report["verification"]["measured"], plain["verification"]["measured"]);
  std::ostringstream v_plain, v_marked, v_err;
  const int plain_code = run_verify_command(measured_flags(dir / "plain"), v_plain, v_err);
  const int marked_code = run_verify_command(measured_flags(dir / "marked"), v_marked, v_err);
  EXPECT_EQ(plain_code, marked_code) << v_err.str();
  // SSIM (reported, not judged) is computed on a downscaled crop, which the erased markers may shift
  // by a pixel: compare the judged figures only.
  const auto judged = [](const std::string& text) {
    return std::regex_replace(text.substr(0, text.find('/')), std::regex("SSIM [0-9.]+"), "SSIM");
  };
  EXPECT_EQ(judged(v_plain.str()), judged(v_marked.str()));

  // A simulated phone photo of the marked sheet under the red LED: the ball shows.
  auto rgb = print::read_png(dir / "marked" / "print.png", print::PngPixels::rgb);
  ASSERT_TRUE(rgb.ok());
  auto cmy = render::rgb8_to_cmy(*rgb);
  ASSERT_TRUE(cmy.ok());
  calibration::PhotoConditions conditions;
  conditions.seed = 31;
  auto jpeg = calibration::synthetic_photo(*cmy, *optics::light_by_name("red-led"), optics::InkModelKind::measured,
                                           {1.6}, conditions);
  ASSERT_TRUE(jpeg.ok());
  std::ofstream(dir / "photo.jpg", std::ios::binary) << *jpeg;
  PhotocheckFlags check;
  check.print_dir = (dir / "marked").string();
  check.photo = (dir / "photo.jpg").string();
  check.light = "red";
  std::ostringstream c_out, c_err;
  EXPECT_EQ(run_photocheck_command(check, c_out, c_err), 0) << c_out.str() << c_err.str();
  EXPECT_THAT(c_out.str(), HasSubstr("ball"));
  check.print_dir = (dir / "plain").string();  // printed without markers
  EXPECT_EQ(run_photocheck_command(check, c_out, c_err), 2);
  EXPECT_THAT(c_err.str(), HasSubstr("--markers"));
  check.print_dir = (dir / "marked").string();
  check.photo = dir.path().string();  // a folder
  EXPECT_EQ(run_photocheck_command(check, c_out, c_err), 2);

  // A report whose markers are not markers is an input error of verify, not a crash.
  for (const nlohmann::json& bad : {nlohmann::json("x"), nlohmann::json::array({{{"id", 99}}})}) {
    nlohmann::json broken = report;
    broken["markers"] = bad;
    std::ofstream(dir / "marked" / "report.json") << broken.dump();
    std::ostringstream b_out, b_err;
    EXPECT_EQ(run_verify_command(measured_flags(dir / "marked"), b_out, b_err), 2);
    EXPECT_THAT(b_err.str(), HasSubstr("markers"));
  }
  nlohmann::json no_dpi = report;
  no_dpi["page"]["dpi"] = "many";
  std::ofstream(dir / "marked" / "report.json") << no_dpi.dump();
  std::ostringstream d_out, d_err;
  EXPECT_EQ(run_verify_command(measured_flags(dir / "marked"), d_out, d_err), 2);
  EXPECT_THAT(d_err.str(), HasSubstr("no page dpi"));

  p.margin_mm = 8;  // no room for markers: refused before any work
  p.out = (dir / "narrow").string();
  EXPECT_EQ(run_print2d_command(p, progress, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("no room for them"));
}

}  // namespace
}  // namespace ae::cli
