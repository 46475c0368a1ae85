// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/links/emulator_links.h"

#include <algorithm>
#include <utility>

namespace ae::sim {

namespace {

using controller::Opened;
using Presence = EmulatorLinks::Presence;

/// ok() while the device this link was opened on is still the one plugged in. Like an OS handle,
/// the link learns that the device is gone from the first call that fails with device_gone
/// (the Writer then reopens), not at the moment of the unplug.
class Handle {
 public:
  Handle(std::shared_ptr<const Presence> presence, std::string name)
      : presence_{std::move(presence)}, generation_{presence_->generation}, name_{std::move(name)} {}
  [[nodiscard]] Status check(const char* what) const {
    if (presence_->present && presence_->generation == generation_) return ok();
    return fail(ErrorKind::device_gone,
                std::string("failed to ") + what + " on " + name_ + ": device gone (unplugged)");
  }

 private:
  std::shared_ptr<const Presence> presence_;
  std::uint64_t generation_;
  std::string name_;
};

/// `call()` on the emulator, or device_gone when the link's device is gone.
template <typename Call>
auto guarded(const Handle& handle, const char* what, Call&& call) -> decltype(call()) {
  if (Status s = handle.check(what); !s) return s.error();
  return call();
}

class EmulatedHid final : public HidLink {
 public:
  EmulatedHid(HidLink& target, Handle handle) : target_{target}, handle_{std::move(handle)} {}
  Status send_feature(std::span<const std::uint8_t> report) override {
    return guarded(handle_, "send a feature report", [&] { return target_.send_feature(report); });
  }
  Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override {
    return guarded(handle_, "read a feature report", [&] { return target_.get_feature(id, size); });
  }
  Status send_output(std::span<const std::uint8_t> report) override {
    return guarded(handle_, "send an output report", [&] { return target_.send_output(report); });
  }
  Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) override {
    return guarded(handle_, "read an input report", [&] { return target_.read_input(size, timeout); });
  }

 private:
  HidLink& target_;
  Handle handle_;
};

class EmulatedUsb final : public UsbLink {
 public:
  EmulatedUsb(UsbLink& target, Handle handle) : target_{target}, handle_{std::move(handle)} {}
  Status control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) override {
    return guarded(handle_, "send a control transfer", [&] { return target_.control_out(setup, data); });
  }
  Result<Bytes> control_in(const ControlSetup& setup, std::uint16_t length) override {
    return guarded(handle_, "read a control transfer", [&] { return target_.control_in(setup, length); });
  }

 private:
  UsbLink& target_;
  Handle handle_;
};

class EmulatedModbus final : public ModbusLink {
 public:
  EmulatedModbus(ModbusLink& target, Handle handle) : target_{target}, handle_{std::move(handle)} {}
  Result<Registers> read_holding(std::uint16_t address, std::uint16_t count) override {
    return guarded(handle_, "read holding registers", [&] { return target_.read_holding(address, count); });
  }
  Result<Registers> read_input(std::uint16_t address, std::uint16_t count) override {
    return guarded(handle_, "read input registers", [&] { return target_.read_input(address, count); });
  }
  Result<Bits> read_coils(std::uint16_t address, std::uint16_t count) override {
    return guarded(handle_, "read coils", [&] { return target_.read_coils(address, count); });
  }
  Result<Bits> read_discrete_inputs(std::uint16_t address, std::uint16_t count) override {
    return guarded(handle_, "read discrete inputs", [&] { return target_.read_discrete_inputs(address, count); });
  }
  Status write_holding(std::uint16_t address, std::span<const std::uint16_t> values) override {
    return guarded(handle_, "write holding registers", [&] { return target_.write_holding(address, values); });
  }
  Status write_single(std::uint16_t address, std::uint16_t value) override {
    return guarded(handle_, "write a holding register", [&] { return target_.write_single(address, value); });
  }

 private:
  ModbusLink& target_;
  Handle handle_;
};

std::string describe_ids(const std::vector<UsbId>& ids, const std::optional<std::string>& serial) {
  std::string text;
  for (const auto& id : ids) text += (text.empty() ? "" : ", ") + ae::to_string(id);
  if (text.empty()) text = "no usb ids";
  if (serial) text += ", serial " + *serial;
  return text;
}

std::string describe(const ModbusEndpoint& e) {
  const std::string where =
      e.kind == ModbusEndpoint::Kind::tcp ? "tcp " + e.host + ":" + std::to_string(e.port) : "rtu " + e.device;
  return where + " unit " + std::to_string(e.unit);
}

bool same_place(const ModbusEndpoint& a, const ModbusEndpoint& b) {
  if (a.kind != b.kind || a.unit != b.unit) return false;
  return a.kind == ModbusEndpoint::Kind::tcp ? (a.host == b.host && a.port == b.port) : a.device == b.device;
}

/// A new link on `target`, alive while the device stays plugged in.
template <typename Wrapper, typename Link>
Opened<Link> open_link(Link& target, const std::shared_ptr<Presence>& presence, const std::string& name) {
  return std::make_unique<Wrapper>(target, Handle{presence, name});
}

Error not_plugged(const std::string& name, const std::string& what) {
  return fail(ErrorKind::not_found, "failed to open " + name + ": no emulated " + what + " plugged in");
}

}  // namespace

void EmulatorLinks::add_hid(UsbId id, std::optional<std::string> serial, HidLink& link, EmulatedDevice& device) {
  Entry e;
  e.kind = Entry::Kind::hid;
  e.id = id;
  e.serial = std::move(serial);
  e.hid = &link;
  e.device = &device;
  entries_.push_back(std::move(e));
}

void EmulatorLinks::add_usb(UsbId id, std::optional<std::string> serial, UsbLink& link, EmulatedDevice& device) {
  Entry e;
  e.kind = Entry::Kind::usb;
  e.id = id;
  e.serial = std::move(serial);
  e.usb = &link;
  e.device = &device;
  entries_.push_back(std::move(e));
}

void EmulatorLinks::add_modbus(const ModbusEndpoint& endpoint, ModbusDevice& device) {
  Entry e;
  e.kind = Entry::Kind::modbus;
  e.endpoint = endpoint;
  e.modbus = &device;
  e.device = &device;
  entries_.push_back(std::move(e));
}

EmulatorLinks::Entry* EmulatorLinks::entry_of(const EmulatedDevice& device) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.device == &device; });
  return it == entries_.end() ? nullptr : &*it;
}

void EmulatorLinks::unplug(EmulatedDevice& device) {
  if (Entry* e = entry_of(device)) {
    e->presence->present = false;
    ++e->presence->generation;
  }
  device.unplug();
}

void EmulatorLinks::replug(EmulatedDevice& device) {
  device.replug();
  if (Entry* e = entry_of(device)) e->presence->present = true;
}

EmulatorLinks::Entry* EmulatorLinks::find_usb(Entry::Kind kind, const std::vector<UsbId>& ids,
                                              const std::optional<std::string>& serial) {
  for (Entry& e : entries_) {
    if (e.kind != kind || !e.presence->present) continue;
    if (std::find(ids.begin(), ids.end(), e.id) == ids.end()) continue;
    if (serial && e.serial != serial) continue;
    return &e;
  }
  return nullptr;
}

Result<controller::Opened<HidLink>> EmulatorLinks::open_hid(const controller::HidTarget& target,
                                                            const std::string& name) {
  Entry* e = find_usb(Entry::Kind::hid, target.ids, target.serial);
  if (e == nullptr) return not_plugged(name, "hid device with " + describe_ids(target.ids, target.serial));
  ++opens_;
  return open_link<EmulatedHid>(*e->hid, e->presence, name);
}

Result<controller::Opened<UsbLink>> EmulatorLinks::open_usb(const controller::UsbTarget& target,
                                                            const std::string& name) {
  Entry* e = find_usb(Entry::Kind::usb, target.ids, target.serial);
  if (e == nullptr) return not_plugged(name, "usb device with " + describe_ids(target.ids, target.serial));
  ++opens_;
  return open_link<EmulatedUsb>(*e->usb, e->presence, name);
}

Result<controller::Opened<ModbusLink>> EmulatorLinks::open_modbus(const ModbusEndpoint& endpoint,
                                                                  const std::string& name) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) {
    return e.kind == Entry::Kind::modbus && e.presence->present && same_place(e.endpoint, endpoint);
  });
  if (it == entries_.end()) return not_plugged(name, "modbus unit at " + describe(endpoint));
  ++opens_;
  return open_link<EmulatedModbus>(*it->modbus, it->presence, name);
}

}  // namespace ae::sim
