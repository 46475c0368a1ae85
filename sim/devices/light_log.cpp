// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/light_log.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ae::sim {
namespace {
constexpr double kSame = 1e-9;
}

std::string json_line(ClockTime t, const LightState& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, R"({"t": %.3f, "r": %.6f, "g": %.6f, "b": %.6f, "w": %.6f})", seconds(t), s.r, s.g, s.b,
                s.w);
  return buf;
}

Status LightLogger::sample(ClockTime t, const LightState& s, bool force) {
  const bool changed = !last_written_ || max_difference(*last_written_, s) > kSame;
  if (!force && !changed) {
    steady_ = true;
    return ok();
  }
  // 10 % slack so a sampling loop running at `interval` is not throttled to every other tick.
  if (!force && last_written_ && !steady_ && (t - last_time_) * 10 < interval_ * 9) return ok();
  if (out_ != nullptr) {
    errno = 0;
    const bool written = std::fprintf(out_, "%s\n", json_line(t, s).c_str()) >= 0;
    if (!written || std::fflush(out_) != 0 || std::ferror(out_) != 0)
      return fail(ErrorKind::io, "failed to write " + where_ + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
  }
  last_written_ = s;
  last_time_ = t;
  steady_ = false;
  ++lines_;
  return ok();
}

}  // namespace ae::sim
