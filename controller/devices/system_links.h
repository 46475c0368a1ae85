// SPDX-License-Identifier: GPL-2.0-or-later
// LinkProvider over the real transports: hidapi, libusb (one shared context) and libmodbus.
#pragma once

#include <chrono>
#include <memory>

#include "controller/devices/links.h"
#include "controller/transport/libusb_link.h"

namespace ae::controller {

class SystemLinks final : public LinkProvider {
 public:
  [[nodiscard]] Result<Opened<HidLink>> open_hid(const HidTarget& target, const std::string& name) override;
  [[nodiscard]] Result<Opened<UsbLink>> open_usb(const UsbTarget& target, const std::string& name) override;
  [[nodiscard]] Result<Opened<ModbusLink>> open_modbus(const ModbusEndpoint& endpoint,
                                                       const std::string& name) override;
  /// Every SystemLinks of the process shares one universe buffer and client per olad universe.
  [[nodiscard]] Result<Opened<DmxLink>> open_ola(const OlaTarget& target, const std::string& name) override;

 private:
  std::shared_ptr<UsbContext> usb_;
};

}  // namespace ae::controller
