// SPDX-License-Identifier: GPL-2.0-or-later
// Modbus, uDMX and virtual drivers: encoder + link, nothing else.
#include <algorithm>

#include "controller/devices/drivers.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"

namespace ae::controller {

namespace {

// ---- Modbus register map ----------------------------------------------------------------------
class ModbusMapDriver final : public Driver {
 public:
  ModbusMapDriver(LinkProvider& links, std::string name, ModbusEndpoint endpoint, fw::modbus::ModbusMap map,
                  DriverOptions opt)
      : links_{links}, name_{std::move(name)}, endpoint_{std::move(endpoint)}, map_{std::move(map)}, opt_{opt} {
    caps_.channel_max = map_.scale;
    caps_.colour_order.clear();
    for (const auto& ch : map_.channels) {
      static constexpr char kNames[] = {'r', 'g', 'b', 'w'};
      caps_.colour_order.push_back(kNames[static_cast<int>(ch.channel)]);
      if (ch.channel == fw::modbus::Channel::w) caps_.has_white = true;
    }
    caps_.device_fade = map_.fade.has_value();
    if (map_.fade) caps_.max_device_fade = Millis(std::int64_t(map_.fade->max) * map_.fade->unit_ms);
    caps_.readable = true;
    caps_.min_gap = Millis(endpoint_.kind == ModbusEndpoint::Kind::rtu ? 20 : 2);
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    if (Status opened = slot_.reopen(links_.open_modbus(endpoint_, name_)); !opened.ok()) return opened;
    if (map_.signature && opt_.modbus_check_signature) {
      // A wrong unit id or product answers, but not with this signature: say so at open.
      auto regs = slot_.link().read_input(map_.signature->address, map_.signature->register_count());
      Status checked = regs ? fw::modbus::check_signature(*map_.signature, *regs) : Status{regs.error()};
      if (!checked) {
        slot_.close();
        return checked.error().context("failed to open " + name_ + " as " + map_.name);
      }
    }
    return ok();
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status write(const Frame& f) override {
    if (!is_open()) return fail("failed to write " + name_ + ": not open");
    const fw::Rgbw16 c = caps_.has_white ? f.colour : fw::fold_white(f.colour);
    for (const auto& w : fw::modbus::encode_colour(map_, c, f.fade)) {
      Status s = w.function == fw::modbus::WriteFunction::fc16 ? slot_.link().write_holding(w.address, w.values)
                                                                : slot_.link().write_single(w.address, w.values.at(0));
      if (!s) return s;
    }
    return ok();
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override {
    if (!is_open()) return fail("failed to read " + name_ + ": not open");
    const auto [first, count] = fw::modbus::colour_read_range(map_);
    auto regs = slot_.link().read_holding(first, count);
    if (!regs) return regs.error();
    auto c = fw::modbus::decode_colour(map_, first, *regs);
    if (!c) return c.error().context("failed to read " + name_);
    return *c;
  }

 private:
  LinkProvider& links_;
  std::string name_;
  ModbusEndpoint endpoint_;
  fw::modbus::ModbusMap map_;
  DriverOptions opt_;
  Capabilities caps_;
  LinkSlot<ModbusLink> slot_;
};

// ---- Edutainer lamp over Modbus ---------------------------------------------------------------
class LampModbusDriver final : public Driver {
 public:
  LampModbusDriver(LinkProvider& links, std::string name, ModbusEndpoint endpoint)
      : links_{links}, name_{std::move(name)}, endpoint_{std::move(endpoint)} {
    caps_.channel_max = fw::kLevelMax;
    caps_.colour_order = "rgbw";
    caps_.has_white = true;
    caps_.device_fade = true;
    caps_.max_device_fade = fw::edutainer_lamp::kMaxFade;
    caps_.readable = true;
    caps_.min_gap = Millis(endpoint_.kind == ModbusEndpoint::Kind::rtu ? 20 : 2);
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    return slot_.reopen(links_.open_modbus(endpoint_, name_));
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status write(const Frame& f) override {
    if (!is_open()) return fail("failed to write " + name_ + ": not open");
    const auto fade = std::min(f.fade, Millis(fw::edutainer_lamp::kMaxFade));
    const auto w = fw::edutainer_lamp::modbus_encode(fw::edutainer_lamp::SetLevels{f.colour, fade});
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

// ---- sim:NAME ----------------------------------------------------------------------------------
class SimDriver final : public Driver {
 public:
  explicit SimDriver(std::string name) : name_{std::move(name)} {
    caps_.channel_max = fw::kLevelMax;
    caps_.colour_order = "rgbw";
    caps_.has_white = true;
    caps_.device_fade = true;
    caps_.max_device_fade = Millis(3600000);
    caps_.readable = true;
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    open_ = true;
    return ok();
  }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  Status write(const Frame& f) override {
    colour_ = f.colour;
    return ok();
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override { return colour_; }

 private:
  std::string name_;
  Capabilities caps_;
  bool open_ = false;
  fw::Rgbw16 colour_{};
};

}  // namespace

std::unique_ptr<Driver> make_modbus_map_driver(LinkProvider& links, std::string name, ModbusEndpoint endpoint,
                                               fw::modbus::ModbusMap map, DriverOptions opt) {
  return std::make_unique<ModbusMapDriver>(links, std::move(name), std::move(endpoint), std::move(map), opt);
}
std::unique_ptr<Driver> make_lamp_modbus_driver(LinkProvider& links, std::string name, ModbusEndpoint endpoint) {
  return std::make_unique<LampModbusDriver>(links, std::move(name), std::move(endpoint));
}
std::unique_ptr<Driver> make_udmx_driver(LinkProvider& links, std::string name, UsbTarget target, int channel) {
  return std::make_unique<UdmxDriver>(links, std::move(name), std::move(target), channel);
}
std::unique_ptr<Driver> make_sim_driver(std::string name) { return std::make_unique<SimDriver>(std::move(name)); }

}  // namespace ae::controller
