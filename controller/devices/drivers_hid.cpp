// SPDX-License-Identifier: GPL-2.0-or-later
// HID drivers: encoder + HidLink, nothing else. Bytes come only from firmware_iface encoders.
#include <algorithm>

#include "controller/devices/drivers.h"
#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"
#include "firmware_iface/devices/delcom/delcom_protocol.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"
#include "firmware_iface/devices/embrava/embrava_protocol.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"

namespace ae::controller {

namespace {

/// The open/close/liveness part every HID driver shares.
class HidDriverBase : public Driver {
 public:
  HidDriverBase(LinkProvider& links, HidDriverSpec spec, Capabilities caps)
      : links_{links}, spec_{std::move(spec)}, caps_{std::move(caps)} {}
  const std::string& name() const override { return spec_.name; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    return slot_.reopen(links_.open_hid(spec_.target, spec_.name));
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override { return fail("failed to read " + spec_.name + ": the device cannot report its colour"); }

 protected:
  HidLink& link() { return slot_.link(); }
  [[nodiscard]] Error not_open() const { return fail("failed to write " + spec_.name + ": not open"); }
  /// RGB-only lamps show white as R+G+B.
  static fw::Rgbw16 rgb_only(fw::Rgbw16 c) { return fw::fold_white(c); }

 private:
  LinkProvider& links_;
  HidDriverSpec spec_;
  Capabilities caps_;
  LinkSlot<HidLink> slot_;
};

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
    const fw::Rgb8 c = fw::to_rgb8(rgb_only(f.colour));
    if (f.fade.count() > 0) return link().send_feature(fw::blink1::encode(fw::blink1::FadeTo{c, f.fade, 0}));
    return link().send_feature(fw::blink1::encode(fw::blink1::SetNow{c}));
  }
  Status keep_alive() override {
    if (opt_.blink1_tickle.count() == 0) return ok();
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
    auto reply = link().get_feature(fw::blink1::kReportId, fw::blink1::kReportSize);
    if (!reply) return reply.error().context("failed to read " + name());
    auto decoded = fw::blink1::decode_colour_reply(*reply);
    if (!decoded) return decoded.error().context("failed to read " + name());
    return fw::to_rgbw16(decoded->colour);
  }

 private:
  DriverOptions opt_;
};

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
    auto reply = link().get_feature(fw::blinkstick::kReportColour, fw::blinkstick::kColourReportSize);
    if (!reply) return reply.error().context("failed to read " + name());
    auto decoded = fw::blinkstick::decode_colour_reply(*reply);
    if (!decoded) return decoded.error().context("failed to read " + name());
    return fw::to_rgbw16(*decoded);
  }

 private:
  int leds_;
};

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

// ---- Edutainer lamp over HID: 16-bit RGBW, device fades, status readback ---------------------
class LampHidDriver final : public HidDriverBase {
 public:
  LampHidDriver(LinkProvider& links, HidDriverSpec spec) : HidDriverBase{links, std::move(spec), caps()} {}
  static Capabilities caps() {
    Capabilities c;
    c.channel_max = fw::kLevelMax;
    c.colour_order = "rgbw";
    c.has_white = true;
    c.device_fade = true;
    c.max_device_fade = fw::edutainer_lamp::kMaxFade;
    c.readable = true;
    c.min_gap = Millis(5);
    return c;
  }
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    const auto fade = std::min(f.fade, Millis(fw::edutainer_lamp::kMaxFade));
    return link().send_feature(fw::edutainer_lamp::encode(fw::edutainer_lamp::SetLevels{f.colour, fade}));
  }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return not_open();
    auto reply = link().get_feature(fw::edutainer_lamp::kReportStatus, fw::edutainer_lamp::kStatusSize);
    if (!reply) return reply.error().context("failed to read " + name());
    auto status = fw::edutainer_lamp::decode_status(*reply);
    if (!status) return status.error().context("failed to read " + name());
    return status->levels;
  }
};

}  // namespace

std::unique_ptr<Driver> make_blink1_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<Blink1Driver>(links, std::move(spec), opt);
}
std::unique_ptr<Driver> make_blinkstick_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<BlinkStickDriver>(links, std::move(spec), opt);
}
std::unique_ptr<Driver> make_luxafor_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<LuxaforDriver>(links, std::move(spec));
}
std::unique_ptr<Driver> make_kuando_driver(LinkProvider& links, HidDriverSpec spec, DriverOptions opt) {
  return std::make_unique<KuandoDriver>(links, std::move(spec), opt);
}
std::unique_ptr<Driver> make_embrava_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<EmbravaDriver>(links, std::move(spec));
}
std::unique_ptr<Driver> make_delcom_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<DelcomDriver>(links, std::move(spec));
}
std::unique_ptr<Driver> make_lamp_hid_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<LampHidDriver>(links, std::move(spec));
}

}  // namespace ae::controller
