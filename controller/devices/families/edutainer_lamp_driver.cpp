// SPDX-License-Identifier: GPL-2.0-or-later
// The Edutainer lamp, over USB HID (16-bit RGBW feature reports) and over Modbus (its own
// register set): device fades, status read-back.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/hid_driver_base.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"

namespace ae::controller {

namespace {

/// The lamp is the same light over either transport: 16-bit RGBW, its own fades, read-back.
Capabilities lamp_capabilities(Millis min_gap) {
  Capabilities c;
  c.channel_max = fw::kLevelMax;
  c.colour_order = "rgbw";
  c.has_white = true;
  c.device_fade = true;
  c.max_device_fade = fw::edutainer_lamp::kMaxFade;
  c.readable = true;
  c.min_gap = min_gap;
  return c;
}

// ---- Edutainer lamp over HID: 16-bit RGBW, device fades, status readback ---------------------
class LampHidDriver final : public HidDriverBase {
 public:
  LampHidDriver(LinkProvider& links, HidDriverSpec spec)
      : HidDriverBase{links, std::move(spec), lamp_capabilities(Millis(5))} {}
  Status write(const Frame& f) override {
    if (!is_open()) return not_open();
    if (Status s = check_device_fade(name(), capabilities(), f.fade); !s) return s;
    return link().send_feature(fw::edutainer_lamp::encode(fw::edutainer_lamp::SetLevels{f.colour, f.fade}));
  }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return not_open();
    auto status = read_feature(fw::edutainer_lamp::kReportStatus, fw::edutainer_lamp::kStatusSize,
                               fw::edutainer_lamp::decode_status);
    if (!status) return status.error();
    return status->levels;
  }
};

// ---- Edutainer lamp over Modbus ---------------------------------------------------------------
class LampModbusDriver final : public Driver {
 public:
  LampModbusDriver(LinkProvider& links, std::string name, ModbusEndpoint endpoint)
      : links_{links},
        name_{std::move(name)},
        endpoint_{std::move(endpoint)},
        caps_{lamp_capabilities(Millis(endpoint_.kind == ModbusEndpoint::Kind::rtu ? 20 : 2))} {}
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    return slot_.reopen(links_.open_modbus(endpoint_, name_));
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status write(const Frame& f) override {
    if (!is_open()) return fail("failed to write " + name_ + ": not open");
    if (Status s = check_device_fade(name_, caps_, f.fade); !s) return s;
    const auto w = fw::edutainer_lamp::modbus_encode(fw::edutainer_lamp::SetLevels{f.colour, f.fade});
    return slot_.link().write_holding(w.address, w.values);
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return fail("failed to read " + name_ + ": not open");
    auto regs = slot_.link().read_input(0, fw::edutainer_lamp::input::kCount);
    if (!regs) return regs.error();
    auto status = fw::edutainer_lamp::modbus_decode_status(*regs);
    if (!status) return status.error().context("failed to read " + name_);
    return status->levels;
  }

 private:
  LinkProvider& links_;
  std::string name_;
  ModbusEndpoint endpoint_;
  Capabilities caps_;
  LinkSlot<ModbusLink> slot_;
};

}  // namespace

std::unique_ptr<Driver> make_lamp_hid_driver(LinkProvider& links, HidDriverSpec spec) {
  return std::make_unique<LampHidDriver>(links, std::move(spec));
}
std::unique_ptr<Driver> make_lamp_modbus_driver(LinkProvider& links, std::string name, ModbusEndpoint endpoint) {
  return std::make_unique<LampModbusDriver>(links, std::move(name), std::move(endpoint));
}

}  // namespace ae::controller
