// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/service/button_poller.h"

#include <condition_variable>
#include <mutex>

#include "daemon/service/log.h"

#if AE_HAVE_BUTTON
#include "controller/devices/button.h"
#endif

namespace ae::daemon {

#if AE_HAVE_BUTTON
struct ButtonPoller::Impl {
  struct Polled {
    std::size_t station;
    controller::Button button;
    bool down = false;
    bool failing = false;  // log a failing button once, not 20 times a second
  };
  std::vector<Polled> buttons;
  std::function<void(std::size_t)> on_press;
  std::chrono::milliseconds period;
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  std::thread thread;

  void run() {
    auto next = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex);
    while (!stop) {
      lock.unlock();
      for (auto& b : buttons) poll(b);
      lock.lock();
      next += period;
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // a slow device: skip, never catch up in a burst
      wake.wait_until(lock, next, [this] { return stop; });
    }
  }

  void poll(Polled& b) {
    auto state = b.button.poll();
    if (!state) {
      if (!b.failing) log_warning("button " + b.button.name() + ": " + state.error().message());
      b.failing = true;
      return;
    }
    if (b.failing) log_info("button " + b.button.name() + " answers again");
    b.failing = false;
    const bool fire = pressed_edge(b.down, *state);
    b.down = *state;
    if (fire) on_press(b.station);
  }
};

bool ButtonPoller::supported() { return true; }

Result<std::unique_ptr<ButtonPoller>> ButtonPoller::start(std::vector<ButtonSpec> specs,
                                                          controller::LinkProvider& links,
                                                          std::function<void(std::size_t)> on_press,
                                                          std::chrono::milliseconds period) {
  auto impl = std::make_unique<Impl>();
  impl->on_press = std::move(on_press);
  impl->period = period;
  for (auto& s : specs) {
    auto address = controller::parse_button_address(s.address);
    if (!address) return address.error();
    impl->buttons.push_back({s.station, controller::Button(std::move(*address), links)});
  }
  if (!impl->buttons.empty()) impl->thread = std::thread([p = impl.get()] { p->run(); });
  return std::unique_ptr<ButtonPoller>(new ButtonPoller(std::move(impl)));
}

ButtonPoller::~ButtonPoller() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->wake.notify_all();
  if (impl_->thread.joinable()) impl_->thread.join();
}
#else
// Built before controller::Button existed: a show with buttons still runs, without them.
struct ButtonPoller::Impl {};

bool ButtonPoller::supported() { return false; }

Result<std::unique_ptr<ButtonPoller>> ButtonPoller::start(std::vector<ButtonSpec> specs,
                                                          controller::LinkProvider& /*links*/,
                                                          std::function<void(std::size_t)> /*on_press*/,
                                                          std::chrono::milliseconds /*period*/) {
  if (!specs.empty())
    log_warning("this edutainerd was built without visitor buttons: " + specs.front().address + " is not polled");
  return std::unique_ptr<ButtonPoller>(new ButtonPoller(std::make_unique<Impl>()));
}

ButtonPoller::~ButtonPoller() = default;
#endif

ButtonPoller::ButtonPoller(std::unique_ptr<Impl> impl) : impl_{std::move(impl)} {}

}  // namespace ae::daemon
