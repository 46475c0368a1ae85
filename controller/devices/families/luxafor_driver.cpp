// SPDX-License-Identifier: GPL-2.0-or-later
// Luxafor Flag/Orb/Mute: output report without id, host fades.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"

namespace ae::controller {

namespace {

// ---- Luxafor: output report without id; its fade time has no documented unit, so host fades --
class LuxaforDriver final : public HidDriverBase {
 public:
  LuxaforDriver(LinkProvider& links, HidDriverSpec spec) : HidDriverBase{links, std::move(spec), caps()} {}
  static Capabilities caps() {
    Capabilities c;
    c.led_count = 6;
    c.min_gap = Millis(20);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    return link().send_output(fw::luxafor::encode(fw::luxafor::Static{fw::luxafor::kAllLeds, fw::to_rgb8(rgb_only(f.colour))}));
  }
};

}  // namespace

std::unique_ptr<Driver> make_luxafor_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<LuxaforDriver>(links, std::move(spec));
}

}  // namespace ae::controller
