// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/udmx/udmx_protocol.h"

#include <string>

namespace ae::fw::udmx {

Result<ControlRequest> encode(const ChannelRange& cmd) {
  if (cmd.values.empty()) return fail("failed to encode udmx channel range: no channels");
  if (cmd.start >= kUniverseSize || cmd.values.size() > std::size_t{kUniverseSize} - cmd.start)
    return fail("failed to encode udmx channel range: channels " + std::to_string(cmd.start) + ".." +
                std::to_string(cmd.start + cmd.values.size() - 1) + " run past channel 511");
  ControlRequest req;
  req.setup.request_type = kRequestType;
  req.setup.request = kSetChannelRange;
  req.setup.value = static_cast<std::uint16_t>(cmd.values.size());
  req.setup.index = cmd.start;
  req.data = cmd.values;
  return req;
}

Result<ChannelRange> decode(const ControlSetup& setup, std::span<const std::uint8_t> data) {
  if (setup.request_type != kRequestType)
    return fail("failed to decode udmx request: bmRequestType " + std::to_string(setup.request_type) +
                ", expected 64 (vendor, device, out)");
  if (setup.request != kSetChannelRange)
    return fail("failed to decode udmx request: bRequest " + std::to_string(setup.request) +
                ", expected 2 (set channel range)");
  if (setup.index >= kUniverseSize)
    return fail("failed to decode udmx request: first channel " + std::to_string(setup.index) + " above 511");
  if (setup.value == 0 || setup.value > kUniverseSize - setup.index)
    return fail("failed to decode udmx request: " + std::to_string(setup.value) + " channels from " +
                std::to_string(setup.index) + " do not fit in 512");
  if (data.size() < setup.value)
    return fail("failed to decode udmx request: " + std::to_string(data.size()) + " data bytes for " +
                std::to_string(setup.value) + " channels");
  return ChannelRange{setup.index, std::vector<std::uint8_t>(data.begin(), data.begin() + setup.value)};
}

}  // namespace ae::fw::udmx
