// SPDX-License-Identifier: GPL-2.0-or-later
// BlinkStick vectors from devices.md §3.2 (all feature reports; frames in G,R,B order).
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::blinkstick {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

TEST(BlinkStickProtocol, SetColourReport1) {
  const std::array<std::uint8_t, 4> expected = {
      0x01,              // report id 1: LED 0 colour (§3.2)
      0xFF, 0x40, 0x00,  // R, G, B in normal values (the firmware inverts in mode 0)
  };
  EXPECT_THAT(encode(SetColour{{0xFF, 0x40, 0x00}}), BytesAre(expected));
}

TEST(BlinkStickProtocol, SetIndexedReport5) {
  const std::array<std::uint8_t, 6> expected = {
      0x05,              // report id 5: one LED, WS2812 mode (§3.2)
      0x00,              // channel 0
      0x07,              // LED index 7
      0x11, 0x22, 0x33,  // R, G, B (R,G,B order in report 5)
  };
  EXPECT_THAT(encode(SetIndexed{0, 7, {0x11, 0x22, 0x33}}), BytesAre(expected));
}

TEST(BlinkStickProtocol, SetModeReport4) {
  const std::array<std::uint8_t, 2> expected = {
      0x04,  // report id 4: mode (§3.2)
      0x02,  // 2 = WS2812
  };
  EXPECT_THAT(encode(SetMode{Mode::ws2812}), BytesAre(expected));
}

TEST(BlinkStickProtocol, NanoFrameUsesReport6InGrbOrder) {
  // Nano: 2 LEDs -> report 6 (8 LEDs), 1 + 1 + 3 * 8 = 26 bytes (§3.2)
  std::vector<std::uint8_t> expected = {
      0x06,              // report id 6: 8-LED frame
      0x00,              // channel 0
      0x20, 0x10, 0x30,  // LED 0 G, R, B  (colour R=10 G=20 B=30)
      0x00, 0xFF, 0x00,  // LED 1 G, R, B  (pure red)
  };
  expected.resize(26, 0x00);  // LEDs 2-7 off
  auto bytes = encode(SetFrame{0, {{0x10, 0x20, 0x30}, {0xFF, 0x00, 0x00}}});
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  EXPECT_THAT(*bytes, BytesAre(expected));
}

TEST(BlinkStickProtocol, FrameReportSizes) {
  // 06/07/08/09 = 8/16/32/64 LEDs = 26/50/98/194 bytes (§3.2)
  const std::array<std::pair<std::size_t, std::pair<std::uint8_t, std::size_t>>, 8> cases = {{
      {1, {0x06, 26}}, {8, {0x06, 26}}, {9, {0x07, 50}}, {16, {0x07, 50}},
      {17, {0x08, 98}}, {32, {0x08, 98}}, {33, {0x09, 194}}, {64, {0x09, 194}},
  }};
  for (const auto& [leds, want] : cases) {
    auto bytes = encode(SetFrame{0, std::vector<Rgb8>(leds, Rgb8{1, 2, 3})});
    ASSERT_TRUE(bytes.ok());
    EXPECT_EQ((*bytes)[0], want.first) << leds << " LEDs";
    EXPECT_EQ(bytes->size(), want.second) << leds << " LEDs";
  }
}

TEST(BlinkStickProtocol, FrameRejectsEmptyAndTooLong) {
  auto empty = encode(SetFrame{0, {}});
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message(), HasSubstr("0 LEDs, supported 1-64"));
  auto too_long = encode(SetFrame{0, std::vector<Rgb8>(65)});
  ASSERT_FALSE(too_long.ok());
  EXPECT_THAT(too_long.error().message(), HasSubstr("65 LEDs"));
}

TEST(BlinkStickProtocol, RoundTrips) {
  std::vector<Rgb8> flex(32);
  for (std::size_t i = 0; i < flex.size(); ++i) flex[i] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(2 * i), 7};
  const std::vector<Command> commands = {SetColour{{1, 2, 3}}, SetIndexed{2, 63, {4, 5, 6}}, SetMode{Mode::rgb_inverse},
                                         SetFrame{0, flex}};
  for (const Command& c : commands) {
    auto bytes = encode(c);
    ASSERT_TRUE(bytes.ok());
    auto back = decode_command(*bytes);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, c) << to_hex(*bytes);
  }
}

TEST(BlinkStickProtocol, DecodesReplies) {
  auto colour = decode_colour_reply(std::array<std::uint8_t, 4>{0x01, 0x0A, 0x0B, 0x0C});
  ASSERT_TRUE(colour.ok());
  EXPECT_EQ(*colour, (Rgb8{0x0A, 0x0B, 0x0C}));
  auto mode = decode_mode_reply(std::array<std::uint8_t, 2>{0x04, 0x01});
  ASSERT_TRUE(mode.ok());
  EXPECT_EQ(*mode, Mode::rgb_inverse);
  auto count = decode_led_count_reply(std::array<std::uint8_t, 2>{0x81, 0x20});
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 32);
}

TEST(BlinkStickProtocol, RejectsBadReports) {
  auto short_frame = decode_command(std::vector<std::uint8_t>(25, 0x06));
  ASSERT_FALSE(short_frame.ok());
  EXPECT_THAT(short_frame.error().message(), HasSubstr("expected 26 bytes, got 25"));
  auto unknown = decode_command(std::array<std::uint8_t, 3>{0x0A, 0, 0});
  ASSERT_FALSE(unknown.ok());
  EXPECT_THAT(unknown.error().message(), HasSubstr("unsupported report id 0a"));
  auto bad_mode = decode_mode_reply(std::array<std::uint8_t, 2>{0x04, 0x07});
  ASSERT_FALSE(bad_mode.ok());
  EXPECT_THAT(bad_mode.error().message(), HasSubstr("mode 7, expected 0-2"));
  auto wrong_id = decode_colour_reply(std::array<std::uint8_t, 4>{0x05, 0, 0, 0});
  ASSERT_FALSE(wrong_id.ok());
  EXPECT_THAT(wrong_id.error().message(), HasSubstr("wrong or missing report id 05"));
  EXPECT_FALSE(decode_command(std::span<const std::uint8_t>{}).ok());
}

TEST(BlinkStickProtocol, VariantFromSerialAndBcdDevice) {
  // major 1 BlinkStick, 2 Pro, 3 -> bcdDevice 0x200..0x203 (§3.2)
  EXPECT_EQ(variant_from("BS000123-1.0", 0x0100), Variant::original);
  EXPECT_EQ(variant_from("BS000123-2.1", 0x0100), Variant::pro);
  EXPECT_EQ(variant_from("BS000123-3.0", 0x0200), Variant::square);
  EXPECT_EQ(variant_from("BS000123-3.0", 0x0201), Variant::strip);
  EXPECT_EQ(variant_from("BS000123-3.0", 0x0202), Variant::nano);
  EXPECT_EQ(variant_from("BS000123-3.0", 0x0203), Variant::flex);
  EXPECT_EQ(variant_from("XX", 0x0203), Variant::unknown);
  EXPECT_EQ(led_count(Variant::flex), 32U);
  EXPECT_EQ(led_count(Variant::nano), 2U);
  EXPECT_EQ(led_count(Variant::strip), 8U);
}

}  // namespace
}  // namespace ae::fw::blinkstick
