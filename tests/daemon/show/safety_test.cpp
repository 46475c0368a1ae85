// SPDX-License-Identifier: GPL-2.0-or-later
// WCAG 2.3.1 flash counting and the lux-hour exposure estimate.
#include "daemon/show/safety.h"
#include "daemon/show/exposure.h"

#include <gtest/gtest.h>

namespace ae::show {
namespace {

using namespace std::chrono_literals;

Step step(const char* light, Millis dwell, Millis fade = 0ms, Transition t = Transition::crossfade, Millis dark = 0ms) {
  return Step{*named_colour(light), dwell, fade, dark, t, 0};
}
Program program(std::vector<Step> steps) { return Program{"p", std::move(steps), 0}; }

TEST(ShowSafety, CountsTransitionsInAnyOneSecondWindow) {
  EXPECT_EQ(max_transitions_per_second(program({step("red", 4000ms), step("green", 4000ms), step("blue", 4000ms)})), 1);
  EXPECT_EQ(max_transitions_per_second(program({step("red", 300ms), step("green", 300ms), step("blue", 300ms)})), 4);
  EXPECT_EQ(max_transitions_per_second(program({step("red", 334ms), step("green", 334ms), step("blue", 334ms)})), 3);
  EXPECT_EQ(max_transitions_per_second(program({step("red", 1000ms)})), 0);  // one colour never changes
  // out and in count both: one step blinking off and on every 400 ms
  EXPECT_EQ(max_transitions_per_second(program({step("red", 400ms, 100ms, Transition::fade_out_in, 100ms)})), 5);
  // fades are no excuse: a slow-looking fade still starts a transition
  EXPECT_EQ(max_transitions_per_second(program({step("red", 250ms, 250ms), step("off", 250ms, 250ms)})), 4);
  // a change below 10 % of any channel is no flash
  Program subtle = program({step("red", 200ms), step("red", 200ms)});
  subtle.steps[1].colour = Colour{"rgb", {250, 0, 0}};
  EXPECT_EQ(max_transitions_per_second(subtle), 0);
  // the window wraps around the cycle's end
  EXPECT_EQ(max_transitions_per_second(
                program({step("red", 10000ms), step("green", 200ms), step("blue", 200ms), step("white", 200ms)})),
            4);
}

TEST(ShowSafety, CheckFlashesRefusesAboveThreeWithTheReason) {
  EXPECT_TRUE(check_flashes(program({step("red", 334ms), step("green", 334ms), step("blue", 334ms)})).ok());
  const Status st = check_flashes(program({step("red", 100ms), step("blue", 100ms)}));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(st.error().message().find("10 times in 1 s (at most 3, WCAG 2.3.1"), std::string::npos)
      << st.error().message();
}

TEST(ShowExposure, AverageDriveIsLuminanceWeightedOverTheCycle) {
  EXPECT_NEAR(average_drive(program({step("white", 1000ms)})), 1.0, 1e-3);
  EXPECT_NEAR(average_drive(program({step("red", 1000ms)})), 0.2126, 1e-3);
  EXPECT_NEAR(average_drive(program({step("off", 1000ms)})), 0.0, 1e-9);
  EXPECT_NEAR(average_drive(program({step("white", 1000ms), step("off", 1000ms)})), 0.5, 1e-3);
  // a fade from off to white spends its time below half drive (the perceptual curve)
  const double faded = average_drive(program({step("off", 1000ms), step("white", 1000ms, 1000ms)}));
  EXPECT_GT(faded, 0.0);
  EXPECT_LT(faded, 0.25);
}

TEST(ShowExposure, LuxHoursFollowTheSchedule) {
  Schedule always;
  EXPECT_NEAR(open_hours_per_year(always), 8765.82, 0.01);
  Schedule weekdays;
  for (std::size_t d = 0; d < 7; ++d)
    weekdays.week[d] = d < 5 ? std::vector<Interval>{{10 * 3600, 18 * 3600}} : std::vector<Interval>{};
  EXPECT_DOUBLE_EQ(weekdays.hours_per_week(), 40.0);
  const double base = open_hours_per_year(weekdays);
  weekdays.closed_dates = {{2026, 12, 21}, {2026, 12, 26}};  // a Monday (8 h less) and a Saturday (closed anyway)
  EXPECT_NEAR(open_hours_per_year(weekdays), base - 8.0, 1e-9);

  ShowConfig show;
  StationConfig st;
  st.name = "knee";
  st.program = "white";
  st.lights = {LightConfig{"a", Role::external, 100.0}, LightConfig{"b", Role::external, 50.0}};
  st.schedule = weekdays;
  show.stations = {st};
  show.programs["white"] = program({step("white", 1000ms)});
  EXPECT_NEAR(lux_hours_per_year(show, 0), 150.0 * (base - 8.0), 1.0);
  show.stations[0].schedule.closed = ClosedMode::dim;
  show.stations[0].schedule.dim_level = 0.1;
  EXPECT_NEAR(lux_hours_per_year(show, 0), 150.0 * ((base - 8.0) + 0.1 * (8765.82 - (base - 8.0))), 1.0);
  EXPECT_EQ(lux_hours_per_year(show, 7), 0.0);  // no such station
}

}  // namespace
}  // namespace ae::show
