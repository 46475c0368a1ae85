// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/safety.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "daemon/show/fade_curve.h"

namespace ae::show {
namespace {

constexpr int kThreshold = fw::kLevelMax / 10;  // a change of 10 % of full drive in any channel

bool differs(const Colour& a, const Colour& b) {
  for (std::size_t i = 0; i < 3; ++i)
    if (std::abs(int{drive_of(a.rgb[i] / 255.0)} - int{drive_of(b.rgb[i] / 255.0)}) >= kThreshold) return true;
  return false;
}

}  // namespace

int max_transitions_per_second(const Program& p) {
  if (p.steps.empty()) return 0;
  const long long period = p.period().count();
  const long long repeats = std::max(3LL, 2000 / std::max(1LL, period) + 3);
  const Colour off{};
  std::vector<long long> at;  // ms of each transition
  long long t0 = 0;
  for (long long k = 0; k < repeats; ++k)
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      const Step& s = p.steps[i];
      const Colour& prev = p.steps[(i + p.steps.size() - 1) % p.steps.size()].colour;
      if (s.transition == Transition::crossfade) {
        if (differs(prev, s.colour)) at.push_back(t0);
      } else {
        if (differs(prev, off)) at.push_back(t0);
        if (differs(off, s.colour)) at.push_back(t0 + s.fade.count() + s.dark.count());
      }
      t0 += s.dwell.count();
    }
  std::sort(at.begin(), at.end());
  int best = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {  // window [at[i], at[i] + 1000)
    j = std::max(j, i);
    while (j < at.size() && at[j] < at[i] + 1000) ++j;
    best = std::max(best, static_cast<int>(j - i));
  }
  return best;
}

Status check_flashes(const Program& p) {
  const int n = max_transitions_per_second(p);
  if (n <= kMaxTransitionsPerSecond) return ok();
  return fail(ErrorKind::invalid_input,
              fmt::format("program \"{}\" changes light {} times in 1 s (at most {}, WCAG 2.3.1 photosensitivity): "
                          "lengthen dwell_ms",
                          p.name, n, kMaxTransitionsPerSecond));
}

}  // namespace ae::show
