// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/light.h"

namespace ae::controller {

Light::Light(std::unique_ptr<Driver> driver, const Clock& clock, WriterConfig config)
    : driver_{std::move(driver)}, clock_{clock}, writer_{*driver_, config} {}

Light::~Light() { stop(); }

void Light::set(fw::Rgbw16 colour) { submit({colour, Millis(0)}); }

void Light::fade(fw::Rgbw16 colour, Millis time) { submit({colour, time}); }

void Light::submit(const Frame& frame) {
  if (thread_) thread_->submit(frame);
  else writer_.submit(frame);
}

void Light::start() {
  if (!thread_) thread_ = std::make_unique<WriterThread>(writer_, clock_);
}

void Light::stop() {
  if (thread_) {
    thread_->stop();
    thread_.reset();
  }
  if (driver_->is_open()) driver_->close();
}

}  // namespace ae::controller
