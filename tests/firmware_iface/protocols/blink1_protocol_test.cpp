// SPDX-License-Identifier: GPL-2.0-or-later
// blink(1) vectors from devices.md §3.1 (feature report id 1, 9-byte hidapi buffer).
#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/core/bytes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::blink1 {
namespace {

using namespace std::chrono_literals;
using ae::test::BytesAre;

TEST(Blink1Protocol, FadeToWhiteInFiveSeconds) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,              // report id (devices.md §3.1)
      0x63,              // 'c' = fade to RGB
      0xFF, 0xFF, 0xFF,  // R, G, B
      0x01, 0xF4,        // 5000 ms / 10 = 500 = 0x01F4 (the vendor example's 0x01FF is 5.11 s, §3.1 erratum)
      0x00,              // n = 0: all LEDs
      0x00,              // spare
  };
  EXPECT_THAT(encode(FadeTo{{255, 255, 255}, 5000ms}), BytesAre(expected));
}

TEST(Blink1Protocol, FadeToOneLedRoundsDownTo10ms) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,              // report id (§3.1)
      0x63,              // 'c'
      0x12, 0x34, 0x56,  // R, G, B
      0x00, 0x0C,        // 129 ms -> T = 12 (ms / 10, rounded down)
      0x02,              // n = 2: second LED (mk2+)
      0x00,              // spare
  };
  EXPECT_THAT(encode(FadeTo{{0x12, 0x34, 0x56}, 129ms, 2}), BytesAre(expected));
}

TEST(Blink1Protocol, FadeTimeClampsAt655350ms) {
  const Report r = encode(FadeTo{{1, 2, 3}, 700s});
  EXPECT_EQ(r[5], 0xFF);  // Th: max 655.35 s (§3.1)
  EXPECT_EQ(r[6], 0xFF);  // Tl
}

TEST(Blink1Protocol, SetRgbNow) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,              // report id (§3.1)
      0x6E,              // 'n' = set RGB now
      0xFF, 0x00, 0x80,  // R, G, B
      0x00, 0x00, 0x00,  // unused arguments
      0x00,              // spare
  };
  EXPECT_THAT(encode(SetNow{{0xFF, 0x00, 0x80}}), BytesAre(expected));
}

TEST(Blink1Protocol, ReadRgb) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,                    // report id (§3.1)
      0x72,                    // 'r' = read RGB (mk2+)
      0x00, 0x00, 0x00, 0x00, 0x00,  // unused
      0x01,                    // n = LED 1
      0x00,                    // spare
  };
  EXPECT_THAT(encode(ReadColour{1}), BytesAre(expected));
}

TEST(Blink1Protocol, ServerTickleArms30sWatchdogKeepingState) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,        // report id (§3.1)
      0x44,        // 'D' = server tickle
      0x01,        // on
      0x0B, 0xB8,  // 30000 ms / 10 = 3000 = 0x0BB8
      0x01,        // st = 1: keep state (mk2)
      0x00,        // sp: start position
      0x0B,        // ep: end position 11
      0x00,        // spare
  };
  EXPECT_THAT(encode(ServerTickle{true, 30s, true, 0, 11}), BytesAre(expected));
}

TEST(Blink1Protocol, ServerTickleOff) {
  const std::array<std::uint8_t, 9> expected = {
      0x01, 0x44,  // report id, 'D' (§3.1)
      0x00,        // off
      0x00, 0x00,  // no timeout
      0x00, 0x00, 0x00,
      0x00,        // spare
  };
  EXPECT_THAT(encode(ServerTickle{false, 0ms}), BytesAre(expected));
}

TEST(Blink1Protocol, GetVersion) {
  const std::array<std::uint8_t, 9> expected = {
      0x01,  // report id (§3.1)
      0x76,  // 'v' = version
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
  };
  EXPECT_THAT(encode(GetVersion{}), BytesAre(expected));
}

TEST(Blink1Protocol, DecodesColourReply) {
  // reply `01 72 R G B Th Tl n` (§3.1)
  const std::array<std::uint8_t, 9> reply = {0x01, 0x72, 0x10, 0x20, 0x30, 0x00, 0x32, 0x01, 0x00};
  auto r = decode_colour_reply(reply);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->colour, (Rgb8{0x10, 0x20, 0x30}));
  EXPECT_EQ(r->time, 500ms);  // 0x0032 = 50 x 10 ms
  EXPECT_EQ(r->led, 1);
}

TEST(Blink1Protocol, DecodesVersion204) {
  // version = (b[3] - '0') * 100 + (b[4] - '0') (§3.1)
  const std::array<std::uint8_t, 9> reply = {0x01, 0x76, 0x00, '2', '4', 0x00, 0x00, 0x00, 0x00};
  auto v = decode_version_reply(reply);
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(*v, 204);
  EXPECT_THAT(encode_version_reply(2, 4), BytesAre(reply));
}

TEST(Blink1Protocol, RejectsShortWrongIdWrongCommandAndBadDigits) {
  const std::array<std::uint8_t, 4> short_reply = {0x01, 0x72, 0x00, 0x00};
  auto a = decode_colour_reply(short_reply);
  ASSERT_FALSE(a.ok());
  EXPECT_THAT(a.error().message(), ::testing::HasSubstr("expected 8 or 9 bytes, got 4"));

  const std::array<std::uint8_t, 9> wrong_id = {0x02, 0x72, 0, 0, 0, 0, 0, 0, 0};
  auto b = decode_colour_reply(wrong_id);
  ASSERT_FALSE(b.ok());
  EXPECT_THAT(b.error().message(), ::testing::HasSubstr("report id 02"));

  const std::array<std::uint8_t, 9> wrong_cmd = {0x01, 0x76, 0, 0, 0, 0, 0, 0, 0};
  auto c = decode_colour_reply(wrong_cmd);
  ASSERT_FALSE(c.ok());
  EXPECT_THAT(c.error().message(), ::testing::HasSubstr("command 76, expected 72"));

  const std::array<std::uint8_t, 9> bad_digits = {0x01, 0x76, 0x00, 'x', '4', 0, 0, 0, 0};
  auto d = decode_version_reply(bad_digits);
  ASSERT_FALSE(d.ok());
  EXPECT_THAT(d.error().message(), ::testing::HasSubstr("two ASCII digits"));

  const std::array<std::uint8_t, 9> bootloader = {0x01, 0x47, 0x6F, 0x42, 0x6F, 0x6F, 0x74, 0x00, 0x00};
  auto e = decode_command(bootloader);
  ASSERT_FALSE(e.ok());
  EXPECT_THAT(e.error().message(), ::testing::HasSubstr("unsupported command byte 47"));
}

TEST(Blink1Protocol, CommandsRoundTrip) {
  const std::vector<Command> commands = {
      FadeTo{{1, 2, 3}, 650ms, 0}, FadeTo{{255, 0, 255}, 655350ms, 2}, SetNow{{9, 8, 7}},
      ReadColour{2},         ServerTickle{true, 61990ms, true, 3, 7},  ServerTickle{false, 0ms, false, 0, 0},
      GetVersion{}};
  for (const Command& c : commands) {
    const Report bytes = encode(c);
    auto back = decode_command(bytes);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, c) << to_hex(bytes);
    // The 8-byte form (hidapi without the spare byte) decodes the same.
    auto back8 = decode_command(std::span(bytes).first(8));
    ASSERT_TRUE(back8.ok());
    EXPECT_EQ(*back8, c);
  }
}

TEST(Blink1Protocol, ColourReplyRoundTrip) {
  const ColourReply reply{{0xAB, 0xCD, 0xEF}, 1230ms, 1};
  auto back = decode_colour_reply(encode_colour_reply(reply));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, reply);
}

TEST(Blink1Protocol, GenerationFromSerial) {
  EXPECT_EQ(generation_from_serial("2000ab12"), 2);
  EXPECT_EQ(generation_from_serial("3abcdef0"), 3);
  EXPECT_EQ(generation_from_serial("4abcdef0"), 4);
  EXPECT_EQ(generation_from_serial("1234"), 1);
  EXPECT_EQ(generation_from_serial(""), 1);
}

}  // namespace
}  // namespace ae::fw::blink1
