// SPDX-License-Identifier: GPL-2.0-or-later
// Agile Innovative BlinkStick: feature report 1 (one LED) or frames 6-9 (GRB), host fades.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"

namespace ae::controller {

namespace {

// ---- BlinkStick: feature report 1 (one LED) or frames 6-9 (GRB), host fades ------------------
class BlinkStickDriver final : public HidDriverBase {
 public:
  BlinkStickDriver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt)
      : HidDriverBase{links, std::move(spec), caps(opt)}, leds_{std::clamp(opt.blinkstick_leds, 1, 64)} {}
  static Capabilities caps(const DriverOptions& opt) {
    Capabilities c;
    c.colour_order = opt.blinkstick_leds > 1 ? "grb" : "rgb";
    c.led_count = std::clamp(opt.blinkstick_leds, 1, 64);
    c.readable = opt.blinkstick_leds <= 1;
    c.min_gap = Millis(20);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    const fw::Rgb8 c = fw::to_rgb8(rgb_only(f.colour));
    if (leds_ == 1) return link().send_feature(fw::blinkstick::encode(fw::blinkstick::SetColour{c}));
    fw::blinkstick::SetFrame frame;
    frame.leds.assign(std::size_t(leds_), c);
    auto bytes = fw::blinkstick::encode(frame);
    if (!bytes) return bytes.error().context("failed to write " + name());
    return link().send_feature(*bytes);
  }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return not_open();
    auto decoded = read_feature(fw::blinkstick::kReportColour, fw::blinkstick::kColourReportSize,
                                fw::blinkstick::decode_colour_reply);
    if (!decoded) return decoded.error();
    return fw::to_rgbw16(*decoded);
  }

 private:
  int leds_;
};

}  // namespace

std::unique_ptr<Driver> make_blinkstick_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<BlinkStickDriver>(links, std::move(spec), opt);
}

}  // namespace ae::controller
