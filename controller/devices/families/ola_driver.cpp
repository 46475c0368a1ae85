// SPDX-License-Identifier: GPL-2.0-or-later
// OLA: R, G, B into three channels of a universe of the local olad (controller/transport/ola_link.h),
// which drives the DMX/sACN/Art-Net nodes. 8-bit channels, no device fades (the Writer streams
// them), re-sent every second because DMX receivers treat silence as loss.
#include "controller/devices/drivers.h"

namespace ae::controller {

namespace {

class OlaDriver final : public Driver {
 public:
  OlaDriver(LinkProvider& links, std::string name, OlaTarget target, int channel)
      : links_{links}, name_{std::move(name)}, target_{target}, channel_{channel} {
    caps_.refresh = Millis(1000);
    caps_.min_gap = Millis(20);  // olad and the DMX line run at most ~44 frames a second
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override { return slot_.reopen(links_.open_ola(target_, name_)); }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status write(const Frame& f) override {
    if (!is_open()) return fail("failed to write " + name_ + ": not open");
    const fw::Rgb8 c = fw::to_rgb8(fw::fold_white(f.colour));
    const std::uint8_t rgb[3] = {c.r, c.g, c.b};
    return slot_.link().set_channels(static_cast<std::uint16_t>(channel_), rgb);
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override {
    return fail("failed to read " + name_ + ": DMX has no read-back (olad's /get_dmx shows what it sends)");
  }

 private:
  LinkProvider& links_;
  std::string name_;
  OlaTarget target_;
  int channel_;
  Capabilities caps_;
  LinkSlot<DmxLink> slot_;
};

}  // namespace

std::unique_ptr<Driver> make_ola_driver(LinkProvider& links, std::string name, OlaTarget target, int channel) {
  return std::make_unique<OlaDriver>(links, std::move(name), target, channel);
}

}  // namespace ae::controller
