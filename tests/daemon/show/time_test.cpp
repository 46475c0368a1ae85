// SPDX-License-Identifier: GPL-2.0-or-later
// Civil time for schedules: advancing across days, months, years and leap days; weekdays.
#include "daemon/show/time.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace ae::show {
namespace {

TEST(ShowTime, AdvanceRollsDaysMonthsYearsAndWeekdays) {
  const LocalTime friday{2026, 12, 18, 4, 23 * 3600 + 59 * 60};
  LocalTime t = advance(friday, 60);
  EXPECT_EQ(t.day, 19);
  EXPECT_EQ(t.weekday, 5);
  EXPECT_EQ(t.seconds_of_day, 0);
  t = advance(friday, 14 * 86400LL);  // into the next year
  EXPECT_EQ(t.year, 2027);
  EXPECT_EQ(t.month, 1);
  EXPECT_EQ(t.day, 1);
  EXPECT_EQ(t.weekday, 4);
  t = advance(LocalTime{2028, 2, 28, 0, 0}, 86400);
  EXPECT_EQ(t.month, 2);
  EXPECT_EQ(t.day, 29);  // a leap day
  t = advance(LocalTime{2100, 2, 28, 0, 0}, 86400);
  EXPECT_EQ(t.month, 3);                   // 2100 is no leap year
  EXPECT_EQ(advance(friday, -5).day, 18);  // time never goes back
}

TEST(ShowTime, WeekdaysAndMonthLengths) {
  EXPECT_EQ(weekday_of(1970, 1, 1), 3);    // a Thursday
  EXPECT_EQ(weekday_of(2026, 12, 21), 0);  // a Monday
  EXPECT_EQ(weekday_of(2000, 2, 29), 1);   // a Tuesday
  EXPECT_EQ(days_in_month(2024, 2), 29);
  EXPECT_EQ(days_in_month(1900, 2), 28);
  EXPECT_EQ(days_in_month(2026, 13), 0);
}

TEST(ShowTime, LocalTimeOfReadsTheTimezone) {
  const char* old = std::getenv("TZ");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("TZ", "UTC", 1);
  ::tzset();
  const LocalTime t = local_time_of(1797605112);  // 2026-12-18 14:45:12 UTC, a Friday
  EXPECT_EQ(t.year, 2026);
  EXPECT_EQ(t.month, 12);
  EXPECT_EQ(t.day, 18);
  EXPECT_EQ(t.weekday, 4);
  EXPECT_EQ(t.seconds_of_day, 14 * 3600 + 45 * 60 + 12);
  if (old != nullptr)
    ::setenv("TZ", saved.c_str(), 1);
  else
    ::unsetenv("TZ");
  ::tzset();
}

}  // namespace
}  // namespace ae::show
