// SPDX-License-Identifier: GPL-2.0-or-later
// The show engine on fake times: frames, fades, purity, the arbiter, holds, schedules, device
// fades and reloads.
#include "daemon/show/engine.h"

#include <gtest/gtest.h>

#include <set>

#include "daemon/show/fade_curve.h"
#include "tests/support/paths.h"

namespace ae::show {
namespace {

using namespace std::chrono_literals;

ShowConfig parse(const std::string& text) {
  auto show = parse_show(text, "show.toml");
  EXPECT_TRUE(show.ok()) << (show.ok() ? "" : show.error().message());
  return show.ok() ? *show : ShowConfig{};
}

const char* kMinimal = R"(
[[station]]
name = "knee"
lights = [ { address = "sim:a" }, { address = "sim:b" } ]
program = "rgb"

[program.rgb]
steps = [
  { light = "red", dwell_ms = 4000, fade_ms = 500 },
  { light = "green", dwell_ms = 4000, fade_ms = 500 },
  { light = "blue", dwell_ms = 4000, fade_ms = 500 },
]
)";

Now at(ClockTime t) { return Now{t, LocalTime{}}; }

constexpr fw::Rgbw16 kRed{65535, 0, 0, 0};
constexpr fw::Rgbw16 kGreen{0, 65535, 0, 0};
constexpr fw::Rgbw16 kBlue{0, 0, 65535, 0};

TEST(ShowEngine, StartsAtTheFirstStepUnfadedAndCycles) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  auto f = e.frame(at(0ns));
  ASSERT_EQ(f.size(), 1U);
  ASSERT_EQ(f[0].lights.size(), 2U);
  EXPECT_EQ(f[0].lights[0].colour, kRed);
  EXPECT_EQ(f[0].lights[1].colour, kRed);
  EXPECT_EQ(e.frame(at(3999ms))[0].lights[0].colour, kRed);
  EXPECT_EQ(e.frame(at(4500ms))[0].lights[0].colour, kGreen);
  EXPECT_EQ(e.frame(at(8500ms))[0].lights[0].colour, kBlue);
  EXPECT_EQ(e.frame(at(12500ms))[0].lights[0].colour, kRed);  // the second cycle
  const auto v = e.view(at(12500ms));
  ASSERT_EQ(v.size(), 1U);
  EXPECT_EQ(v[0].step, 0);
  EXPECT_EQ(v[0].steps, 3);
  EXPECT_EQ(v[0].light, "red");
  EXPECT_EQ(v[0].source, Source::show);
}

TEST(ShowEngine, CrossfadeMovesMonotonicallyOnThePerceptualCurve) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  int last_red = 65536;
  int last_green = -1;
  for (int ms = 4000; ms <= 4500; ms += 20) {
    const fw::Rgbw16 c = e.frame(at(std::chrono::milliseconds{ms}))[0].lights[0].colour;
    EXPECT_LE(c.r, last_red);
    EXPECT_GE(c.g, last_green);
    EXPECT_EQ(c.b, 0);
    last_red = c.r;
    last_green = c.g;
  }
  // halfway: perceptual 0.5 each, drive 0.5^2.2
  const fw::Rgbw16 mid = e.frame(at(4250ms))[0].lights[0].colour;
  EXPECT_EQ(mid.r, drive_of(0.5));
  EXPECT_NEAR(mid.r, 0.2176 * 65535, 30);
}

TEST(ShowEngine, SteadyStepsLeaveTheOtherChannelsExactlyZeroOverACycle) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  for (long long ms = 0; ms < 24000; ms += 20) {  // 50 Hz over two cycles
    const fw::Rgbw16 c = e.frame(at(std::chrono::milliseconds{ms}))[0].lights[0].colour;
    const long long within = ms % 4000;
    const long long step = (ms / 4000) % 3;
    if (ms >= 4000 && within < 500) continue;  // a crossfade
    EXPECT_EQ(c, (std::array{kRed, kGreen, kBlue}[static_cast<std::size_t>(step)])) << "at " << ms << " ms";
  }
}

TEST(ShowEngine, FadeCurveHasMoreThanTwelveBitsOfResolution) {
  std::set<std::uint16_t> levels;
  int biggest_jump = 0;
  std::uint16_t previous = 0;
  for (int k = 0; k <= 65536; ++k) {
    const std::uint16_t v = drive_of(k / 65536.0);
    EXPECT_GE(v, previous);
    biggest_jump = std::max(biggest_jump, v - previous);
    previous = v;
    levels.insert(v);
  }
  EXPECT_GE(levels.size(), 4096U);  // an 8-bit fade would have at most 256
  EXPECT_LE(biggest_jump, 16);      // no step coarser than 1/4096 of full scale
  EXPECT_EQ(drive_of(0.0), 0);
  EXPECT_EQ(drive_of(1.0), 65535);
  EXPECT_EQ(drive_of(std::nan("")), 0);
  EXPECT_EQ(drive_of(-1.0), 0);
  EXPECT_EQ(drive_of(7.0), 65535);
}

// --- the arbiter: holds, priorities, errors ---------------------------------------------------

TEST(ShowEngine, OperatorRevealHoldsThenReturnsToTheCycle) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  RevealRequest r;
  r.light = "blue";
  r.hold = 3000ms;
  ASSERT_TRUE(e.reveal("knee", r, Source::operator_, at(1000ms)).ok());
  EXPECT_NE(e.frame(at(1100ms))[0].lights[0].colour, kBlue);  // fading in over override_fade (300 ms)
  EXPECT_EQ(e.frame(at(1300ms))[0].lights[0].colour, kBlue);
  auto v = e.view(at(2000ms));
  EXPECT_EQ(v[0].source, Source::operator_);
  EXPECT_EQ(v[0].light, "blue");
  ASSERT_TRUE(v[0].hold_left_s.has_value());
  EXPECT_DOUBLE_EQ(*v[0].hold_left_s, 2.0);
  EXPECT_EQ(e.frame(at(3999ms))[0].lights[0].colour, kBlue);
  (void)e.frame(at(4000ms));  // the hold ends: back to the cycle, which is in step 1 (green)
  EXPECT_EQ(e.frame(at(4600ms))[0].lights[0].colour, kGreen);
  v = e.view(at(4600ms));
  EXPECT_EQ(v[0].source, Source::show);
  EXPECT_FALSE(v[0].hold_left_s.has_value());
}

TEST(ShowEngine, OperatorOutranksTriggerAndTriggerOutranksShow) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  RevealRequest blue;
  blue.light = "blue";
  blue.hold = 10000ms;
  RevealRequest green;
  green.light = "green";
  green.hold = 2000ms;
  ASSERT_TRUE(e.reveal("knee", blue, Source::trigger, at(0ms)).ok());
  ASSERT_TRUE(e.reveal("knee", green, Source::operator_, at(0ms)).ok());
  EXPECT_EQ(e.frame(at(1000ms))[0].lights[0].colour, kGreen);
  EXPECT_EQ(e.view(at(1000ms))[0].source, Source::operator_);
  (void)e.frame(at(2000ms));  // the operator's hold ends: the trigger's is still running
  EXPECT_EQ(e.frame(at(2500ms))[0].lights[0].colour, kBlue);
  EXPECT_EQ(e.view(at(2500ms))[0].source, Source::trigger);
  ASSERT_TRUE(e.cycle("knee", at(3000ms)).ok());
  (void)e.frame(at(3000ms));
  EXPECT_EQ(e.frame(at(3400ms))[0].lights[0].colour, kRed);
  EXPECT_EQ(e.view(at(3400ms))[0].source, Source::show);
}

TEST(ShowEngine, RefusesBadRevealsWithTheRightKind) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  RevealRequest ok_request;
  ok_request.light = "red";
  EXPECT_EQ(e.reveal("ankle", ok_request, Source::operator_, at(0ns)).error().kind(), ErrorKind::not_found);
  EXPECT_EQ(e.cycle("ankle", at(0ns)).error().kind(), ErrorKind::not_found);
  const auto refused = [&](RevealRequest r, Source s = Source::operator_) {
    auto st = e.reveal("knee", r, s, at(0ns));
    EXPECT_FALSE(st.ok());
    if (st.ok()) return std::string{};
    EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
    return st.error().message();
  };
  RevealRequest r;
  r.light = "rde";
  EXPECT_NE(refused(r).find("unknown light \"rde\""), std::string::npos);
  r = {};
  EXPECT_NE(refused(r).find("exactly one"), std::string::npos);  // nothing asked
  r.light = "red";
  r.rgb = std::array{1, 2, 3};
  EXPECT_NE(refused(r).find("exactly one"), std::string::npos);
  r = {};
  r.rgb = std::array{256, 0, 0};
  EXPECT_NE(refused(r).find("256"), std::string::npos);
  r.rgb = std::array{0, -1, 0};
  EXPECT_NE(refused(r).find("-1"), std::string::npos);
  r = {};
  r.structure = "bones";  // no print report for this station
  EXPECT_NE(refused(r).find("no print report"), std::string::npos);
  r = {};
  r.light = "red";
  r.hold = 0ms;
  EXPECT_NE(refused(r).find("hold 0 ms"), std::string::npos);
  r.hold = -5ms;
  (void)refused(r);
  r.hold = 48h;
  (void)refused(r);
  r.hold = std::nullopt;
  (void)refused(r, Source::show);
  (void)refused(r, Source::schedule);
  EXPECT_EQ(e.view(at(0ns))[0].source, Source::show);  // nothing of it changed the show
}

TEST(ShowEngine, RevealsAStructureFromThePrintReport) {
  ShowConfig show = parse(kMinimal);
  show.stations[0].reveals = {{"red", "bones"}, {"green", "muscles"}, {"blue", "vessels"}};
  Engine e{show, {}, at(0ns)};
  (void)e.frame(at(0ns));
  EXPECT_EQ(e.view(at(0ns))[0].reveals, "bones");
  RevealRequest r;
  r.structure = "vessels";
  ASSERT_TRUE(e.reveal("knee", r, Source::operator_, at(0ns)).ok());
  EXPECT_EQ(e.frame(at(500ms))[0].lights[0].colour, kBlue);
  EXPECT_EQ(e.view(at(500ms))[0].reveals, "vessels");
  EXPECT_EQ(e.view(at(500ms))[0].hold_left_s, 9.5);  // the show's default hold: 10 s
  r.structure = "nerves";
  auto st = e.reveal("knee", r, Source::operator_, at(0ns));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("bones, muscles, vessels"), std::string::npos) << st.error().message();
}

TEST(ShowEngine, BlackoutHoldsUntilCycleOrReveal) {
  const std::string two = std::string{kMinimal} + R"(
[[station]]
name = "hip"
lights = [ { address = "sim:c" } ]
program = "rgb"
)";
  Engine e{parse(two), {}, at(0ns)};
  (void)e.frame(at(0ns));
  e.blackout(at(1000ms));
  EXPECT_TRUE(e.blacked_out());
  for (const auto& f : e.frame(at(1000h)))  // no expiry
    for (const auto& l : f.lights) EXPECT_EQ(l.colour, fw::Rgbw16{});
  EXPECT_EQ(e.view(at(1000h))[0].light, "off");
  EXPECT_EQ(e.view(at(1000h))[0].source, Source::operator_);
  ASSERT_TRUE(e.cycle("knee", at(1000h)).ok());
  EXPECT_FALSE(e.blacked_out());
  const auto f = e.frame(at(1000h + 1s));
  EXPECT_NE(f[0].lights[0].colour, fw::Rgbw16{});
  EXPECT_EQ(f[1].lights[0].colour, fw::Rgbw16{});  // the other station stays dark
}

TEST(ShowEngine, AButtonRevealsItsLightForItsHold) {
  const std::string text = std::string{kMinimal} + R"(
[[station]]
name = "hip"
lights = [ { address = "sim:c" } ]
program = "rgb"
button = "modbus-tcp://127.0.0.1:1502/2?discrete=0"
button_reveals = "blue"
hold_ms = 5000
)";
  Engine e{parse(text), {}, at(0ns)};
  (void)e.frame(at(0ns));
  e.button(1, at(1000ms));
  e.button(0, at(1000ms));   // no button on "knee": ignored
  e.button(99, at(1000ms));  // no such station: ignored
  auto f = e.frame(at(1500ms));
  EXPECT_EQ(f[1].lights[0].colour, kBlue);
  EXPECT_EQ(f[0].lights[0].colour, kRed);
  EXPECT_EQ(e.view(at(1500ms))[1].source, Source::trigger);
  EXPECT_EQ(e.view(at(1500ms))[1].light, "blue");
  e.button(1, at(4000ms));  // pressed again: the hold is extended, no new fade
  EXPECT_EQ(e.frame(at(4000ms))[1].lights[0].colour, kBlue);
  EXPECT_EQ(e.frame(at(8999ms))[1].lights[0].colour, kBlue);
  (void)e.frame(at(9000ms));
  EXPECT_EQ(e.view(at(9400ms))[1].source, Source::show);
}

// --- transitions ------------------------------------------------------------------------------

TEST(ShowEngine, FadeOutInNeverMixesTwoColours) {
  Engine e{parse(R"(
[[station]]
name = "knee"
lights = [ { address = "sim:a" } ]
program = "seq"
[program.seq]
transition = "fade_out_in"
steps = [
  { light = "red", dwell_ms = 4000, fade_ms = 500, dark_ms = 200 },
  { light = "green", dwell_ms = 4000, fade_ms = 500, dark_ms = 200 },
]
)"),
           {},
           at(0ns)};
  bool saw_dark = false;
  for (long long ms = 0; ms < 16000; ms += 10) {
    const fw::Rgbw16 c = e.frame(at(std::chrono::milliseconds{ms}))[0].lights[0].colour;
    EXPECT_TRUE(c.r == 0 || c.g == 0) << "red and green together at " << ms << " ms";
    EXPECT_EQ(c.b, 0);
    const long long within = ms % 4000;
    if (ms >= 4000 && within >= 500 && within < 700) {
      EXPECT_EQ(c, fw::Rgbw16{}) << ms;
      saw_dark = true;
    }
  }
  EXPECT_TRUE(saw_dark);
}

TEST(ShowEngine, DeviceFadesGetOneCommandPerTransitionThenTheTargetHeld) {
  Engine e{parse(kMinimal), {{false, true}}, at(0ns)};
  auto f = e.frame(at(0ns));
  EXPECT_EQ(f[0].lights[1], (LightOutput{kRed, 0ms}));  // the start scene, unfaded
  EXPECT_EQ(f[0].lights[0].device_fade, 0ms);
  int announced = 0;
  for (long long ms = 20; ms < 12000; ms += 20) {
    f = e.frame(at(std::chrono::milliseconds{ms}));
    EXPECT_EQ(f[0].lights[0].device_fade, 0ms);  // the host-faded light never gets one
    const LightOutput& d = f[0].lights[1];
    if (d.device_fade > 0ms) {
      ++announced;
      EXPECT_EQ(d.device_fade, 500ms) << ms;
      EXPECT_EQ(ms % 4000, 0) << "announced at the transition start";
    }
    const long long step = (ms / 4000) % 3;
    EXPECT_EQ(d.colour, (std::array{kRed, kGreen, kBlue}[static_cast<std::size_t>(step)])) << ms;
  }
  EXPECT_EQ(announced, 2);  // red -> green at 4 s, green -> blue at 8 s
  // what the daemon submits: the announcement, never the held copies after it
  EXPECT_TRUE(should_submit(LightOutput{kRed, 0ms}, LightOutput{kGreen, 500ms}));
  EXPECT_FALSE(should_submit(LightOutput{kGreen, 500ms}, LightOutput{kGreen, 0ms}));
  EXPECT_TRUE(should_submit(LightOutput{kGreen, 0ms}, LightOutput{kGreen, 300ms}));  // a new fade to the same colour
  EXPECT_TRUE(should_submit(LightOutput{kRed, 0ms}, LightOutput{kGreen, 0ms}));
  const auto mid = e.frame(at(12250ms))[0];  // red again; the host light is mid-fade
  EXPECT_EQ(mid.lights[1].colour, kRed);
  EXPECT_NE(mid.lights[0].colour, kRed);
}

// --- schedules --------------------------------------------------------------------------------

const char* kMuseumDay = R"(
override_fade_ms = 1000
[schedule]
monday = "10:00-18:00"
tuesday = "closed"
wednesday = "closed"
thursday = "closed"
friday = "closed"
saturday = "closed"
sunday = "closed"

[[station]]
name = "knee"
lights = [ { address = "sim:a" } ]
program = "rgb"

[program.rgb]
steps = [
  { light = "red", dwell_ms = 5000, fade_ms = 1000 },
  { light = "green", dwell_ms = 5000, fade_ms = 1000 },
  { light = "blue", dwell_ms = 5000, fade_ms = 1000 },
]
)";

TEST(ShowEngine, A24HourDayOpensAndClosesOnTheMinuteAndShowsOnlyTheIntendedColours) {
  LocalTime midnight{2026, 12, 21, 0, 0};  // a Monday
  Engine e{parse(kMuseumDay), {}, Now{0ns, midnight}};
  int opened_at = -1;
  int closed_at = -1;
  bool was_open = false;
  // Every 250 ms for 24 h (345 600 frames): compressed time, the same engine calls.
  for (long long q = 0; q < 24LL * 3600 * 4; ++q) {
    const long long ms = q * 250;
    const Now now{std::chrono::milliseconds{ms}, advance(midnight, ms / 1000)};
    const fw::Rgbw16 c = e.frame(now)[0].lights[0].colour;
    const bool open = e.view(now)[0].open;
    if (open && !was_open) opened_at = now.local.seconds_of_day;
    if (!open && was_open) closed_at = now.local.seconds_of_day;
    was_open = open;
    const int lit = int{c.r > 0} + int{c.g > 0} + int{c.b > 0};
    ASSERT_LE(lit, 2) << "three channels at " << ms << " ms";  // only blends of two neighbours
    ASSERT_EQ(c.w, 0);
    const int s = now.local.seconds_of_day;
    if (s < 10 * 3600 || s >= 18 * 3600 + 1) {
      ASSERT_EQ(c, fw::Rgbw16{}) << "lit while closed at " << s << " s";
    } else if (s >= 10 * 3600 + 1) {
      const long long within = (ms - 10LL * 3600 * 1000) % 15000;
      const long long step = (ms - 10LL * 3600 * 1000) / 5000 % 3;
      if (within % 5000 >= 1000 || (ms - 10LL * 3600 * 1000) < 5000) {  // steady
        ASSERT_EQ(c, (std::array{kRed, kGreen, kBlue}[static_cast<std::size_t>(step)])) << ms;
      }
    }
    if (s == 10 * 3600 + 1) {
      ASSERT_EQ(c, kRed);
    }  // the defined start scene, one second after opening
  }
  EXPECT_EQ(opened_at, 10 * 3600);
  EXPECT_EQ(closed_at, 18 * 3600);
}

TEST(ShowEngine, ClosedDatesAndDimmedHours) {
  auto show = parse(std::string{kMinimal} + R"(
[schedule]
monday = "10:00-18:00"
closed = "dim"
dim_level = 0.1
closed_dates = ["2026-12-28"]
)");
  const LocalTime monday_noon{2026, 12, 21, 0, 12 * 3600};
  const LocalTime monday_night{2026, 12, 21, 0, 22 * 3600};
  const LocalTime closed_monday{2026, 12, 28, 0, 12 * 3600};
  Engine e{show, {}, Now{0ns, monday_noon}};
  EXPECT_EQ(e.frame(Now{0ns, monday_noon})[0].lights[0].colour, kRed);
  EXPECT_TRUE(e.view(Now{0ns, monday_noon})[0].open);
  (void)e.frame(Now{1000ms, monday_night});
  const fw::Rgbw16 dim = e.frame(Now{2000ms, monday_night})[0].lights[0].colour;
  EXPECT_NEAR(dim.r, 0.1 * 65535, 2);  // dim_level is a fraction of the light (drive)
  EXPECT_EQ(dim.g, 0);
  EXPECT_EQ(dim.b, 0);
  EXPECT_FALSE(e.view(Now{2000ms, monday_night})[0].open);
  EXPECT_EQ(e.view(Now{2000ms, monday_night})[0].source, Source::schedule);
  EXPECT_FALSE(e.view(Now{2000ms, closed_monday})[0].open);
}

// --- reload and shutdown ------------------------------------------------------------------------

TEST(ShowEngine, ReplaceStartsTheNewShowAtItsFirstSceneFromWhatIsShown) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  EXPECT_EQ(e.frame(at(5000ms))[0].lights[0].colour, kGreen);
  std::string blue_first = kMinimal;
  blue_first.replace(blue_first.find("\"red\""), 5, "\"blue\"");
  e.replace(parse(blue_first), {}, at(5000ms));
  EXPECT_EQ(e.frame(at(5000ms))[0].lights[0].colour, kGreen);  // no jump
  EXPECT_EQ(e.frame(at(5300ms))[0].lights[0].colour, kBlue);   // the new first step
  const auto v = e.view(at(5300ms));
  EXPECT_EQ(v[0].step, 0);
  EXPECT_EQ(v[0].light, "blue");
}

TEST(ShowEngine, ReplaceKeepsABlackout) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  e.blackout(at(0ns));
  e.replace(parse(kMinimal), {}, at(1000ms));
  EXPECT_TRUE(e.blacked_out());
  EXPECT_EQ(e.frame(at(2000ms))[0].lights[0].colour, fw::Rgbw16{});
}

TEST(ShowEngine, SafeStateFadesEverythingOffAboveEverySource) {
  Engine e{parse(kMinimal), {{false, true}}, at(0ns)};
  (void)e.frame(at(0ns));
  RevealRequest r;
  r.light = "white";
  ASSERT_TRUE(e.reveal("knee", r, Source::operator_, at(0ns)).ok());
  (void)e.frame(at(500ms));
  e.begin_safe_state(at(1000ms));
  const auto start = e.frame(at(1000ms));
  EXPECT_EQ(start[0].lights[1], (LightOutput{fw::Rgbw16{}, 1000ms}));  // the device fades itself
  EXPECT_FALSE(e.safe_state_reached(at(1500ms)));
  EXPECT_NE(e.frame(at(1500ms))[0].lights[0].colour, fw::Rgbw16{});
  EXPECT_TRUE(e.safe_state_reached(at(2000ms)));
  EXPECT_EQ(e.frame(at(2000ms))[0].lights[0].colour, fw::Rgbw16{});
}

}  // namespace
}  // namespace ae::show

namespace ae::show {
namespace {

TEST(ShowEngine, NoClientCanStrobeAStationThroughReveals) {
  Engine e{parse(kMinimal), {}, at(0ns)};
  (void)e.frame(at(0ns));
  RevealRequest r;
  int refused = 0;
  int changes = 0;
  std::string shown = e.view(at(0ns))[0].light;
  for (int k = 0; k < 20; ++k) {  // alternate red and blue every 50 ms for a second
    const Now now = at(std::chrono::milliseconds{50 * k});
    r.light = k % 2 == 0 ? "blue" : "red";
    const auto st = e.reveal("knee", r, Source::operator_, now);
    if (!st.ok()) {
      ++refused;
      EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
      EXPECT_NE(st.error().message().find("WCAG 2.3.1"), std::string::npos);
    }
    (void)e.frame(now);
    const std::string light = e.view(now)[0].light;
    changes += light != shown ? 1 : 0;
    shown = light;
  }
  EXPECT_GT(refused, 0);
  EXPECT_EQ(changes, 3);  // red (the show) -> blue -> red -> blue, then refused until the second is over
  r.light = "green";
  EXPECT_TRUE(e.reveal("knee", r, Source::operator_, at(5000ms)).ok());  // calm again
  r.light = "green";
  for (int k = 0; k < 50; ++k)  // the same colour only extends the hold: never refused
    EXPECT_TRUE(e.reveal("knee", r, Source::operator_, at(5000ms + std::chrono::milliseconds{k})).ok());
}

TEST(ShowEngine, AHandBuiltShowWithoutItsProgramShowsOff) {
  ShowConfig show;
  show.stations.push_back(StationConfig{"x", {LightConfig{"sim:a"}}, "none", {}, {}, {}, {}, 0});
  Engine e{show, {}, at(0ns)};
  EXPECT_EQ(e.frame(at(0ns))[0].lights[0].colour, fw::Rgbw16{});
  EXPECT_EQ(e.view(at(0ns))[0].light, "off");
}

}  // namespace
}  // namespace ae::show

namespace ae::show {
namespace {

// The shipped museum show for a week in compressed time: dimmed (never above dim_level) while
// closed, the first scene exactly after each opening, closed on the closed dates.
TEST(ShowEngine, TheMuseumExampleRunsAWeek) {
  auto show = read_show(test::source_path("configs/shows/museum.toml"));
  ASSERT_TRUE(show.ok()) << show.error().message();
  const LocalTime monday{2026, 12, 21, 0, 0};  // 24 and 25 December are closed dates
  Engine e{*show, {}, Now{0ns, monday}};
  const auto dim_max = static_cast<std::uint16_t>(0.05 * 65535 + 1);
  std::array<int, 2> openings{};
  std::array<bool, 2> was_open{};
  std::array<long long, 2> opened_at{-1, -1};
  for (long long s = 0; s < 7LL * 86400; s += 2) {  // every 2 s (opening times are whole minutes)
    const Now now{std::chrono::seconds{s}, advance(monday, s)};
    const auto frames = e.frame(now);
    const auto views = e.view(now);
    for (std::size_t i = 0; i < 2; ++i) {
      if (views[i].open && !was_open[i]) {
        ++openings[i];
        opened_at[i] = s;
      }
      const bool closed_a_second = !views[i].open && !was_open[i];  // the closing fade (400 ms) is over
      was_open[i] = views[i].open;
      const fw::Rgbw16 c = frames[i].lights[0].colour;
      if (closed_a_second && i == 0) {
        ASSERT_LE(std::max({c.r, c.g, c.b}), dim_max) << "station " << i << " too bright while closed at " << s;
      }
      if (views[i].open && s == opened_at[i] + 2) {
        ASSERT_EQ(c, kRed) << "station " << i << " did not start at its first scene at " << s;
      }
    }
  }
  EXPECT_EQ(openings[0], 4);  // Tue 22, Wed 23, Sat 26, Sun 27 (Monday closed; 24 and 25 December closed dates)
  EXPECT_EQ(openings[1], 7);  // every day
}

}  // namespace
}  // namespace ae::show
