// SPDX-License-Identifier: GPL-2.0-or-later
// The uniform light the show engine and daemon use: set a colour now, fade to a colour over a
// time, read its capabilities and health. It owns its driver and writer; set()/fade() never
// block. Drive it either with tick() from an event loop or start() for a thread of its own.
#pragma once

#include <memory>

#include "controller/devices/driver.h"
#include "controller/devices/writer.h"
#include "controller/devices/writer_thread.h"

namespace ae::controller {

class Light {
 public:
  /// @param[in] clock  the time base of start()'s thread; must outlive the Light
  Light(std::unique_ptr<Driver> driver, const Clock& clock, WriterConfig config = {});
  ~Light();
  Light(const Light&) = delete;
  Light& operator=(const Light&) = delete;

  /// Show `colour` (16-bit drive levels) at once.
  void set(fw::Rgbw16 colour);
  /// Fade from what is shown now to `colour` over `time` (in the device if it can, else streamed).
  void fade(fw::Rgbw16 colour, Millis time);

  [[nodiscard]] const std::string& name() const { return driver_->name(); }
  [[nodiscard]] const Capabilities& capabilities() const { return driver_->capabilities(); }
  [[nodiscard]] Health health() const { return writer_.health(); }
  [[nodiscard]] WriterStats stats() const { return writer_.stats(); }

  /// Event-loop mode: do what is due at `now` (of the clock given); returns the next deadline. Not with start().
  [[nodiscard]] ClockTime tick(ClockTime now) { return writer_.tick(now); }
  /// Thread mode: a WriterThread drives the writer until stop() or destruction.
  void start();
  void stop();

 private:
  void submit(const Frame& frame);

  std::unique_ptr<Driver> driver_;
  const Clock& clock_;
  Writer writer_;
  std::unique_ptr<WriterThread> thread_;
};

}  // namespace ae::controller
