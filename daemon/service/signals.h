// SPDX-License-Identifier: GPL-2.0-or-later
// SIGHUP, SIGTERM and SIGINT as a readable file descriptor (signalfd), so the frame loop sees them
// between frames and never in a handler. Construct it before any thread starts: the signals are
// blocked in the calling thread and every thread created afterwards inherits the mask.
// Standard signals coalesce: a burst of 100 SIGHUPs reads as one or a few, and a reload is
// idempotent, so that is what we want.
#pragma once

#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::daemon {

enum class Signal { hangup, terminate };

class SignalFd {
 public:
  /// Blocks SIGHUP, SIGTERM, SIGINT (and ignores SIGPIPE) and opens a non-blocking signalfd.
  [[nodiscard]] static Result<SignalFd> open();
  SignalFd(SignalFd&& other) noexcept;
  SignalFd& operator=(SignalFd&&) = delete;
  SignalFd(const SignalFd&) = delete;
  ~SignalFd();

  [[nodiscard]] int fd() const { return fd_; }
  /// Every signal pending now, in arrival order (SIGTERM and SIGINT both read as terminate).
  [[nodiscard]] std::vector<Signal> drain();

 private:
  explicit SignalFd(int fd) : fd_{fd} {}
  int fd_ = -1;
};

}  // namespace ae::daemon
