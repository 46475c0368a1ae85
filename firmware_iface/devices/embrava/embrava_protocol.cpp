// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/embrava/embrava_protocol.h"

#include <algorithm>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::embrava {

Buffer encode(const Command& c) {
  const auto flags = static_cast<std::uint8_t>((c.off ? 0x80 : 0) | (c.dim ? 0x40 : 0) | (c.flash ? 0x20 : 0) |
                                               ((static_cast<std::uint8_t>(c.speed) & 0x07) << 2));
  const auto music = static_cast<std::uint8_t>(((c.tune & 0x0F) << 4) | (c.play ? 0x08 : 0) | (c.repeat ? 0x04 : 0));
  const auto volume = static_cast<std::uint8_t>(((c.volume & 0x0F) << 4) | (c.mute ? 0x08 : 0));
  ByteWriter w{kBufferSize};
  w.u8(0x00).u8(c.colour.r).u8(c.colour.b).u8(c.colour.g);  // R, B, G on the wire
  w.u8(flags).u8(music).u8(volume).u8(kFooter0).u8(kFooter1);
  const Bytes b = w.take();
  Buffer out{};
  std::copy_n(b.begin(), kBufferSize, out.begin());
  return out;
}

Result<Command> decode_command(std::span<const std::uint8_t> buffer) {
  std::span<const std::uint8_t> r = buffer;
  if (r.size() == kBufferSize) {
    if (r[0] != 0x00) return fail("failed to decode embrava report: report id " + to_hex(r.first(1)) + ", expected 00");
    r = r.subspan(1);
  }
  if (r.size() != kBufferSize - 1)
    return fail("failed to decode embrava report: expected 8 or 9 bytes, got " + std::to_string(buffer.size()));
  if (r[6] != kFooter0 || r[7] != kFooter1)
    return fail("failed to decode embrava report: footer " + to_hex(r.subspan(6, 2)) + ", expected ff 22");
  const std::uint8_t flags = r[3];
  const std::uint8_t music = r[4];
  const std::uint8_t volume = r[5];
  if ((flags & 0x03) != 0 || (music & 0x03) != 0 || (volume & 0x07) != 0)
    return fail("failed to decode embrava report: reserved bits set in " + to_hex(r.subspan(3, 3)));
  const std::uint8_t speed = (flags >> 2) & 0x07;
  if (speed != 0 && speed != 1 && speed != 2 && speed != 4)
    return fail("failed to decode embrava report: flash speed " + std::to_string(speed) + ", expected 1, 2 or 4");
  Command c;
  c.colour = {r[0], r[2], r[1]};  // wire R, B, G
  c.off = (flags & 0x80) != 0;
  c.dim = (flags & 0x40) != 0;
  c.flash = (flags & 0x20) != 0;
  c.speed = static_cast<FlashSpeed>(speed);
  c.tune = music >> 4;
  c.play = (music & 0x08) != 0;
  c.repeat = (music & 0x04) != 0;
  c.volume = volume >> 4;
  c.mute = (volume & 0x08) != 0;
  return c;
}

}  // namespace ae::fw::embrava
