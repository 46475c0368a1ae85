// SPDX-License-Identifier: GPL-2.0-or-later
// A USB vendor/product pair, as the catalogue and the enumerators exchange them.
#pragma once

#include <cstdint>
#include <string>

namespace ae::controller {

struct UsbId {
  std::uint16_t vid = 0;
  std::uint16_t pid = 0;
  friend bool operator==(const UsbId&, const UsbId&) = default;
};

/// "27b8:01ed": lowercase hex, as lsusb and udev print it.
[[nodiscard]] std::string to_string(UsbId id);

}  // namespace ae::controller
