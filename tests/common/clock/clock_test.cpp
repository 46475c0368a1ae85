// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/clock/clock.h"

#include <gtest/gtest.h>

namespace ae {
namespace {

using namespace std::chrono_literals;

TEST(CommonClock, FakeClockMovesOnlyForward) {
  FakeClock clock{5s};
  EXPECT_EQ(clock.now(), ClockTime{5s});
  clock.advance(250ms);
  EXPECT_EQ(clock.now(), ClockTime{5250ms});
  clock.advance(-1s);  // ignored
  EXPECT_EQ(clock.now(), ClockTime{5250ms});
  clock.set(1s);  // earlier: ignored
  EXPECT_EQ(clock.now(), ClockTime{5250ms});
  clock.set(9s);
  EXPECT_EQ(clock.now(), ClockTime{9s});
}

TEST(CommonClock, SteadyClockStartsNearZeroAndNeverGoesBack) {
  const SteadyClock clock;
  const ClockTime a = clock.now();
  const ClockTime b = clock.now();
  EXPECT_GE(a, ClockTime{0});
  EXPECT_LT(a, ClockTime{10s});
  EXPECT_GE(b, a);
}

TEST(CommonClock, UsersSeeTheInterface) {
  FakeClock fake;
  const Clock& clock = fake;
  fake.advance(1500ms);
  EXPECT_DOUBLE_EQ(seconds(clock.now()), 1.5);
}

}  // namespace
}  // namespace ae
