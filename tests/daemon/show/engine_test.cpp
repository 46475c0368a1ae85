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

}  // namespace
}  // namespace ae::show
