// SPDX-License-Identifier: GPL-2.0-or-later
// ThingM blink(1): feature reports, device fades, optional server-tickle watchdog.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/blink1/blink1_protocol.h"

namespace ae::controller {

namespace {

constexpr Millis kTickleUnit{10};  // blink1_protocol.h: times go on the wire in 10 ms units

// ---- blink(1): feature reports, device fades, optional server-tickle watchdog ----------------
class Blink1Driver final : public HidDriverBase {
 public:
  Blink1Driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt)
      : HidDriverBase{links, std::move(spec), caps(opt)}, opt_{opt} {}
  static Capabilities caps(const DriverOptions& opt) {
    Capabilities c;
    c.device_fade = true;
    c.max_device_fade = fw::blink1::kMaxTime;
    c.led_count = 2;
    c.readable = true;
    c.min_gap = Millis(10);
    // Re-tickle at half the watchdog timeout, so one late tick never trips it.
    c.keepalive = opt.blink1_tickle / 2;
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    if (Status s = check_device_fade(name(), capabilities(), f.fade); !s) return s;
    const fw::Rgb8 c = fw::to_rgb8(rgb_only(f.colour));
    if (f.fade.count() > 0) return link().send_feature(fw::blink1::encode(fw::blink1::FadeTo{c, f.fade, 0}));
    return link().send_feature(fw::blink1::encode(fw::blink1::SetNow{c}));
  }
  Status keep_alive() override {
    if (opt_.blink1_tickle.count() == 0) return ok();
    // The watchdog counts in 10 ms units up to kMaxTime: refuse what it cannot hold rather
    // than arm it with a clamped or zero (disarming) time.
    if (opt_.blink1_tickle < kTickleUnit || opt_.blink1_tickle > fw::blink1::kMaxTime)
      return fail(ErrorKind::invalid_input, "failed to arm the watchdog of " + name() + ": tickle " +
                                                std::to_string(opt_.blink1_tickle.count()) + " ms is not in " +
                                                std::to_string(kTickleUnit.count()) + "-" +
                                                std::to_string(fw::blink1::kMaxTime.count()) + " ms");
    if (!is_open()) return not_open();
    fw::blink1::ServerTickle t;
    t.enable = true;
    t.timeout = opt_.blink1_tickle;
    t.keep_state = opt_.blink1_keep_state;
    return link().send_feature(fw::blink1::encode(t));
  }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return not_open();
    AE_TRY(link().send_feature(fw::blink1::encode(fw::blink1::ReadColour{0})), "failed to read " + name());
    auto decoded = read_feature(fw::blink1::kReportId, fw::blink1::kReportSize, fw::blink1::decode_colour_reply);
    if (!decoded) return decoded.error();
    return fw::to_rgbw16(decoded->colour);
  }

 private:
  DriverOptions opt_;
};

}  // namespace

std::unique_ptr<Driver> make_blink1_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<Blink1Driver>(links, std::move(spec), opt);
}

}  // namespace ae::controller
