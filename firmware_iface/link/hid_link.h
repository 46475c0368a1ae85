// SPDX-License-Identifier: GPL-2.0-or-later
// The HID transport seam (house rule R1): it mirrors the OS primitive, not a device. hidapi
// implements it in controller/transport/, the emulators in sim/devices/.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>

#include "firmware_iface/core/bytes.h"

namespace ae {

class HidLink {
 public:
  virtual ~HidLink() = default;
  /// A feature report; byte 0 is the report id (0 for devices without numbered reports).
  [[nodiscard]] virtual Status send_feature(std::span<const std::uint8_t> report) = 0;
  /// Read feature report `id`; the reply starts with the report id, `size` bytes in all.
  [[nodiscard]] virtual Result<Bytes> get_feature(std::uint8_t id, std::size_t size) = 0;
  /// An output report (interrupt OUT or SET_REPORT output); byte 0 is the report id.
  [[nodiscard]] virtual Status send_output(std::span<const std::uint8_t> report) = 0;
  /// An input report, or an empty buffer when none arrived within `timeout`.
  [[nodiscard]] virtual Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds timeout) = 0;
};

}  // namespace ae
