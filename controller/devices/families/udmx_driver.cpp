// SPDX-License-Identifier: GPL-2.0-or-later
// Anyma uDMX: one control transfer sets R, G, B; resent every 800 ms (DMX loss after 1 s).
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/drivers.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"

namespace ae::controller {

namespace {

// ---- uDMX: one control transfer sets R, G, B; resent every 800 ms (DMX loss after 1 s) -------
class UdmxDriver final : public Driver {
 public:
  UdmxDriver(LinkProvider& links, std::string name, UsbTarget target, int channel)
      : links_{links}, name_{std::move(name)}, target_{std::move(target)}, channel_{channel} {
    caps_.refresh = Millis(800);
    caps_.min_gap = Millis(25);  // QLC+ #562: a uDMX needs a gap between frames
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    return slot_.reopen(links_.open_usb(target_, name_));
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status write(const Frame& f) override {
    if (!is_open()) return fail("failed to write " + name_ + ": not open");
    const fw::Rgb8 c = fw::to_rgb8(fw::fold_white(f.colour));
    auto request = fw::udmx::encode(fw::udmx::ChannelRange{std::uint16_t(channel_ - 1), {c.r, c.g, c.b}});
    if (!request) return request.error().context("failed to write " + name_);
    return slot_.link().control_out(request->setup, request->data);
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override { return fail("failed to read " + name_ + ": a uDMX cannot report levels"); }

 private:
  LinkProvider& links_;
  std::string name_;
  UsbTarget target_;
  int channel_;
  Capabilities caps_;
  LinkSlot<UsbLink> slot_;
};

}  // namespace

std::unique_ptr<Driver> make_udmx_driver(LinkProvider& links, std::string name, UsbTarget target, int channel) {
  return std::make_unique<UdmxDriver>(links, std::move(name), std::move(target), channel);
}

}  // namespace ae::controller
