// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/frame_timer.h"

#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <ctime>

namespace ae::daemon {

ClockTime MonotonicClock::now() const {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

ClockTime next_frame(ClockTime start, ClockTime period, ClockTime now) {
  if (now < start) return start + period;
  const auto k = (now - start) / period + 1;  // frames elapsed, then the next one
  return start + k * period;
}

Result<FrameTimer> FrameTimer::open() {
  const int fd = ::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (fd < 0) return fail("failed to create the frame timer: " + std::string(std::strerror(errno)));
  return FrameTimer{fd};
}

FrameTimer::FrameTimer(FrameTimer&& other) noexcept : fd_{other.fd_} { other.fd_ = -1; }

FrameTimer::~FrameTimer() {
  if (fd_ >= 0) ::close(fd_);
}

Status FrameTimer::arm(ClockTime deadline) {
  // it_value 0 would disarm the timer: a deadline at or before boot fires after 1 ns instead.
  const auto ns = std::max<std::int64_t>(deadline.count(), 1);
  itimerspec spec{};
  spec.it_value.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  spec.it_value.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  if (::timerfd_settime(fd_, TFD_TIMER_ABSTIME, &spec, nullptr) != 0)
    return fail("failed to arm the frame timer: " + std::string(std::strerror(errno)));
  return ok();
}

void FrameTimer::acknowledge() {
  std::uint64_t expirations = 0;
  [[maybe_unused]] const auto n = ::read(fd_, &expirations, sizeof expirations);
}

}  // namespace ae::daemon
