// SPDX-License-Identifier: GPL-2.0-or-later
// verify --light-log in process, on a small hand-made print folder (a cyan disc, a magenta square
// and a yellow triangle apart, printed directly): each steady step is rendered and judged, a leak
// in the other channels is named, the schedule is checked, hostile logs are input errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sys/stat.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/app/verify_light_log.h"
#include "tests/support/paths.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The print folder verify reads: report.json (layers), print.png and one mask per layer.
void write_print_folder(const fs::path& dir) {
  const cv::Size size(160, 120);
  cv::Mat disc(size, CV_8UC1, cv::Scalar(0)), square = disc.clone(), triangle = disc.clone();
  cv::circle(disc, {35, 40}, 22, cv::Scalar(255), cv::FILLED);
  cv::rectangle(square, cv::Rect(75, 20, 40, 40), cv::Scalar(255), cv::FILLED);
  const std::vector<cv::Point> corners = {{40, 110}, {100, 110}, {70, 70}};
  cv::fillConvexPoly(triangle, corners, cv::Scalar(255));
  // print.png holds R, G, B = 1 − C, M, Y; imwrite takes B, G, R.
  cv::Mat bgr(size, CV_8UC3, cv::Scalar(255, 255, 255));
  bgr.setTo(cv::Scalar(255, 255, 0), disc);      // cyan: no red
  bgr.setTo(cv::Scalar(255, 0, 255), square);    // magenta: no green
  bgr.setTo(cv::Scalar(0, 255, 255), triangle);  // yellow: no blue
  ASSERT_TRUE(cv::imwrite((dir / "print.png").string(), bgr));
  ASSERT_TRUE(cv::imwrite((dir / "mask-bones.png").string(), disc));
  ASSERT_TRUE(cv::imwrite((dir / "mask-skin.png").string(), square));
  ASSERT_TRUE(cv::imwrite((dir / "mask-vessels.png").string(), triangle));
  const nlohmann::json report = {{"layers",
                                  {{{"name", "bones"}, {"ink", "cyan"}},
                                   {{"name", "skin"}, {"ink", "magenta"}},
                                   {{"name", "vessels"}, {"ink", "yellow"}}}}};
  std::ofstream(dir / "report.json") << report.dump(2);
}

std::string line(double t, double r, double g, double b, double w = 0) {
  return fmt::format(R"({{"t": {}, "r": {}, "g": {}, "b": {}, "w": {}}})", t, r, g, b, w) + "\n";
}

// Red, green, blue for 4 s each with 500 ms crossfades between, as a daemon's show does.
std::string rgb_show(double red_leak_g = 0) {
  std::string text = line(0, 1, red_leak_g, 0);
  for (int i = 1; i < 10; ++i) text += line(4 + i * 0.05, 1 - i / 10.0, i / 10.0, 0);
  text += line(4.5, 0, 1, 0);
  for (int i = 1; i < 10; ++i) text += line(8.5 + i * 0.05, 0, 1 - i / 10.0, i / 10.0);
  text += line(9.0, 0, 0, 1) + line(13.0, 0, 0, 1);
  return text;
}

class VerifyLightLog : public ::testing::Test {
 protected:
  void SetUp() override {
    write_print_folder(dir.path());
    overrides.devices_dir = ae::test::source_path("configs/devices");
    overrides.spectra_dir = ae::test::shared_data("spectra");
  }
  Result<LightLogOutcome> run(const std::string& log_text, optics::InkModelKind model = optics::InkModelKind::ideal) {
    std::ofstream(log_file) << log_text;
    overrides.model = model;
    check.log = log_file;
    return verify_light_log(dir.path(), overrides, check);
  }
  ae::test::TempDir dir;
  fs::path log_file = dir.path() / "light.jsonl";
  VerifyOverrides overrides;
  LightLogCheck check;
};

TEST_F(VerifyLightLog, EachSteadyStepRevealsItsStructureUnderTheIdealModel) {
  auto outcome = run(rgb_show());
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  EXPECT_TRUE(outcome->pass) << ::testing::PrintToString(outcome->failures);
  ASSERT_EQ(outcome->steps.size(), 3u);
  const char* lights[] = {"red", "green", "blue"};
  const char* reveals[] = {"bones", "skin", "vessels"};
  for (std::size_t i = 0; i < 3; ++i) {
    const StepVerdict& v = outcome->steps[i];
    SCOPED_TRACE(format_step(v, i));
    EXPECT_EQ(v.light, lights[i]);
    EXPECT_EQ(v.reveals, std::vector<std::string>{reveals[i]});
    EXPECT_TRUE(v.judged);
    EXPECT_GE(v.iou, 0.99);
    EXPECT_EQ(v.leaks.size(), 2u);
    for (const auto& [layer, leak] : v.leaks) EXPECT_LT(leak, 0.01) << layer;
  }
  EXPECT_NEAR(outcome->steps[1].step.start, 4.5, 1e-9);
  EXPECT_NEAR(outcome->steps[1].step.seconds(), 4.05, 1e-9);  // until the next fade's first sample
  EXPECT_THAT(format_step(outcome->steps[0], 0),
              ::testing::MatchesRegex("step 1  0.000-4.050 s \\(4.050 s\\)  red    reveals bones  IoU 1.000  leaks "
                                      "skin 0.000 vessels 0.000  ok"));
}

TEST_F(VerifyLightLog, UnderTheMeasuredLedsTheDirectPrintFailsGreenAndBlueAndSaysWhy) {
  // Printed directly (not compensated), cyan's ghost shows under the green LED (0.53) and magenta
  // is as dark as yellow under the blue one (optics/README.md's "apart" row): the red step passes.
  auto outcome = run(rgb_show(), optics::InkModelKind::measured);
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  EXPECT_FALSE(outcome->pass);
  ASSERT_EQ(outcome->steps.size(), 3u);
  EXPECT_TRUE(outcome->steps[0].failures.empty()) << ::testing::PrintToString(outcome->steps[0].failures);
  EXPECT_EQ(outcome->steps[0].light_used, "red-led");
  EXPECT_GT(outcome->steps[1].leaks.at("bones"), 0.4);
  EXPECT_LT(outcome->steps[2].iou, 0.9);
  EXPECT_GT(outcome->steps[2].leaks.at("skin"), 0.5);
  ASSERT_FALSE(outcome->failures.empty());
  EXPECT_THAT(outcome->failures[0], HasSubstr("step 2 (4.500-8.550 s, green): bones leaks under green-led"));
  EXPECT_THAT(::testing::PrintToString(outcome->failures),
              HasSubstr("step 3 (9.000-13.000 s, blue): vessels not revealed under blue-led"));
}

TEST_F(VerifyLightLog, ALeakInTheOtherChannelsFailsTheStepAndIsRendered) {
  auto pure = run(rgb_show(), optics::InkModelKind::measured);
  ASSERT_TRUE(pure.ok()) << pure.error().message();
  auto leaky = run(rgb_show(0.3), optics::InkModelKind::measured);  // green at 0.3 during red
  ASSERT_TRUE(leaky.ok()) << leaky.error().message();
  const StepVerdict& red = leaky->steps.at(0);
  EXPECT_EQ(red.light, "red");
  EXPECT_THAT(red.light_used, HasSubstr("led at r 1.000 g 0.300"));
  ASSERT_FALSE(red.failures.empty());
  EXPECT_THAT(red.failures[0], HasSubstr("not exactly 0 during a steady red step (green 0.300000)"));
  // The green light in the mix shows the magenta square, which pure red hides.
  EXPECT_GT(red.leaks.at("skin"), pure->steps[0].leaks.at("skin") + 0.1);
  EXPECT_FALSE(leaky->pass);
  EXPECT_THAT(leaky->failures[0], HasSubstr("step 1 (0.000-4.050 s, red): the other channels are not exactly 0"));
}

TEST_F(VerifyLightLog, EvenATinyLeakBreaksTheDaemonsPromise) {
  auto outcome = run(rgb_show(0.000001));
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  EXPECT_FALSE(outcome->pass);
  EXPECT_THAT(outcome->steps[0].failures.at(0), HasSubstr("green 0.000001"));
  EXPECT_TRUE(outcome->steps[1].failures.empty());
}

TEST_F(VerifyLightLog, ALampFromTheCatalogueOrTheLogRendersTheSteps) {
  check.lamp = "wirenboard-mrgb";
  auto outcome = run(rgb_show(), optics::InkModelKind::measured);
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  EXPECT_EQ(outcome->steps[0].light_used, "wirenboard-mrgb-red");
  EXPECT_THAT(outcome->judged_under, HasSubstr("lamp wirenboard-mrgb (from --lamp)"));
  check.lamp.reset();
  std::string named;
  for (const std::string& l : {line(0, 1, 0, 0), line(5, 1, 0, 0)})
    named += l.substr(0, l.size() - 2) + R"(, "device": "wirenboard-mrgb"})" + "\n";
  auto from_log = run(named, optics::InkModelKind::measured);
  ASSERT_TRUE(from_log.ok()) << from_log.error().message();
  EXPECT_THAT(from_log->judged_under, HasSubstr("lamp wirenboard-mrgb (named by the log)"));
  EXPECT_DOUBLE_EQ(from_log->steps.at(0).iou, outcome->steps[0].iou);
  check.lamp = "no-such-lamp";
  auto unknown = run(rgb_show(), optics::InkModelKind::measured);
  ASSERT_FALSE(unknown.ok());
  EXPECT_THAT(unknown.error().message(), HasSubstr("failed to use the lamp \"no-such-lamp\""));
  EXPECT_THAT(unknown.error().message(), HasSubstr("wirenboard-mrgb"));
}

TEST_F(VerifyLightLog, WhiteOffAndMixesAreReportedNotJudged) {
  auto outcome =
      run(line(0, 0, 0, 0) + line(1, 1, 1, 1) + line(2, 1, 0, 1) + line(3, 0, 0, 0, 0.5) + line(4, 0, 0, 0, 0.5));
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  ASSERT_EQ(outcome->steps.size(), 4u);
  EXPECT_TRUE(outcome->pass);
  for (const StepVerdict& v : outcome->steps) {
    EXPECT_FALSE(v.judged);
    EXPECT_TRUE(v.reveals.empty());
  }
  EXPECT_THAT(outcome->steps[0].note, HasSubstr("off"));
  EXPECT_THAT(outcome->steps[1].note, HasSubstr("white"));
  EXPECT_THAT(outcome->steps[2].note, HasSubstr("a mix"));
  EXPECT_THAT(format_step(outcome->steps[3], 3), HasSubstr("white"));
}

TEST_F(VerifyLightLog, ALogWithoutASteadyStepFails) {
  std::string fading;
  for (int i = 0; i <= 20; ++i) fading += line(i * 0.05, i / 20.0, 0, 0);
  auto outcome = run(fading);
  ASSERT_TRUE(outcome.ok()) << outcome.error().message();
  EXPECT_FALSE(outcome->pass);
  EXPECT_THAT(outcome->failures.at(0), HasSubstr("holds no steady step of at least 0.5 s"));
}

TEST_F(VerifyLightLog, TheScheduleIsCheckedWithin20Ms) {
  check.schedule = {{4.05, 4.05, 4.0}};
  auto ok = run(rgb_show());
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_TRUE(ok->pass) << ::testing::PrintToString(ok->failures);
  check.schedule = {{std::nullopt, 4.025, 4.0}};
  auto late = run(rgb_show());
  ASSERT_TRUE(late.ok());
  EXPECT_FALSE(late->pass);
  EXPECT_THAT(late->failures.at(0),
              HasSubstr("step 2 (4.500-8.550 s, green): it lasted 4.050 s, the schedule says 4.025 s"));
  check.schedule = {{4.0, 4.0}};
  auto short_list = run(rgb_show());
  ASSERT_TRUE(short_list.ok());
  EXPECT_FALSE(short_list->pass);
  EXPECT_THAT(short_list->failures.at(0), HasSubstr("the schedule has 2 step(s) but the log 3"));
}

TEST(LightLogSchedule, ParsesMillisecondsAndStars) {
  auto s = parse_schedule("4000, 500,*");
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->size(), 3u);
  EXPECT_DOUBLE_EQ(*(*s)[0], 4.0);
  EXPECT_DOUBLE_EQ(*(*s)[1], 0.5);
  EXPECT_FALSE((*s)[2].has_value());
  for (const char* bad : {"", ",", "4000,", "abc", "4000x", "-5", "0", "nan", "inf", "1e300"}) {
    auto b = parse_schedule(bad);
    ASSERT_FALSE(b.ok()) << bad;
    EXPECT_THAT(b.error().message(), HasSubstr("--schedule-check entry")) << bad;
  }
}

TEST_F(VerifyLightLog, HostileLogsAreInputErrorsNamingTheLine) {
  struct Bad {
    std::string text, says;
  };
  const std::vector<Bad> bad = {
      {"", "the light log is empty"},
      {"\x89PNG\r\n\x1a\n\0\0garbage", ":1: not valid JSON"},
      {line(0, 0, 0, 0) + "{\"t\": NaN, \"r\": 0, \"g\": 0, \"b\": 0}\n", ":2: not valid JSON"},
      {line(0, 0, 0, 0) + line(1e12, 1, 0, 0), ":2: \"t\" 1000000000000 is outside"},
      {line(5, 0, 0, 0) + line(4, 1, 0, 0), ":2: \"t\" goes backwards"},
      {line(0, 0, 0, 255), ":1: \"b\" 255 is outside 0..1"},
  };
  for (const Bad& b : bad) {
    auto outcome = run(b.text);
    ASSERT_FALSE(outcome.ok()) << b.says;
    EXPECT_EQ(outcome.error().kind(), ErrorKind::invalid_input) << b.says;
    EXPECT_THAT(outcome.error().message(), HasSubstr(b.says));
  }
  check.log = dir.path();  // a folder
  auto folder = verify_light_log(dir.path(), overrides, check);
  ASSERT_FALSE(folder.ok());
  EXPECT_THAT(folder.error().message(), HasSubstr("a folder"));
  const fs::path fifo = dir.path() / "fifo.jsonl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  check.log = fifo;
  auto f = verify_light_log(dir.path(), overrides, check);
  ASSERT_FALSE(f.ok());
  EXPECT_THAT(f.error().message(), HasSubstr("a FIFO"));
  check.log = log_file;
  check.steps.min_seconds = -1;
  auto bad_options = run(rgb_show());
  ASSERT_FALSE(bad_options.ok());
  EXPECT_EQ(bad_options.error().kind(), ErrorKind::invalid_input);
}

TEST_F(VerifyLightLog, NotAPrintFolderIsAnInputError) {
  ae::test::TempDir empty;
  std::ofstream(log_file) << rgb_show();
  check.log = log_file;
  auto outcome = verify_light_log(empty.path(), overrides, check);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.error().message(), HasSubstr("not a print folder"));
}

}  // namespace
}  // namespace ae::app
