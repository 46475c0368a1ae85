// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/time.h"

namespace ae::show {
namespace {

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int days_in(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : kDays[m - 1];
}

}  // namespace

LocalTime local_time_of(std::time_t t) {
  std::tm tm{};
  localtime_r(&t, &tm);
  return {tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, (tm.tm_wday + 6) % 7,
          tm.tm_hour * 3600 + tm.tm_min * 60 + std::min(tm.tm_sec, 59)};
}

LocalTime advance(LocalTime t, long long seconds) {
  if (seconds <= 0) return t;
  long long s = t.seconds_of_day + seconds;
  long long days = s / 86400;
  t.seconds_of_day = static_cast<int>(s % 86400);
  t.weekday = static_cast<int>((t.weekday + days) % 7);
  while (days-- > 0) {
    if (++t.day > days_in(t.year, t.month)) {
      t.day = 1;
      if (++t.month > 12) {
        t.month = 1;
        ++t.year;
      }
    }
  }
  return t;
}

}  // namespace ae::show
