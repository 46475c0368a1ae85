// SPDX-License-Identifier: GPL-2.0-or-later
// The time the engine is given: monotonic for everything that moves (fades, dwells, holds),
// civil local time for opening hours. The engine reads no clock itself.
#pragma once

#include <ctime>

#include "common/clock/clock.h"

namespace ae::show {

struct LocalTime {
  int year = 2026, month = 1, day = 1;
  int weekday = 0;  // 0 = Monday
  int seconds_of_day = 12 * 3600;
};
struct Now {
  ClockTime mono{0};
  LocalTime local;
};

/// Calendar helpers (proleptic Gregorian).
[[nodiscard]] bool is_leap_year(int year);
[[nodiscard]] int days_in_month(int year, int month);  // month 1..12
/// 0 = Monday.
[[nodiscard]] int weekday_of(int year, int month, int day);

/// Local civil time of `t` (localtime_r), for the daemon.
[[nodiscard]] LocalTime local_time_of(std::time_t t);
/// The civil time `seconds` after `start` (days roll over weekdays and the calendar), for tests
/// and for the daemon's compressed-time runs.
[[nodiscard]] LocalTime advance(LocalTime start, long long seconds);

}  // namespace ae::show
