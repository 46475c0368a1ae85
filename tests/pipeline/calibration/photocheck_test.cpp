// SPDX-License-Identifier: GPL-2.0-or-later
// photocheck without a camera: a print folder like print2d --markers writes (a cyan disc and a
// magenta square, markers in the margins), photographed by the simulator under a light.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "optics/light.h"
#include "pipeline/calibration/chart.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/photocheck.h"
#include "pipeline/calibration/synthetic_photo.h"
#include "pipeline/print/markers.h"
#include "pipeline/print/write_png.h"
#include "tests/support/shared_data.h"

namespace ae::calibration {
namespace {

namespace fs = std::filesystem;

struct PrintFolder {
  cv::Mat sheet;  // with its markers
};

// A4 at 100 dpi, 20 mm margins (15 mm markers): mask-disc.png (cyan), mask-square.png (magenta).
PrintFolder write_print_folder(const fs::path& dir, bool with_markers = true) {
  print::PageSpec spec;
  spec.dpi = 100;
  spec.margin_mm = 20;
  const print::PageLayout layout = *print::layout_page(spec);
  cv::Mat disc(layout.height_px, layout.width_px, CV_8UC1, cv::Scalar(0)), square = disc.clone();
  const cv::Rect area = layout.image_area_px;
  cv::circle(disc, cv::Point(area.x + area.width / 3, area.y + area.height / 3), area.width / 5, cv::Scalar(255),
             cv::FILLED);
  cv::rectangle(square, cv::Rect(area.x + area.width / 2, area.y + area.height / 2, area.width / 3, area.height / 4),
                cv::Scalar(255), cv::FILLED);
  cv::Mat cmy(disc.size(), CV_32FC3, cv::Scalar::all(0));
  cmy.setTo(cv::Scalar(1, 0, 0), disc);
  cmy.setTo(cv::Scalar(0, 1, 0), square);
  EXPECT_TRUE(print::write_png_gray(dir / "mask-disc.png", disc).ok());
  EXPECT_TRUE(print::write_png_gray(dir / "mask-square.png", square).ok());
  nlohmann::json report = {{"page",
                            {{"width_px", layout.width_px},
                             {"height_px", layout.height_px},
                             {"dpi", spec.dpi},
                             {"image_area_px", {area.x, area.y, area.width, area.height}}}},
                           {"layers",
                            {{{"name", "disc"}, {"ink", "cyan"}, {"mask", "mask-disc.png"}},
                             {{"name", "square"}, {"ink", "magenta"}, {"mask", "mask-square.png"}}}}};
  if (with_markers) {
    const auto markers = *print::margin_markers(spec);
    EXPECT_TRUE(print::draw_markers(cmy, markers, spec.dpi).ok());
    report["markers"] = print::markers_to_json(markers);
  }
  std::ofstream(dir / "report.json") << report.dump(2);
  return {cmy};
}

cv::Mat photo_of(const cv::Mat& sheet, const std::string& light, std::uint64_t seed) {
  PhotoConditions conditions;
  conditions.seed = seed;
  auto jpeg = synthetic_photo(sheet, *optics::light_by_name(light), optics::InkModelKind::measured, {1.6}, conditions);
  EXPECT_TRUE(jpeg.ok());
  return *decode_jpeg(*jpeg, "photo");
}

TEST(Photocheck, AGoodPrintUnderRedShowsItsDiscWithIouOver09) {
  const test::TempDir dir;
  const PrintFolder folder = write_print_folder(dir.path());
  auto check = photocheck(dir.path(), photo_of(folder.sheet, "red-led", 21), "photo", "red", {});
  ASSERT_TRUE(check.ok()) << check.error().message();
  ASSERT_EQ(check->layers.size(), 1U);
  EXPECT_EQ(check->layers[0].layer, "disc");
  EXPECT_GE(check->layers[0].iou, 0.9);
  EXPECT_NEAR(check->background, 1.0, 0.05);
  EXPECT_LT(check->layers[0].ink_level, 0.15);
  ASSERT_EQ(check->leak_by_layer.count("square"), 1U);
  EXPECT_LT(check->leak_by_layer.at("square"), 0.1);  // magenta under the red LED: 1 − 0.948
  EXPECT_TRUE(check->pass) << (check->failures.empty() ? "" : check->failures.front());
}

TEST(Photocheck, TheCyanGhostUnderGreenIsReported) {
  const test::TempDir dir;
  const PrintFolder folder = write_print_folder(dir.path());
  auto check = photocheck(dir.path(), photo_of(folder.sheet, "green-led", 22), "photo", "green-led", {});
  ASSERT_TRUE(check.ok()) << check.error().message();
  ASSERT_EQ(check->layers.size(), 1U);
  EXPECT_EQ(check->layers[0].layer, "square");
  // Cyan reads L 0.465 under the green LED: darker than midway to magenta's 0.057, so the disc
  // counts as part of the square's reveal (optics/README.md: IoU 0.49 in the simulator too).
  EXPECT_LT(check->layers[0].iou, 0.9);
  EXPECT_NEAR(check->leak_by_layer.at("disc"), 1 - 0.465, 0.06);
  EXPECT_FALSE(check->pass);
  ASSERT_EQ(check->failures.size(), 2U);
  EXPECT_NE(check->failures[0].find("square not revealed under green light"), std::string::npos) << check->failures[0];
  EXPECT_NE(check->failures[1].find("disc leaks under green light"), std::string::npos) << check->failures[1];
}

TEST(Photocheck, RefusesFoldersThatAreNoMarkedPrint) {
  const test::TempDir dir;
  const PrintFolder folder = write_print_folder(dir.path());
  const cv::Mat photo = photo_of(folder.sheet, "red-led", 23);
  fs::remove(dir / "mask-disc.png");
  auto r = photocheck(dir.path(), photo, "photo", "red", {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::not_found);
  EXPECT_NE(r.error().message().find("mask-disc.png"), std::string::npos) << r.error().message();

  const test::TempDir unmarked;
  write_print_folder(unmarked.path(), false);
  r = photocheck(unmarked.path(), photo, "photo", "red", {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("--markers"), std::string::npos) << r.error().message();

  const test::TempDir empty;
  r = photocheck(empty.path(), photo, "photo", "red", {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("report.json"), std::string::npos) << r.error().message();
  std::ofstream(empty / "report.json") << "{ not json";
  EXPECT_EQ(photocheck(empty.path(), photo, "photo", "red", {}).error().kind(), ErrorKind::invalid_input);
}

TEST(Photocheck, RefusesAChartPhotoAnUnknownLightAndALightWithoutLayers) {
  const test::TempDir dir;
  const PrintFolder folder = write_print_folder(dir.path());
  auto chart = make_chart(print::PaperSize::a4, 100);
  const cv::Mat chart_photo = photo_of(*render_chart(*chart), "red-led", 24);
  auto r = photocheck(dir.path(), chart_photo, "\"chart.jpg\"", "red", {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("chart.jpg"), std::string::npos);
  EXPECT_NE(r.error().message().find("missing 0, 1, 2, 3"), std::string::npos) << r.error().message();
  const cv::Mat photo = photo_of(folder.sheet, "red-led", 25);
  EXPECT_NE(photocheck(dir.path(), photo, "photo", "ultraviolet", {}).error().message().find("unknown light"),
            std::string::npos);
  EXPECT_NE(photocheck(dir.path(), photo, "photo", "white", {}).error().message().find("unknown light"),
            std::string::npos);
  r = photocheck(dir.path(), photo, "photo", "blue", {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no layer"), std::string::npos) << r.error().message();
}

}  // namespace
}  // namespace ae::calibration
