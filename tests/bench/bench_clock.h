// SPDX-License-Identifier: GPL-2.0-or-later
// The two clocks the benchmarks report: wall seconds since a start, and the process's CPU seconds
// (all threads). The machine may be shared, so wall time alone misleads; CPU time is the figure to
// compare on a loaded machine.
#pragma once

#include <sys/resource.h>

#include <chrono>

namespace ae::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// CPU seconds of all threads of this process (user + system).
inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

}  // namespace ae::bench
