// SPDX-License-Identifier: GPL-2.0-or-later
// Luxafor vectors from devices.md §3.3 (output report, no id: hidapi buffer = 00 + 8 bytes).
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::luxafor {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

TEST(LuxaforProtocol, StaticAllLeds) {
  const std::array<std::uint8_t, 9> expected = {
      0x00,              // no report id (§3.3)
      0x01,              // mode 1 = static
      0xFF,              // LED selector FF = all
      0x00, 0x80, 0xFF,  // R, G, B
      0x00, 0x00, 0x00,  // unused (OpenRGB's 100 in byte 6 is ignored)
  };
  EXPECT_THAT(encode(Static{kAllLeds, {0x00, 0x80, 0xFF}}), BytesAre(expected));
}

TEST(LuxaforProtocol, FadeFrontLeds) {
  const std::array<std::uint8_t, 9> expected = {
      0x00,              // no report id (§3.3)
      0x02,              // mode 2 = fade
      0x42,              // LED selector 42 = front
      0xFF, 0x00, 0x00,  // R, G, B
      0x14,              // time (device units)
      0x00, 0x00,        // unused
  };
  EXPECT_THAT(encode(Fade{kFrontLeds, {0xFF, 0x00, 0x00}, 0x14}), BytesAre(expected));
}

TEST(LuxaforProtocol, RoundTripsAndAcceptsBareReport) {
  const std::vector<Command> commands = {Static{3, {1, 2, 3}}, Static{kBackLeds, {0, 0, 0}}, Fade{kAllLeds, {9, 9, 9}, 255}};
  for (const Command& c : commands) {
    const Buffer b = encode(c);
    auto back = decode_command(b);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, c);
    auto bare = decode_command(std::span(b).subspan(1));
    ASSERT_TRUE(bare.ok());
    EXPECT_EQ(*bare, c);
  }
}

TEST(LuxaforProtocol, StaticIgnoresByte6LikeOpenRgb) {
  const std::array<std::uint8_t, 9> openrgb = {0x00, 0x01, 0xFF, 1, 2, 3, 100, 0x00, 0x00};
  auto c = decode_command(openrgb);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(*c, (Command{Static{kAllLeds, {1, 2, 3}}}));
}

TEST(LuxaforProtocol, RejectsBadInput) {
  auto strobe = decode_command(std::array<std::uint8_t, 9>{0x00, 0x03, 0xFF, 1, 2, 3, 4, 0, 5});
  ASSERT_FALSE(strobe.ok());
  EXPECT_THAT(strobe.error().message(), HasSubstr("unsupported mode 03"));
  auto led = decode_command(std::array<std::uint8_t, 9>{0x00, 0x01, 0x07, 1, 2, 3, 0, 0, 0});
  ASSERT_FALSE(led.ok());
  EXPECT_THAT(led.error().message(), HasSubstr("bad led selector 07"));
  auto short_buf = decode_command(std::array<std::uint8_t, 5>{0x00, 0x01, 0xFF, 1, 2});
  ASSERT_FALSE(short_buf.ok());
  EXPECT_THAT(short_buf.error().message(), HasSubstr("expected 8 or 9 bytes, got 5"));
  auto id = decode_command(std::array<std::uint8_t, 9>{0x01, 0x01, 0xFF, 1, 2, 3, 0, 0, 0});
  ASSERT_FALSE(id.ok());
  EXPECT_THAT(id.error().message(), HasSubstr("report id 01"));
}

TEST(LuxaforProtocol, ModelFromProductStringLastWord) {
  EXPECT_EQ(model_from_product("LUXAFOR FLAG"), Model::flag);
  EXPECT_EQ(model_from_product("Luxafor Orb "), Model::orb);
  EXPECT_EQ(model_from_product("LUXAFOR MUTE"), Model::mute);
  EXPECT_EQ(model_from_product("LUXAFOR BLUETOOTH"), Model::bluetooth);
  EXPECT_EQ(model_from_product("something"), Model::unknown);
}

}  // namespace
}  // namespace ae::fw::luxafor
