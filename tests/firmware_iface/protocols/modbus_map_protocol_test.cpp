// SPDX-License-Identifier: GPL-2.0-or-later
// Modbus register maps (devices.md §6.1): parsing, encode_colour and decode_colour. The maps are
// written inline here so each test shows the data it depends on.
#include "firmware_iface/modbus_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/config/devices/device_configs.h"

namespace ae::fw::modbus {
namespace {

using namespace std::chrono_literals;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr const char* kWirenBoard = R"(
name = "WB-MRGB"
driver = "modbus_rgb"
scale = 255
channels = { g = 0, r = 1, b = 2, w = 3 }
fade = { register = 13, unit_ms = 10, min = 2, max = 500 }
signature = { input_register = 200, text = "WBMRGB" }
)";

constexpr const char* kLedsc = R"(
name = "LEDSC"
driver = "modbus_rgb"
scale = 1000
channels = { r = 0, g = 1, b = 2, w = 3 }
fade = { register = 4, unit_ms = 1 }
latch = { register = 5, value = 1, arm = 0 }
)";

constexpr const char* kLamp = R"(
name = "lamp"
driver = "modbus_rgb"
scale = 65535
channels = { r = 0, g = 1, b = 2, w = 3 }
fade = { register = 4, unit_ms = 1 }
constants = [ { register = 5, value = 0 } ]
latch = { register = 6, value = 1, in_frame = true }
signature = { input_register = 100, text = "AELAMP", chars_per_register = 2 }
)";

ModbusMap load(const char* text) {
  auto m = config::parse_modbus_map(text, "test.toml");
  EXPECT_TRUE(m.ok()) << m.error().message();
  return m.ok() ? *m : ModbusMap{};
}

TEST(ModbusMap, ParsesWirenBoard) {
  const ModbusMap m = load(kWirenBoard);
  EXPECT_EQ(m.name, "WB-MRGB");
  EXPECT_EQ(m.unit, 1);  // default
  EXPECT_EQ(m.write, WriteFunction::fc16);
  ASSERT_EQ(m.channels.size(), 4U);
  EXPECT_EQ(m.channels[0], (ChannelRegister{Channel::g, 0}));
  EXPECT_EQ(m.channels[1], (ChannelRegister{Channel::r, 1}));
  ASSERT_TRUE(m.fade.has_value());
  EXPECT_EQ(*m.fade, (FadeRegister{13, 10, 2, 500}));
  ASSERT_TRUE(m.signature.has_value());
  EXPECT_EQ(m.signature->register_count(), 6);
}

TEST(ModbusMap, WirenBoardFadeFrameFirstThenGrbwFrame) {
  // devices.md §6.1: 0 G, 1 R, 2 B, 3 W (0-255); 13 = fade x 10 ms (range 2-500)
  const auto writes = encode_colour(load(kWirenBoard), {65535, 32896, 0, 0}, 1000ms);
  ASSERT_EQ(writes.size(), 2U);
  EXPECT_EQ(writes[0], (RegisterWrite{WriteFunction::fc16, 13, {100}}));  // 1000 ms / 10
  EXPECT_EQ(writes[1].address, 0);
  EXPECT_THAT(writes[1].values, ElementsAre(128,   // G: 32896 = 128 * 257
                                            255,   // R
                                            0,     // B exactly 0
                                            0));   // W
}

TEST(ModbusMap, FadeClampsToTheDeviceRange) {
  const ModbusMap m = load(kWirenBoard);
  EXPECT_EQ(fade_value(*m.fade, 0ms), 2);        // min 2 (20 ms)
  EXPECT_EQ(fade_value(*m.fade, 14ms), 2);
  EXPECT_EQ(fade_value(*m.fade, 25ms), 3);       // rounds to nearest: 2.5 -> 3
  EXPECT_EQ(fade_value(*m.fade, 60000ms), 500);  // max 500 (5 s)
}

TEST(ModbusMap, LedscArmsThenWritesThenGoesLive) {
  // devices.md §6.1: 0-3 R,G,B,W 0..PWM cycle; 4 transition ms; 5 live mode
  const auto writes = encode_colour(load(kLedsc), {65535, 0, 0, 32768}, 700ms);
  ASSERT_EQ(writes.size(), 3U);
  EXPECT_EQ(writes[0], (RegisterWrite{WriteFunction::fc16, 5, {0}}));  // live mode off (arm)
  EXPECT_EQ(writes[1].address, 0);
  EXPECT_THAT(writes[1].values, ElementsAre(1000, 0, 0, 500, 700));  // R G B W (of 1000), transition
  EXPECT_EQ(writes[2], (RegisterWrite{WriteFunction::fc16, 5, {1}}));  // enable: the colour applies
}

TEST(ModbusMap, EdutainerLampIsOneFrameWithCommit) {
  const auto writes = encode_colour(load(kLamp), {0xFFFF, 0x8000, 0, 0x0100}, 1500ms);
  ASSERT_EQ(writes.size(), 1U);
  EXPECT_EQ(writes[0].address, 0);
  // Same as edutainer-lamp.md §7: R G B W, fade, mode 0, commit 1
  EXPECT_THAT(writes[0].values, ElementsAre(0xFFFF, 0x8000, 0, 0x0100, 1500, 0, 1));
}

TEST(ModbusMap, Fc06WritesOneRegisterPerFrameInOrder) {
  std::string text = kLedsc;
  text += "write = \"fc06\"\n";
  const auto writes = encode_colour(load(text.c_str()), {65535, 65535, 65535, 65535}, 10ms);
  ASSERT_EQ(writes.size(), 7U);
  const std::vector<std::uint16_t> order = {5, 4, 0, 1, 2, 3, 5};  // arm, fade, R, G, B, W, live
  for (std::size_t i = 0; i < writes.size(); ++i) {
    EXPECT_EQ(writes[i].function, WriteFunction::fc06);
    EXPECT_EQ(writes[i].address, order[i]) << "write " << i;
    EXPECT_EQ(writes[i].values.size(), 1U);
  }
}

TEST(ModbusMap, DecodeColourRoundTrip) {
  const ModbusMap m = load(kWirenBoard);
  const auto [first, count] = colour_read_range(m);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(count, 4);
  auto c = decode_colour(m, first, std::vector<std::uint16_t>{128, 255, 0, 51});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(*c, (Rgbw16{65535, 32896, 0, 13107}));  // G first on the wire
  auto above = decode_colour(m, 0, std::vector<std::uint16_t>{256, 0, 0, 0});
  ASSERT_FALSE(above.ok());
  EXPECT_THAT(above.error().message(), HasSubstr("holds 256, above the scale 255"));
  auto missing = decode_colour(m, 0, std::vector<std::uint16_t>{1, 2});
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error().message(), HasSubstr("register 2 (b) not in the 2 registers read from 0"));
}

TEST(ModbusMap, Signatures) {
  const ModbusMap wb = load(kWirenBoard);
  EXPECT_THAT(encode_signature(*wb.signature), ElementsAre('W', 'B', 'M', 'R', 'G', 'B'));  // one char per register
  EXPECT_TRUE(check_signature(*wb.signature, encode_signature(*wb.signature)).ok());
  const ModbusMap lamp = load(kLamp);
  EXPECT_THAT(encode_signature(*lamp.signature), ElementsAre(0x4145, 0x4C41, 0x4D50));  // "AE" "LA" "MP"
  auto wrong = check_signature(*wb.signature, std::vector<std::uint16_t>{'W', 'B', 'M', 'X', 'G', 'B'});
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(wrong.error().message(), HasSubstr("read \"WBMXGB\", expected \"WBMRGB\""));
}

TEST(ModbusMap, OneBasedAddressesAreConverted) {
  auto m = config::parse_modbus_map(
      "name = \"x\"\ndriver = \"d\"\naddress_base = 1\nscale = 255\nchannels = { r = 1, g = 2, b = 3 }\n", "t.toml");
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->channels[0].address, 0);
  EXPECT_EQ(m->channels[2].address, 2);
  auto zero = config::parse_modbus_map("name = \"x\"\ndriver = \"d\"\naddress_base = 1\nscale = 255\nchannels = { r = 0 }\n",
                               "t.toml");
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().message(), HasSubstr("t.toml:5:18: channels.r: 0 is out of range: must be between 1 and 65536"));
}

TEST(ModbusMap, ErrorsNameFileLineAndColumn) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\ncolour = 1\n",
       "bad.toml:5:1: unknown key \"colour\""},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0, x = 1 }\n",
       "bad.toml:4:25: channels.x: unknown channel \"x\""},
      {"name = \"x\"\ndriver = \"d\"\nscale = 0\nchannels = { r = 0 }\n",
       "bad.toml:3:9: scale: 0 is out of range: must be between 1 and 65535"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0, g = 0 }\n", "register 0 is both channel r and channel g"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\nwrite = \"fc05\"\n",
       "bad.toml:5:9: write: write = \"fc05\""},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\n", "channels: missing (a table)"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 2.5\nchannels = { r = 0 }\n",
       "bad.toml:3:9: scale: expected a whole number between 1 and 65535"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\nfade = { register = 0, unit_ms = 1 }\n",
       "register 0 is both channel r and the fade register"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\nfade = { register = 1, unit_ms = 1, min = 9, max = 2 }\n",
       "bad.toml:5:"},
      {"name = \"x\"\ndriver = \"d\"\nscale = inf\nchannels = { r = 0 }\n", "bad.toml:3:9: scale: expected a whole number"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\nunit = 248\n", "bad.toml:5:8: unit: 248 is out of range"},
      {"name = \"x\"\ndriver = \"d\"\nscale = 255\nchannels = { r = 0 }\nname = \"y\"\n", "bad.toml:5:"},
      {"name = \"x\"\n[[[\n", "bad.toml:2:"},
  };
  for (const auto& [text, want] : cases) {
    auto m = config::parse_modbus_map(text, "bad.toml");
    ASSERT_FALSE(m.ok()) << text;
    EXPECT_EQ(m.error().kind(), ErrorKind::invalid_input) << text;
    EXPECT_THAT(m.error().message(), HasSubstr("failed to load modbus map bad.toml"));
    EXPECT_THAT(m.error().message(), HasSubstr(want)) << text;
  }
}

}  // namespace
}  // namespace ae::fw::modbus
