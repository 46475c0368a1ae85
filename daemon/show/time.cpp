// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/time.h"

#include <algorithm>

namespace ae::show {
bool is_leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (m < 1 || m > 12) return 0;
  return m == 2 && is_leap_year(y) ? 29 : kDays[m - 1];
}

int weekday_of(int y, int m, int d) {
  // days since 1970-01-01 (H. Hinnant's days_from_civil); that day was a Thursday (3)
  y -= m <= 2 ? 1 : 0;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yoe = y - era * 400;
  const long long doy = (153LL * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const long long days = era * 146097 + doe - 719468;
  return static_cast<int>(((days % 7) + 7 + 3) % 7);
}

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
    if (++t.day > days_in_month(t.year, t.month)) {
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
