// SPDX-License-Identifier: GPL-2.0-or-later
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "firmware_iface/core/bytes.h"

namespace ae::fw::luxafor {
namespace {

Buffer finish(ByteWriter& w) {
  const Bytes b = w.take();
  Buffer out{};
  std::copy_n(b.begin(), kBufferSize, out.begin());
  return out;
}

}  // namespace

Buffer encode(const Static& cmd) {
  ByteWriter w{kBufferSize};
  w.u8(0x00).u8(kModeStatic).u8(cmd.led).u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b);
  return finish(w);
}

Buffer encode(const Fade& cmd) {
  ByteWriter w{kBufferSize};
  w.u8(0x00).u8(kModeFade).u8(cmd.led).u8(cmd.colour.r).u8(cmd.colour.g).u8(cmd.colour.b).u8(cmd.time);
  return finish(w);
}

Buffer encode(const Command& cmd) {
  return std::visit([](const auto& c) { return encode(c); }, cmd);
}

bool valid_led(std::uint8_t led) {
  return led == kAllLeds || led == kBackLeds || led == kFrontLeds || (led >= 1 && led <= 6);
}

Result<Command> decode_command(std::span<const std::uint8_t> buffer) {
  std::span<const std::uint8_t> r = buffer;
  if (r.size() == kBufferSize) {
    if (r[0] != 0x00)
      return fail("failed to decode luxafor report: report id " + to_hex(r.first(1)) + ", expected 00");
    r = r.subspan(1);
  }
  if (r.size() != kBufferSize - 1)
    return fail("failed to decode luxafor report: expected 8 or 9 bytes, got " + std::to_string(buffer.size()));
  if (!valid_led(r[1])) return fail("failed to decode luxafor report: bad led selector " + to_hex(r.subspan(1, 1)));
  const Rgb8 colour{r[2], r[3], r[4]};
  const auto zero_from = [&](std::size_t i) { return std::all_of(r.begin() + static_cast<std::ptrdiff_t>(i), r.end(), [](std::uint8_t b) { return b == 0; }); };
  switch (r[0]) {
    case kModeStatic:
      // Byte 6 of the hidapi buffer (report byte 5) is ignored by the device; OpenRGB sends 100.
      if (r[6] != 0 || r[7] != 0) return fail("failed to decode luxafor static report: bytes 7-8 must be 00");
      return Command{Static{r[1], colour}};
    case kModeFade:
      if (!zero_from(6)) return fail("failed to decode luxafor fade report: bytes 7-8 must be 00");
      return Command{Fade{r[1], colour, r[5]}};
    default:
      return fail("failed to decode luxafor report: unsupported mode " + to_hex(r.first(1)));
  }
}

Model model_from_product(std::string_view product) {
  while (!product.empty() && std::isspace(static_cast<unsigned char>(product.back()))) product.remove_suffix(1);
  const auto space = product.find_last_of(' ');
  std::string last(space == std::string_view::npos ? product : product.substr(space + 1));
  std::transform(last.begin(), last.end(), last.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (last == "flag") return Model::flag;
  if (last == "orb") return Model::orb;
  if (last == "mute") return Model::mute;
  if (last == "bluetooth") return Model::bluetooth;
  return Model::unknown;
}

}  // namespace ae::fw::luxafor
