// SPDX-License-Identifier: GPL-2.0-or-later
// The light log reader and the steady-step splitter: every bad line named FILE:LINE, steps found
// where the colour held, fades dropped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sys/stat.h>
#include <cmath>
#include <fstream>

#include "pipeline/app/light_log.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

using ::testing::HasSubstr;

std::string line(double t, double r, double g, double b, double w = 0) {
  return fmt::format(R"({{"t": {}, "r": {}, "g": {}, "b": {}, "w": {}}})", t, r, g, b, w) + "\n";
}

std::string parse_error(const std::string& text) {
  auto log = parse_light_log(text, "light.jsonl");
  EXPECT_FALSE(log.ok()) << text;
  if (log.ok()) return {};
  EXPECT_EQ(log.error().kind(), ErrorKind::invalid_input);
  return log.error().message();
}

TEST(LightLog, ReadsTheSimulatorsLinesAndSkipsBlankOnes) {
  const std::string text = R"({"t": 0.000, "r": 0.000000, "g": 0.000000, "b": 0.000000, "w": 0.000000})"
                           "\n\n   \n"
                           R"({"t": 1.250, "r": 1.000000, "g": 0.000000, "b": 0.500000, "w": 0.000000})"
                           "\r\n"
                           R"({"t": 2.5, "r": 0, "g": 1, "b": 0})";  // no w, no final newline
  auto log = parse_light_log(text, "light.jsonl");
  ASSERT_TRUE(log.ok()) << log.error().message();
  ASSERT_EQ(log->lines.size(), 3u);
  EXPECT_EQ(log->lines[1].line, 4);
  EXPECT_DOUBLE_EQ(log->lines[1].t, 1.25);
  EXPECT_EQ(log->lines[1].light, (LightLevels{1, 0, 0.5, 0}));
  EXPECT_EQ(log->lines[2].line, 5);
  EXPECT_EQ(log->lines[2].light.w, 0);
  EXPECT_TRUE(log->device.empty());
}

TEST(LightLog, EveryBadLineIsNamedWithItsNumber) {
  const std::string good = line(0, 0, 0, 0);
  EXPECT_EQ(parse_error(good + "garbage\n"), "light.jsonl:2: not valid JSON");
  EXPECT_EQ(parse_error(good + "\n[1, 2]\n"), "light.jsonl:3: not a JSON object");
  EXPECT_EQ(parse_error(R"({"r": 0, "g": 0, "b": 0})"), "light.jsonl:1: missing \"t\"");
  EXPECT_EQ(parse_error(R"({"t": "0", "r": 0, "g": 0, "b": 0})"), "light.jsonl:1: \"t\" must be a number, not \"0\"");
  EXPECT_EQ(parse_error(R"({"t": null, "r": 0, "g": 0, "b": 0})"), "light.jsonl:1: \"t\" must be a number, not null");
  EXPECT_THAT(parse_error(R"({"t": NaN, "r": 0, "g": 0, "b": 0})"), HasSubstr("light.jsonl:1: not valid JSON"));
  EXPECT_THAT(parse_error(R"({"t": -0.5, "r": 0, "g": 0, "b": 0})"), HasSubstr("light.jsonl:1: \"t\" -0.5 is outside"));
  EXPECT_THAT(parse_error(R"({"t": 1e300, "r": 0, "g": 0, "b": 0})"), HasSubstr("\"t\" 1e+300 is outside"));
  EXPECT_THAT(parse_error(R"({"t": 1e999, "r": 0, "g": 0, "b": 0})"), HasSubstr("light.jsonl:1:"));
  EXPECT_EQ(parse_error(line(2, 0, 0, 0) + line(1, 0, 0, 0)),
            "light.jsonl:2: \"t\" goes backwards: 1 after 2 (line 1)");
  EXPECT_EQ(parse_error(R"({"t": 0, "r": 0, "b": 0})"), "light.jsonl:1: missing \"g\"");
  EXPECT_THAT(parse_error(line(0, 1.5, 0, 0)), HasSubstr("light.jsonl:1: \"r\" 1.5 is outside 0..1"));
  EXPECT_THAT(parse_error(line(0, 0, -0.001, 0)), HasSubstr("\"g\" -0.001 is outside 0..1"));
  EXPECT_THAT(parse_error(line(0, 0, 0, 0, 2)), HasSubstr("\"w\" 2 is outside 0..1"));
  EXPECT_EQ(parse_error(R"({"t": 0, "r": 0, "g": 0, "b": true})"), "light.jsonl:1: \"b\" must be a number, not true");
  EXPECT_THAT(parse_error(R"({"t": 0, "r": 0, "g": 0, "b": 0, "device": 7})"), HasSubstr("\"device\" must be"));
  EXPECT_THAT(parse_error(R"({"t": 0, "r": 0, "g": 0, "b": 0, "device": "a"})"
                          "\n"
                          R"({"t": 1, "r": 0, "g": 0, "b": 0, "map": "b"})"),
              HasSubstr("light.jsonl:2: \"map\" \"b\" differs from \"a\""));
}

TEST(LightLog, AnEmptyLogRecordedNothing) {
  EXPECT_EQ(parse_error(""), "light.jsonl: the light log is empty (no light state recorded)");
  EXPECT_EQ(parse_error("\n \n\n"), "light.jsonl: the light log is empty (no light state recorded)");
}

TEST(LightLog, TheLogMayNameItsLamp) {
  auto log = parse_light_log(R"({"t": 0, "r": 0, "g": 0, "b": 0, "device": "wirenboard-mrgb", "extra": [1]})", "x");
  ASSERT_TRUE(log.ok()) << log.error().message();
  EXPECT_EQ(log->device, "wirenboard-mrgb");
}

TEST(LightLog, AFolderAFifoAndAMissingFileAreRefusedUnopened) {
  ae::test::TempDir dir;
  auto folder = read_light_log(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_THAT(folder.error().message(), HasSubstr("a folder"));
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto f = read_light_log(fifo);  // must not block
  ASSERT_FALSE(f.ok());
  EXPECT_THAT(f.error().message(), HasSubstr("a FIFO"));
  auto missing = read_light_log(dir.path() / "nope.jsonl");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  std::ofstream(dir.path() / "bad.jsonl") << line(0, 0, 0, 0) << "{\"t\": 1, \"r\": 2, \"g\": 0, \"b\": 0}\n";
  auto bad = read_light_log(dir.path() / "bad.jsonl");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr((dir.path() / "bad.jsonl").string() + ":2: \"r\" 2 is outside"));
}

// The next fade's first sample lies within the tolerance: it ends the steady time, and its leak is
// the fade's, not the step's.
TEST(LightLog, TheNextFadesFirstSampleEndsTheStep) {
  const std::string text = line(0, 0, 0, 0) + line(1.0, 1, 0, 0) + line(3.0, 0.995, 0.0095, 0) +
                           line(3.05, 0.5, 0.5, 0) + line(3.1, 0, 1, 0) + line(5.1, 0, 1, 0);
  auto log = parse_light_log(text, "x");
  ASSERT_TRUE(log.ok());
  auto steps = steady_steps(*log, {});
  ASSERT_TRUE(steps.ok());
  ASSERT_EQ(steps->size(), 3u);
  EXPECT_DOUBLE_EQ((*steps)[1].start, 1.0);
  EXPECT_DOUBLE_EQ((*steps)[1].end, 3.0);
  EXPECT_EQ((*steps)[1].peak, (LightLevels{1, 0, 0, 0}));
  EXPECT_EQ((*steps)[1].last_line, 3);
  EXPECT_DOUBLE_EQ((*steps)[2].start, 3.1);
  EXPECT_DOUBLE_EQ((*steps)[2].end, 5.1);
}

// A show as the simulator logs it: off, a 500 ms fade to red sampled every 50 ms, red for 4 s,
// a crossfade to green, green, then the final line at the end of the run.
std::string show_log() {
  std::string text = line(0, 0, 0, 0);
  double t = 1.0;
  for (int i = 1; i <= 10; ++i) text += line(t += 0.05, i / 10.0, 0, 0);  // red reached at 1.5
  text += line(5.5, 0.9, 0.1, 0);                                         // crossfade starts at 5.5
  t = 5.5;
  for (int i = 2; i <= 10; ++i) text += line(t += 0.05, 1 - i / 10.0, i / 10.0, 0);  // green at 5.95
  text += line(10.0, 0, 1, 0);                                                       // end of the run
  return text;
}

TEST(LightLog, StepsAreWhereTheColourHeldAndFadesAreDropped) {
  auto log = parse_light_log(show_log(), "show.jsonl");
  ASSERT_TRUE(log.ok()) << log.error().message();
  auto steps = steady_steps(*log, {});
  ASSERT_TRUE(steps.ok()) << steps.error().message();
  ASSERT_EQ(steps->size(), 3u);
  EXPECT_EQ(light_name((*steps)[0].light), "off");
  EXPECT_DOUBLE_EQ((*steps)[0].start, 0.0);
  EXPECT_NEAR((*steps)[0].end, 1.05, 1e-9);
  EXPECT_EQ(light_name((*steps)[1].light), "red");
  EXPECT_NEAR((*steps)[1].start, 1.5, 1e-9);
  EXPECT_NEAR((*steps)[1].end, 5.5, 1e-9);
  EXPECT_NEAR((*steps)[1].seconds(), 4.0, 1e-9);
  EXPECT_EQ((*steps)[1].peak, (LightLevels{1, 0, 0, 0}));
  EXPECT_EQ(light_name((*steps)[2].light), "green");
  EXPECT_NEAR((*steps)[2].start, 5.95, 1e-9);
  EXPECT_NEAR((*steps)[2].end, 10.0, 1e-9);
  EXPECT_EQ((*steps)[2].last_line, 22);
}

TEST(LightLog, ALeakInsideAStepIsItsPeakButTheFadeTailBeforeItIsNot) {
  // The fade's last sample (0.995 red, 0.004 green) is within the tolerance, so it starts the step,
  // but the colour held is pure red; a later 3 ms glitch of blue is inside the step and counts.
  const std::string text = line(0, 0.995, 0.004, 0) + line(0.04, 1, 0, 0) + line(2.0, 1, 0, 0.002) +
                           line(2.003, 1, 0, 0) + line(4.0, 0, 0, 0);
  auto log = parse_light_log(text, "x");
  ASSERT_TRUE(log.ok());
  auto steps = steady_steps(*log, {});
  ASSERT_TRUE(steps.ok());
  ASSERT_EQ(steps->size(), 1u);  // the last line is a change at the very end: 0 s
  EXPECT_EQ((*steps)[0].light, (LightLevels{1, 0, 0, 0}));
  EXPECT_EQ((*steps)[0].peak.g, 0.0);
  EXPECT_EQ((*steps)[0].peak.b, 0.002);
  EXPECT_DOUBLE_EQ((*steps)[0].start, 0.04);  // steady from when pure red is reached
  EXPECT_DOUBLE_EQ((*steps)[0].end, 4.0);
  EXPECT_EQ((*steps)[0].first_line, 1);
}

TEST(LightLog, TheOptionsDecideWhatIsAStep) {
  auto log = parse_light_log(show_log(), "show.jsonl");
  ASSERT_TRUE(log.ok());
  auto long_only = steady_steps(*log, {0.01, 4.5});
  ASSERT_TRUE(long_only.ok());
  EXPECT_EQ(long_only->size(), 0u);
  auto loose = steady_steps(*log, {0.35, 0.5});  // the fades' first samples join the steps
  ASSERT_TRUE(loose.ok());
  ASSERT_EQ(loose->size(), 3u);
  EXPECT_EQ((*loose)[1].first_line, 9);       // the fade from 0.8 on joins the run ...
  EXPECT_NEAR((*loose)[1].start, 1.5, 1e-9);  // ... but the steady time starts at red
  EXPECT_NEAR((*loose)[1].end, 5.5, 1e-9);    // and ends where the crossfade starts
  for (const StepOptions bad :
       {StepOptions{-0.1, 0.5}, StepOptions{1.0, 0.5}, StepOptions{NAN, 0.5}, StepOptions{0.01, 0},
        StepOptions{0.01, -1}, StepOptions{0.01, INFINITY}, StepOptions{0.01, NAN}}) {
    auto steps = steady_steps(*log, bad);
    ASSERT_FALSE(steps.ok()) << bad.tolerance << " " << bad.min_seconds;
    EXPECT_EQ(steps.error().kind(), ErrorKind::invalid_input);
  }
}

TEST(LightLog, ColoursHaveNames) {
  EXPECT_EQ(light_name({0, 0, 0, 0}), "off");
  EXPECT_EQ(light_name({1, 0, 0, 0}), "red");
  EXPECT_EQ(light_name({0, 0.2, 0, 0}), "green");
  EXPECT_EQ(light_name({0, 0, 1, 0}), "blue");
  EXPECT_EQ(light_name({1, 0.5, 0, 0}), "red");  // a leak still says which light it meant
  EXPECT_EQ(light_name({1, 0.51, 0, 0}), "rgb");
  EXPECT_EQ(light_name({1, 1, 0, 0}), "rgb");
  EXPECT_EQ(light_name({1, 0.9, 0.85, 0}), "white");
  EXPECT_EQ(light_name({0, 0, 0, 0.3}), "white");
  EXPECT_EQ(light_name({0, 0, 1, 0.6}), "rgb");
  EXPECT_EQ(describe({1, 0, 0.5, 0}), "r 1.000 g 0.000 b 0.500 w 0.000");
}

}  // namespace
}  // namespace ae::app
