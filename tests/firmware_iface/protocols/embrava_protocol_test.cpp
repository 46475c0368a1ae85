// SPDX-License-Identifier: GPL-2.0-or-later
// Embrava Blynclight vectors from devices.md §3.5: `00 R B G flags music vol FF 22`.
#include "firmware_iface/devices/embrava/embrava_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::embrava {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

TEST(EmbravaProtocol, ColourGoesOutInRbgOrder) {
  const std::array<std::uint8_t, 9> expected = {
      0x00,  // no report id (§3.5)
      0x11,  // R
      0x33,  // B (second!)
      0x22,  // G (third)
      0x00,  // flags: on, not dimmed, no flash
      0x00,  // music: none
      0x00,  // volume 0
      0xFF,  // constant footer
      0x22,  // constant footer
  };
  EXPECT_THAT(encode(Command{{0x11, 0x22, 0x33}}), BytesAre(expected));
}

TEST(EmbravaProtocol, FlagsMusicAndVolumeBits) {
  Command c;
  c.colour = {0, 0xFF, 0};
  c.dim = true;
  c.flash = true;
  c.speed = FlashSpeed::fast;
  c.tune = 3;
  c.play = true;
  c.repeat = true;
  c.volume = 9;
  c.mute = true;
  const std::array<std::uint8_t, 9> expected = {
      0x00,              // no report id
      0x00, 0x00, 0xFF,  // R, B, G
      0x70,              // dim 0x40 | flash 0x20 | speed 4 (fast) << 2 = 0x10
      0x3C,              // tune 3 << 4 | play 0x08 | repeat 0x04
      0x98,              // volume 9 << 4 | mute 0x08
      0xFF, 0x22,        // footer
  };
  EXPECT_THAT(encode(c), BytesAre(expected));
}

TEST(EmbravaProtocol, OffBit) {
  Command c;
  c.off = true;
  EXPECT_EQ(encode(c)[4], 0x80);  // flags bit 7 = off (§3.5)
}

TEST(EmbravaProtocol, RoundTrips) {
  Command c;
  c.colour = {1, 2, 3};
  c.speed = FlashSpeed::medium;
  c.flash = true;
  c.tune = 15;
  c.volume = 15;
  for (const Command& cmd : {Command{}, c, Command{{255, 255, 255}}}) {
    const Buffer b = encode(cmd);
    auto back = decode_command(b);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, cmd);
  }
}

TEST(EmbravaProtocol, RejectsBadFooterSpeedAndLength) {
  auto footer = decode_command(std::array<std::uint8_t, 9>{0x00, 1, 2, 3, 0, 0, 0, 0xFF, 0x23});
  ASSERT_FALSE(footer.ok());
  EXPECT_THAT(footer.error().message(), HasSubstr("footer ff 23, expected ff 22"));
  auto speed = decode_command(std::array<std::uint8_t, 9>{0x00, 1, 2, 3, 0x0C, 0, 0, 0xFF, 0x22});  // speed 3
  ASSERT_FALSE(speed.ok());
  EXPECT_THAT(speed.error().message(), HasSubstr("flash speed 3"));
  auto length = decode_command(std::array<std::uint8_t, 3>{0x00, 1, 2});
  ASSERT_FALSE(length.ok());
  EXPECT_THAT(length.error().message(), HasSubstr("expected 8 or 9 bytes, got 3"));
}

}  // namespace
}  // namespace ae::fw::embrava
