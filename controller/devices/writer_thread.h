// SPDX-License-Identifier: GPL-2.0-or-later
// Runs one Writer on its own thread, on the clock it is given (an ae::SteadyClock in practice): sleeps until the Writer's next
// deadline or a submit, whichever comes first. The daemon may instead call Writer::tick()
// from its event loop; both use the same Writer.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "controller/devices/writer.h"

namespace ae::controller {

class WriterThread {
 public:
  /// Starts the thread at once.
  /// @param[in] writer  must outlive this object
  /// @param[in] clock   the time passed to Writer::tick(); must outlive this object
  WriterThread(Writer& writer, const Clock& clock);
  ~WriterThread();  // stops and joins
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;

  /// Writer::submit() plus a wake-up of the thread.
  void submit(const Frame& frame);
  void stop();

 private:
  void run();

  Writer& writer_;
  const Clock& clock_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool woken_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ae::controller
