// SPDX-License-Identifier: GPL-2.0-or-later
// The DMX universe seam: a light owns a few channels of a 512-slot universe that other lights
// share. olad (controller/transport/ola_link.h) takes a whole universe per client, so the link
// keeps the universe's slots and sends all of them with every change.
#pragma once

#include <cstdint>
#include <span>

#include "firmware_iface/core/result.h"

namespace ae {

inline constexpr std::size_t kDmxSlots = 512;

class DmxLink {
 public:
  virtual ~DmxLink() = default;
  /// Set channels `first`..`first` + values.size() - 1 (1-based, within 1..512) of the universe
  /// and send the universe.
  [[nodiscard]] virtual Status set_channels(std::uint16_t first, std::span<const std::uint8_t> values) = 0;
};

}  // namespace ae
