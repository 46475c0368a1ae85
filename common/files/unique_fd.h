// SPDX-License-Identifier: GPL-2.0-or-later
// An owned POSIX file descriptor, closed when it goes out of scope.
#pragma once

#include <unistd.h>

namespace ae::files {

class UniqueFd {
 public:
  explicit UniqueFd(int fd) : fd_{fd} {}
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  /// The descriptor (negative when open failed).
  [[nodiscard]] int get() const { return fd_; }
  /// Close now and report close's result (close can report a deferred write error on NFS).
  [[nodiscard]] int close_checked() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

}  // namespace ae::files
