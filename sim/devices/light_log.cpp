// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/light_log.h"

#include <cstdio>

namespace ae::sim {
namespace {
constexpr double kSame = 1e-9;
}

std::string json_line(SimTime t, const LightState& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, R"({"t": %.3f, "r": %.6f, "g": %.6f, "b": %.6f, "w": %.6f})", seconds(t), s.r, s.g, s.b,
                s.w);
  return buf;
}

void LightLogger::sample(SimTime t, const LightState& s, bool force) {
  const bool changed = !last_written_ || max_difference(*last_written_, s) > kSame;
  const bool new_change = !last_sample_ || max_difference(*last_sample_, *last_written_) <= kSame;
  last_sample_ = s;
  if (!force && !changed) return;
  if (!force && !new_change && t - last_time_ < interval_) return;
  if (out_ != nullptr) {
    std::fprintf(out_, "%s\n", json_line(t, s).c_str());
    std::fflush(out_);
  }
  last_written_ = s;
  last_time_ = t;
  ++lines_;
}

}  // namespace ae::sim
