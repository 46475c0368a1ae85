// SPDX-License-Identifier: GPL-2.0-or-later
// A USB vendor/product pair, as the catalogue, the device model and the enumerators exchange
// them: a pure value beside the link interfaces.
#pragma once

#include <cstdint>
#include <string>

namespace ae {

struct UsbId {
  std::uint16_t vid = 0;
  std::uint16_t pid = 0;
  friend bool operator==(const UsbId&, const UsbId&) = default;
};

/// "27b8:01ed": lowercase hex, as lsusb and udev print it.
[[nodiscard]] inline std::string to_string(UsbId id) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(9, ':');
  for (int i = 0; i < 4; ++i) {
    out[std::size_t(3 - i)] = kDigits[(id.vid >> (4 * i)) & 0xF];
    out[std::size_t(8 - i)] = kDigits[(id.pid >> (4 * i)) & 0xF];
  }
  return out;
}

}  // namespace ae
