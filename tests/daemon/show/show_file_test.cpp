// SPDX-License-Identifier: GPL-2.0-or-later
// The show file: the shipped examples, every key, and hostile input, each refused with file,
// line and key.
#include "daemon/show/show_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "daemon/show/exposure.h"
#include "daemon/show/print_report.h"
#include "tests/support/paths.h"
#include "tests/support/shared_data.h"

namespace ae::show {
namespace {

using namespace std::chrono_literals;

const std::string kStation = R"(
[[station]]
name = "knee"
lights = [ { address = "sim:a" } ]
program = "rgb"
)";
const std::string kProgram = R"(
[program.rgb]
steps = [
  { light = "red", dwell_ms = 4000, fade_ms = 500 },
  { light = "green", dwell_ms = 4000, fade_ms = 500 },
]
)";

/// The error parsing `text` gives (fails the test when it parses).
std::string error_of(const std::string& text) {
  auto show = parse_show(text, "show.toml");
  EXPECT_FALSE(show.ok()) << "parsed:\n" << text;
  if (show.ok()) return {};
  EXPECT_EQ(show.error().kind(), ErrorKind::invalid_input) << show.error().message();
  return show.error().message();
}

/// A program with one step of `step` (an inline table's inside).
std::string with_step(const std::string& step) { return kStation + "[program.rgb]\nsteps = [ { " + step + " } ]\n"; }

TEST(ShowFile, TheMinimalExampleParsesAsWritten) {
  auto show = read_show(test::source_path("configs/shows/minimal.toml"));
  ASSERT_TRUE(show.ok()) << show.error().message();
  EXPECT_EQ(show->api.listen, "127.0.0.1:8470");
  ASSERT_EQ(show->stations.size(), 1U);
  EXPECT_EQ(show->stations[0].name, "knee");
  EXPECT_EQ(show->stations[0].program, "rgb");
  ASSERT_EQ(show->stations[0].lights.size(), 1U);
  EXPECT_EQ(show->stations[0].lights[0].address, "modbus-tcp://127.0.0.1:1502/1?map=wirenboard-mrgb");
  EXPECT_EQ(show->stations[0].lights[0].role, Role::external);
  const Program& p = show->programs.at("rgb");
  ASSERT_EQ(p.steps.size(), 3U);
  EXPECT_EQ(p.steps[1].colour.light, "green");
  EXPECT_EQ(p.steps[1].dwell.count(), 4000);
  EXPECT_EQ(p.steps[1].fade.count(), 500);
  EXPECT_EQ(show->frame_hz, 50);
  EXPECT_EQ(show->stations[0].schedule.hours_per_week(), 168.0);  // no schedule: always open
}

TEST(ShowFile, TheMuseumExampleReadsItsPrintReportAndEveryKey) {
  auto show = read_show(test::source_path("configs/shows/museum.toml"));
  ASSERT_TRUE(show.ok()) << show.error().message();
  ASSERT_EQ(show->stations.size(), 2U);
  const StationConfig& pelvis = show->stations[0];
  EXPECT_EQ(pelvis.reveals.at("red"), "bones");
  EXPECT_EQ(pelvis.reveals.at("green"), "muscles");
  EXPECT_EQ(pelvis.reveals.at("blue"), "vessels");
  ASSERT_TRUE(pelvis.button.has_value());
  EXPECT_EQ(pelvis.button->address, "modbus-tcp://127.0.0.1:1502/3?discrete=0");
  EXPECT_EQ(pelvis.button->reveals.light, "blue");  // the structure "vessels", found in the report
  EXPECT_EQ(pelvis.button->hold, 8000ms);
  EXPECT_EQ(pelvis.lights[1].lux_at_full, 80.0);
  EXPECT_EQ(pelvis.schedule.closed, ClosedMode::dim);
  EXPECT_EQ(pelvis.schedule.week[0].size(), 0U);  // Monday closed
  EXPECT_EQ(pelvis.schedule.week[3].size(), 2U);  // Thursday: two intervals
  EXPECT_EQ(pelvis.schedule.closed_dates.size(), 3U);
  EXPECT_EQ(show->stations[1].lights[0].role, Role::internal);
  EXPECT_EQ(show->stations[1].schedule.hours_per_week(), 84.0);
  const Program& reveal = show->programs.at("reveal");
  EXPECT_EQ(reveal.steps[0].transition, Transition::fade_out_in);
  EXPECT_EQ(reveal.steps[3].transition, Transition::crossfade);
  EXPECT_EQ(reveal.steps[4].colour.light, "rgb");
  EXPECT_EQ(reveal.steps[4].colour.rgb, (std::array{255, 120, 0}));
  EXPECT_EQ(show->override_fade, 400ms);
  EXPECT_EQ(show->max_hold, 600000ms);
  EXPECT_EQ(pelvis.reveal_of(reveal.steps[0].colour), "bones");
  EXPECT_EQ(pelvis.reveal_of(reveal.steps[3].colour), "");
  EXPECT_GT(lux_hours_per_year(*show, 0), 0.0);
}

TEST(ShowFile, UnknownProgramNamesFileLineAndStation) {
  const std::string msg = error_of(R"(
[[station]]
name = "knee"
lights = [ { address = "sim:a" } ]
program = "rbg"
)" + kProgram);
  EXPECT_EQ(msg.rfind("show.toml:5:", 0), 0U) << msg;
  EXPECT_NE(msg.find("station \"knee\": unknown program \"rbg\" (did you mean \"rgb\"?)"), std::string::npos) << msg;
}

TEST(ShowFile, HostileStepNumbersAreRefusedAtTheirKey) {
  const auto check = [](const std::string& step, const std::string& expect) {
    const std::string msg = error_of(with_step(step));
    EXPECT_EQ(msg.rfind("show.toml:7:", 0), 0U) << msg;
    EXPECT_NE(msg.find(expect), std::string::npos) << msg;
  };
  check("light = \"red\", dwell_ms = nan", "program.rgb.steps[1].dwell_ms: expected a whole number");
  check("light = \"red\", dwell_ms = inf", "dwell_ms");
  check("light = \"red\", dwell_ms = -4000", "-4000 is out of range");
  check("light = \"red\", dwell_ms = 0", "0 is out of range");
  check("light = \"red\", dwell_ms = 9223372036854775807", "out of range");
  check("light = \"red\", dwell_ms = 4000.5", "whole number");
  check("light = \"red\"", "missing");
  check("light = \"red\", dwell_ms = 1000, fade_ms = 1001", "fade_ms 1001 is longer than dwell_ms 1000");
  check("light = \"red\", dwell_ms = 1000, fade_ms = -1", "fade_ms");
  check("light = \"red\", dwell_ms = 1000, fade_ms = 400, dark_ms = 300, transition = \"fade_out_in\"",
        "longer than dwell_ms 1000");
  check("light = \"red\", dwell_ms = 1000, dark_ms = 300", "dark_ms needs transition");
  check("light = \"red\", dwell_ms = 1000, transition = \"wipe\"", "unknown transition \"wipe\"");
  check("light = \"rde\", dwell_ms = 1000", "unknown light \"rde\"");
  check("rgb = [256, 0, 0], dwell_ms = 1000", "256 is out of range");
  check("rgb = [0, -1, 0], dwell_ms = 1000", "out of range");
  check("rgb = [0, 1.5, 0], dwell_ms = 1000", "not a whole number");
  check("rgb = [0, nan, 0], dwell_ms = 1000", "nan");
  check("rgb = [0, 0], dwell_ms = 1000", "rgb");
  check("light = \"red\", rgb = [1, 2, 3], dwell_ms = 1000", "not both");
  check("dwell_ms = 1000", "missing light");
  check("light = \"red\", dwel_ms = 1000", "dwell_ms");
  check("light = \"red\", dwell_ms = 1000, fade = 3", "unknown key \"program.rgb.steps[1].fade\"");
  check("light = \"red\", dwell_ms = 1000, fadems = 3", "(did you mean \"fade_ms\"?)");
}

TEST(ShowFile, HostileStationsAndProgramsAreRefused) {
  EXPECT_NE(error_of(kStation + "[program.rgb]\nsteps = []\n").find("program \"rgb\" has no steps"), std::string::npos);
  EXPECT_NE(error_of(kStation + "[program.rgb]\n").find("has no steps"), std::string::npos);
  EXPECT_NE(error_of(kProgram).find("no [[station]]"), std::string::npos);
  EXPECT_NE(error_of(kStation + kStation + kProgram).find("station \"knee\": a second station of that name"),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"\"\nlights = [ { address = \"sim:a\" } ]\nprogram = \"rgb\"\n" + kProgram)
                .find("empty station name"),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"knee\"\nlights = []\nprogram = \"rgb\"\n" + kProgram).find("no lights"),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"knee\"\nprogram = \"rgb\"\n" + kProgram).find("no lights"),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"knee\"\nlights = [ { address = \"\" } ]\nprogram = \"rgb\"\n" + kProgram)
                .find("empty address"),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"knee\"\nlights = [ { address = \"a\", role = \"inside\" } ]\nprogram = "
                     "\"rgb\"\n" +
                     kProgram)
                .find("unknown role \"inside\""),
            std::string::npos);
  EXPECT_NE(error_of("[[station]]\nname = \"knee\"\nlights = [ { address = \"a\", lux_at_full = -5 } ]\nprogram = "
                     "\"rgb\"\n" +
                     kProgram)
                .find("lux_at_full"),
            std::string::npos);
  EXPECT_NE(error_of(kStation + kProgram + "\n[stations]\n").find("unknown key \"stations\""), std::string::npos);
  EXPECT_NE(error_of(kStation + "progam = 1\n" + kProgram).find("(did you mean \"program\"?)"), std::string::npos);
  EXPECT_NE(error_of("frame_hz = 0\n" + kStation + kProgram).find("frame_hz"), std::string::npos);
  EXPECT_NE(error_of("frame_hz = 100000\n" + kStation + kProgram).find("frame_hz"), std::string::npos);
  EXPECT_NE(error_of("hold_ms = 0\n" + kStation + kProgram).find("hold_ms"), std::string::npos);
  EXPECT_NE(error_of("safe_state = \"dark\"\n" + kStation + kProgram).find("unknown light \"dark\""),
            std::string::npos);
  EXPECT_NE(error_of("[api]\nlisten = \"8470\"\n" + kStation + kProgram).find("not HOST:PORT"), std::string::npos);
  EXPECT_NE(error_of("this is not toml\n").rfind("show.toml:1:", 0), std::string::npos);
}

TEST(ShowFile, AStrobeIsRefusedWithTheReason) {
  const std::string msg = error_of(kStation + R"(
[program.rgb]
steps = [
  { light = "red", dwell_ms = 100 },
  { light = "off", dwell_ms = 100 },
]
)");
  EXPECT_NE(msg.find("WCAG 2.3.1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("program \"rgb\" changes light 10 times in 1 s"), std::string::npos) << msg;
}

TEST(ShowFile, SchedulesAreCheckedAtTheirKey) {
  const auto schedule_error = [](const std::string& body) {
    return error_of("[schedule]\n" + body + "\n" + kStation + kProgram);
  };
  EXPECT_NE(schedule_error("monday = \"25:00-26:00\"").find("schedule.monday: \"25:00-26:00\" is not HH:MM-HH:MM"),
            std::string::npos);
  EXPECT_NE(schedule_error("monday = \"18:00-10:00\"").find("is not HH:MM-HH:MM"), std::string::npos);
  EXPECT_NE(schedule_error("monday = \"10:00-12:00 \"").find("is not HH:MM-HH:MM"), std::string::npos);
  EXPECT_NE(schedule_error("monday = [\"10:00-14:00\", \"12:00-18:00\"]").find("overlaps"), std::string::npos);
  EXPECT_NE(schedule_error("mondy = \"10:00-12:00\"").find("(did you mean \"monday\"?)"), std::string::npos);
  EXPECT_NE(schedule_error("closed_dates = [\"2026-02-30\"]").find("\"2026-02-30\" is not a date"), std::string::npos);
  EXPECT_NE(schedule_error("closed_dates = [\"tomorrow\"]").find("is not a date"), std::string::npos);
  EXPECT_NE(schedule_error("closed = \"dimm\"").find("unknown closed mode \"dimm\""), std::string::npos);
  EXPECT_NE(schedule_error("dim_level = 2").find("schedule.dim_level"), std::string::npos);
  EXPECT_NE(schedule_error("dim_level = nan").find("nan"), std::string::npos);
  auto ok = parse_show("[schedule]\nmonday = \"10:00-24:00\"\nclosed_dates = [\"2028-02-29\"]\n" + kStation + kProgram,
                       "show.toml");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->stations[0].schedule.week[0][0].close_s, 86400);
  EXPECT_DOUBLE_EQ(ok->stations[0].schedule.hours_per_week(), 14.0);  // the days not named are closed
  auto dates_only = parse_show("[schedule]\nclosed_dates = [\"2028-02-29\"]\n" + kStation + kProgram, "show.toml");
  ASSERT_TRUE(dates_only.ok()) << dates_only.error().message();
  EXPECT_DOUBLE_EQ(dates_only->stations[0].schedule.hours_per_week(), 7 * 24.0);
}

TEST(ShowFile, ButtonsNeedWhatTheyReveal) {
  const std::string station = "[[station]]\nname = \"knee\"\nlights = [ { address = \"a\" } ]\nprogram = \"rgb\"\n";
  EXPECT_NE(error_of(station + "button = \"modbus-tcp://h:1/1?discrete=0\"\n" + kProgram).find("needs button_reveals"),
            std::string::npos);
  EXPECT_NE(error_of(station + "button_reveals = \"blue\"\n" + kProgram).find("without a button"), std::string::npos);
  EXPECT_NE(error_of(station + "hold_ms = 100\n" + kProgram).find("without a button"), std::string::npos);
  EXPECT_NE(error_of(station + "button = \"b\"\nbutton_reveals = \"bones\"\n" + kProgram).find("no print folder"),
            std::string::npos);
  EXPECT_NE(error_of(station + "button = \"b\"\nbutton_reveals = \"blue\"\nhold_ms = 0\n" + kProgram).find("hold_ms"),
            std::string::npos);
  auto ok = parse_show(station + "button = \"b\"\nbutton_reveals = \"blue\"\n" + kProgram, "show.toml");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->stations[0].button->hold, 10000ms);  // the show's default hold
}

TEST(ShowFile, ReadShowRefusesFoldersFifosAndMissingFiles) {
  test::TempDir dir;
  auto folder = read_show(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(folder.error().message().find(dir.path().string()), std::string::npos) << folder.error().message();
  const auto fifo = dir / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto from_fifo = read_show(fifo);
  ASSERT_FALSE(from_fifo.ok());
  EXPECT_EQ(from_fifo.error().kind(), ErrorKind::invalid_input);
  auto missing = read_show(dir / "none.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
}

TEST(ShowFile, ReadShowNamesABadPrintReport) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "print");
  std::ofstream{dir / "show.toml"} << "[[station]]\nname = \"knee\"\nlights = [ { address = \"a\" } ]\nprogram = "
                                      "\"rgb\"\nprint = \"print\"\n"
                                   << kProgram;
  auto none = read_show(dir / "show.toml");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::not_found);
  EXPECT_NE(none.error().message().find("show.toml:1: station \"knee\": print"), std::string::npos)
      << none.error().message();
  std::ofstream{dir / "print" / "report.json"} << "{\"layers\": [ {\"name\": \"bones\"";
  auto bad = read_show(dir / "show.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("not valid JSON"), std::string::npos) << bad.error().message();
  std::ofstream{dir / "print" / "report.json"} << R"({"layers": [{"name": "bones", "ink": "cyan"}]})";
  auto good = read_show(dir / "show.toml");
  ASSERT_TRUE(good.ok()) << good.error().message();
  EXPECT_EQ(good->stations[0].reveals.at("red"), "bones");
}

TEST(PrintReport, RefusesWhatIsNotAReport) {
  const auto refused = [](const std::string& json) {
    auto r = parse_print_report(json, "report.json");
    EXPECT_FALSE(r.ok()) << json;
    return r.ok() ? std::string{} : r.error().message();
  };
  EXPECT_NE(refused("[]").find("no \"layers\""), std::string::npos);
  EXPECT_NE(refused("{\"layers\": 3}").find("no \"layers\""), std::string::npos);
  EXPECT_NE(refused("{\"layers\": [1]}").find("layers[0]"), std::string::npos);
  EXPECT_NE(refused(R"({"layers": [{"name": "x", "ink": "black"}]})").find("unknown ink \"black\""), std::string::npos);
  EXPECT_NE(refused(R"({"layers": [{"name": "", "ink": "cyan"}]})").find("empty layer name"), std::string::npos);
  EXPECT_NE(refused(R"({"layers": [{"name": "a", "ink": "cyan"}, {"name": "b", "ink": "cyan"}]})").find("second layer"),
            std::string::npos);
  EXPECT_NE(refused("\xff\xfe").find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace ae::show
