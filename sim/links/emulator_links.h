// SPDX-License-Identifier: GPL-2.0-or-later
// A LinkProvider over the sim/devices emulators: the controller's drivers open an emulated
// blink(1), uDMX or Modbus dimmer exactly as they open the real one, in process, so a Light or
// Writer can be tested (and `sim:` lights can run) against a device that keeps state, fades and
// goes away. The emulators are not owned: they must outlive the provider and every link it opened.
// Layering: the top of sim/ (it knows controller/devices' LinkProvider; sim/devices does not).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/devices/links.h"
#include "sim/devices/fade.h"
#include "sim/devices/modbus_device.h"

namespace ae::sim {

class EmulatorLinks final : public controller::LinkProvider {
 public:
  /// Plug in a HID emulator with USB id `id` (and `serial`, matched when a target asks for one).
  void add_hid(UsbId id, std::optional<std::string> serial, HidLink& link, EmulatedDevice& device);
  template <typename Emulator>
  void add_hid(UsbId id, std::optional<std::string> serial, Emulator& emulator) {
    add_hid(id, std::move(serial), static_cast<HidLink&>(emulator), static_cast<EmulatedDevice&>(emulator));
  }
  /// Plug in a raw USB emulator (uDMX).
  void add_usb(UsbId id, std::optional<std::string> serial, UsbLink& link, EmulatedDevice& device);
  template <typename Emulator>
  void add_usb(UsbId id, std::optional<std::string> serial, Emulator& emulator) {
    add_usb(id, std::move(serial), static_cast<UsbLink&>(emulator), static_cast<EmulatedDevice&>(emulator));
  }
  /// An emulated Modbus unit reached at `endpoint`: TCP host + port, or the RTU device, and the
  /// unit id. Nothing listens anywhere: the link calls the emulator directly.
  void add_modbus(const ModbusEndpoint& endpoint, ModbusDevice& device);

  /// Make `device` vanish: the emulator is unplugged (dark), every call on a link opened on it
  /// fails with ErrorKind::device_gone from now on (also after a replug, like a stale OS handle;
  /// the link reports itself dead after its first failed call), and opens fail with
  /// ErrorKind::not_found until replug().
  void unplug(EmulatedDevice& device);
  /// Plug it back in: a power cycle (the emulator's replug()); opens find it again.
  void replug(EmulatedDevice& device);

  /// Successful opens so far.
  [[nodiscard]] int opens() const { return opens_; }

  [[nodiscard]] Result<controller::Opened<HidLink>> open_hid(const controller::HidTarget& target,
                                                             const std::string& name) override;
  [[nodiscard]] Result<controller::Opened<UsbLink>> open_usb(const controller::UsbTarget& target,
                                                             const std::string& name) override;
  [[nodiscard]] Result<controller::Opened<ModbusLink>> open_modbus(const ModbusEndpoint& endpoint,
                                                                   const std::string& name) override;

  /// Whether a device is plugged in and when it was last unplugged, shared with its links.
  struct Presence {
    bool present = true;
    std::uint64_t generation = 0;  // bumped by every unplug
  };

 private:
  struct Entry {
    enum class Kind { hid, usb, modbus } kind = Kind::hid;
    UsbId id{};
    std::optional<std::string> serial;
    ModbusEndpoint endpoint{};
    HidLink* hid = nullptr;
    UsbLink* usb = nullptr;
    ModbusLink* modbus = nullptr;
    EmulatedDevice* device = nullptr;
    std::shared_ptr<Presence> presence = std::make_shared<Presence>();
  };
  [[nodiscard]] Entry* find_usb(Entry::Kind kind, const std::vector<UsbId>& ids,
                                const std::optional<std::string>& serial);
  [[nodiscard]] Entry* entry_of(const EmulatedDevice& device);

  std::vector<Entry> entries_;
  int opens_ = 0;
};

}  // namespace ae::sim
