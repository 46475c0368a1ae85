// SPDX-License-Identifier: GPL-2.0-or-later
// A Modbus dimmer described by a register map (configs/devices/NAME.toml), TCP or RTU.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/drivers.h"
#include "firmware_iface/modbus_map.h"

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
    if (Status s = check_device_fade(name_, caps_, f.fade); !s) return s;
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

}  // namespace

std::unique_ptr<Driver> make_modbus_map_driver(LinkProvider& links, std::string name, ModbusEndpoint endpoint,
                                               fw::modbus::ModbusMap map, DriverOptions opt) {
  return std::make_unique<ModbusMapDriver>(links, std::move(name), std::move(endpoint), std::move(map), opt);
}

}  // namespace ae::controller
