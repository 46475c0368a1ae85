// SPDX-License-Identifier: GPL-2.0-or-later
// Embrava Blynclight (address family "blynclight"): output report, R B G order.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/embrava/embrava_protocol.h"

namespace ae::controller {

namespace {

// ---- Embrava Blynclight: output report, R B G order ------------------------------------------
class EmbravaDriver final : public HidDriverBase {
 public:
  EmbravaDriver(LinkProvider& links, HidDriverSpec spec) : HidDriverBase{links, std::move(spec), caps()} {}
  static Capabilities caps() {
    Capabilities c;
    c.colour_order = "rbg";
    c.min_gap = Millis(20);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    fw::embrava::Command cmd;
    cmd.colour = fw::to_rgb8(rgb_only(f.colour));
    return link().send_output(fw::embrava::encode(cmd));
  }
};

}  // namespace

std::unique_ptr<Driver> make_embrava_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<EmbravaDriver>(links, std::move(spec));
}

}  // namespace ae::controller
