// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/signals.h"

#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace ae::daemon {

Result<SignalFd> SignalFd::open() {
  std::signal(SIGPIPE, SIG_IGN);  // a vanished HTTP client or device socket must not kill the daemon
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGHUP);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  if (const int e = pthread_sigmask(SIG_BLOCK, &set, nullptr); e != 0)
    return fail("failed to block SIGHUP/SIGTERM/SIGINT: " + std::string(std::strerror(e)));
  const int fd = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd < 0) return fail("failed to open a signalfd: " + std::string(std::strerror(errno)));
  return SignalFd{fd};
}

SignalFd::SignalFd(SignalFd&& other) noexcept : fd_{other.fd_} { other.fd_ = -1; }

SignalFd::~SignalFd() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<Signal> SignalFd::drain() {
  std::vector<Signal> out;
  signalfd_siginfo info{};
  while (::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info))
    out.push_back(info.ssi_signo == SIGHUP ? Signal::hangup : Signal::terminate);
  return out;
}

}  // namespace ae::daemon
