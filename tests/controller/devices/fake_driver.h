// SPDX-License-Identifier: GPL-2.0-or-later
// A Driver that records every call and fails on request, for the writer tests.
#pragma once

#include <string>
#include <vector>

#include "controller/devices/driver.h"

namespace ae::controller::test {

class FakeDriver final : public Driver {
 public:
  explicit FakeDriver(Capabilities caps = {}) : caps_{std::move(caps)} {}

  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    calls.push_back("open");
    if (fail_opens > 0) {
      --fail_opens;
      return fail(ErrorKind::device_gone, "failed to open fake: device gone (ENODEV)");
    }
    open_ = true;
    return ok();
  }
  void close() override {
    calls.push_back("close");
    open_ = false;
  }
  bool is_open() const override { return open_; }
  Status write(const Frame& frame) override {
    calls.push_back("write");
    if (fail_writes > 0) {
      --fail_writes;
      // Like the real drivers, the fake does not know the link is lost: only the error's kind
      // says so (the driver stays "open" until the Writer closes it).
      if (writes_kill_link) return fail(write_error_kind, "failed to write fake: " + std::string(to_string(write_error_kind)));
      return fail(ErrorKind::invalid_input, "failed to write fake: illegal data address (exception response)");
    }
    writes.push_back(frame);
    return ok();
  }
  Status keep_alive() override {
    calls.push_back("keepalive");
    ++keepalives;
    return ok();
  }
  Result<fw::Rgbw16> read() override { return writes.empty() ? fw::Rgbw16{} : writes.back().colour; }

  /// Simulate an unplug: the next write fails and the link reports gone.
  void unplug(int failed_writes = 1, int failed_opens = 0) {
    fail_writes = failed_writes;
    fail_opens = failed_opens;
    writes_kill_link = true;
    write_error_kind = ErrorKind::device_gone;
  }

  std::vector<std::string> calls;
  std::vector<Frame> writes;
  int keepalives = 0;
  int fail_opens = 0;
  int fail_writes = 0;
  bool writes_kill_link = true;             // false: a refused request (ErrorKind::invalid_input)
  ErrorKind write_error_kind = ErrorKind::device_gone;  // the kind of a link-killing failure

 private:
  std::string name_ = "fake 0001";
  Capabilities caps_;
  bool open_ = false;
};

}  // namespace ae::controller::test
