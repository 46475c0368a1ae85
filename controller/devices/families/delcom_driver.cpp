// SPDX-License-Identifier: GPL-2.0-or-later
// Delcom USB visual indicator: four feature reports per colour.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/delcom/delcom_protocol.h"

namespace ae::controller {

namespace {

// ---- Delcom: four feature reports per colour (PWM per pin, then the on/off pins) --------------
class DelcomDriver final : public HidDriverBase {
 public:
  DelcomDriver(LinkProvider& links, HidDriverSpec spec) : HidDriverBase{links, std::move(spec), caps()} {}
  static Capabilities caps() {
    Capabilities c;
    c.channel_max = fw::delcom::kMaxPercent;
    c.colour_order = "pins";
    c.min_gap = Millis(20);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    const fw::Rgb8 percent = fw::to_rgb8(rgb_only(f.colour), fw::delcom::kMaxPercent);
    for (const auto& report : fw::delcom::colour_reports(percent)) AE_TRY(link().send_feature(report), "failed to write " + name());
    return ok();
  }
};

}  // namespace

std::unique_ptr<Driver> make_delcom_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<DelcomDriver>(links, std::move(spec));
}

}  // namespace ae::controller
