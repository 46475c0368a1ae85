// SPDX-License-Identifier: GPL-2.0-or-later
// Kuando Busylight: 64-byte output report, percent, keep-alive every 10 s.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"

namespace ae::controller {

namespace {

// ---- Kuando: 64-byte output report, percent, keep-alive every 10 s ---------------------------
class KuandoDriver final : public HidDriverBase {
 public:
  KuandoDriver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt)
      : HidDriverBase{links, std::move(spec), caps()},
        keepalive_s_{std::min<std::uint8_t>(opt.kuando_keepalive_s, fw::kuando::kMaxKeepAliveSeconds)} {}
  static Capabilities caps() {
    Capabilities c;
    c.channel_max = fw::kuando::kMaxPercent;
    c.keepalive = Millis(10000);  // shorter than the 15 s keep-alive: no uncommanded flash
    c.min_gap = Millis(20);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    const fw::Rgb8 percent = fw::to_rgb8(rgb_only(f.colour), fw::kuando::kMaxPercent);
    return link().send_output(fw::kuando::encode(fw::kuando::steady_colour(percent)));
  }
  Status keep_alive() override {
    if (!is_open()) return not_open();
    return link().send_output(fw::kuando::encode(fw::kuando::keep_alive(keepalive_s_)));
  }

 private:
  std::uint8_t keepalive_s_;
};

}  // namespace

std::unique_ptr<Driver> make_kuando_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<KuandoDriver>(links, std::move(spec), opt);
}

}  // namespace ae::controller
