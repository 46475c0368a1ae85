// SPDX-License-Identifier: GPL-2.0-or-later
// The raw USB transport seam (house rule R1): control transfers, as uDMX and other vendor-class
// devices need. libusb implements it in controller/transport/, emulators in sim/devices/.
#pragma once

#include <cstdint>
#include <span>

#include "firmware_iface/core/bytes.h"

namespace ae {

/// The eight-byte SETUP packet of a control transfer, less wLength (the data size gives it).
struct ControlSetup {
  std::uint8_t request_type = 0;  // bmRequestType: direction | type | recipient
  std::uint8_t request = 0;       // bRequest
  std::uint16_t value = 0;        // wValue
  std::uint16_t index = 0;        // wIndex
  friend bool operator==(const ControlSetup&, const ControlSetup&) = default;
};

class UsbLink {
 public:
  virtual ~UsbLink() = default;
  /// Host-to-device control transfer with `data` as the data stage (may be empty).
  [[nodiscard]] virtual Status control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) = 0;
  /// Device-to-host control transfer reading up to `length` bytes.
  [[nodiscard]] virtual Result<Bytes> control_in(const ControlSetup& setup, std::uint16_t length) = 0;
};

}  // namespace ae
