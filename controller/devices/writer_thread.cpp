// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/writer_thread.h"

namespace ae::controller {

WriterThread::WriterThread(Writer& writer, const Clock& clock)
    : writer_{writer}, clock_{clock}, thread_{[this] { run(); }} {}

WriterThread::~WriterThread() { stop(); }

void WriterThread::submit(const Frame& frame) {
  writer_.submit(frame);
  {
    const std::lock_guard lock{mutex_};
    woken_ = true;
  }
  wake_.notify_one();
}

void WriterThread::stop() {
  {
    const std::lock_guard lock{mutex_};
    stop_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void WriterThread::run() {
  std::unique_lock lock{mutex_};
  while (!stop_) {
    lock.unlock();
    const ClockTime next = writer_.tick(clock_.now());
    lock.lock();
    // The clock's epoch is its own: wait for the time left, not until an absolute instant.
    wake_.wait_for(lock, next - clock_.now(), [this] { return stop_ || woken_; });
    woken_ = false;
  }
}

}  // namespace ae::controller
