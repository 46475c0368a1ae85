// SPDX-License-Identifier: GPL-2.0-or-later
// Delcom vectors from devices.md §3.6: 8-byte feature reports, `65 minor LSB MSB 00 00 00 00`.
#include "firmware_iface/devices/delcom/delcom_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::delcom {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

TEST(DelcomProtocol, GreenOnlyWithSetReset) {
  const std::array<std::uint8_t, 8> expected = {
      0x65,  // major 101 = write (§3.6)
      0x0C,  // minor 0C: set/reset pins
      0x01,  // LSB = pins to reset = on: P1.0 green
      0xFF,  // MSB = pins to set = off: all (reset wins for green)
      0x00, 0x00, 0x00, 0x00,
  };
  EXPECT_THAT(encode(SetResetPins{0x01, 0xFF}), BytesAre(expected));
}

TEST(DelcomProtocol, Port1WriteIsActiveLow) {
  const std::array<std::uint8_t, 8> expected = {
      0x65,  // write (§3.6)
      0x02,  // minor 02: port 1
      0xFE,  // active low: FE = pin 0 (green) on
      0x00,  // MSB unused
      0x00, 0x00, 0x00, 0x00,
  };
  EXPECT_THAT(encode(WritePort1{mask(Pin::green)}), BytesAre(expected));
}

TEST(DelcomProtocol, PwmPerPin) {
  const std::array<std::uint8_t, 8> expected = {
      0x65,  // write (§3.6)
      0x22,  // minor 22: PWM
      0x01,  // LSB = pin 1 (red)
      0x50,  // MSB = 80 % (the power-on default)
      0x00, 0x00, 0x00, 0x00,
  };
  EXPECT_THAT(encode(SetPwm{1, 80}), BytesAre(expected));
  EXPECT_EQ(encode(SetPwm{0, 200})[3], 100);  // clamped to 0-100 %
}

TEST(DelcomProtocol, ColourReportsPwmThenSwitch) {
  const auto reports = colour_reports({50, 0, 100});  // R 50 %, G 0 %, B 100 %
  EXPECT_THAT(reports[0], BytesAre({0x65, 0x22, 0x00, 0x00, 0, 0, 0, 0}));  // green pin 0 at 0 %
  EXPECT_THAT(reports[1], BytesAre({0x65, 0x22, 0x01, 0x32, 0, 0, 0, 0}));  // red pin 1 at 50 %
  EXPECT_THAT(reports[2], BytesAre({0x65, 0x22, 0x02, 0x64, 0, 0, 0, 0}));  // blue pin 2 at 100 %
  // reset (on) = red 0x02 | blue 0x04 = 0x06; set (off) = green 0x01 | buzzer 0x08 = 0x09
  EXPECT_THAT(reports[3], BytesAre({0x65, 0x0C, 0x06, 0x09, 0, 0, 0, 0}));
}

TEST(DelcomProtocol, FirmwareInfo) {
  EXPECT_THAT(encode_firmware_info_request(), BytesAre({0x0A, 0, 0, 0, 0, 0, 0, 0}));  // major 10
  const std::array<std::uint8_t, 8> reply = {
      0x78, 0x56, 0x34, 0x12,  // serial LE32 = 0x12345678
      0x3A,                    // version 58
      0x0F, 0x06, 0x12,        // date 15, month 6, year 18
  };
  auto info = decode_firmware_info(reply);
  ASSERT_TRUE(info.ok()) << info.error().message();
  EXPECT_EQ(info->serial, 0x12345678U);
  EXPECT_EQ(info->version, 58);
  EXPECT_EQ(info->day, 15);
  EXPECT_EQ(info->month, 6);
  EXPECT_EQ(info->year, 18);
  EXPECT_THAT(encode_firmware_info(*info), BytesAre(reply));
}

TEST(DelcomProtocol, RoundTrips) {
  const std::vector<Command> commands = {WritePort1{0x05}, SetResetPins{0x02, 0x0D}, SetPwm{3, 0}, SetPwm{2, 100}};
  for (const Command& c : commands) {
    auto back = decode_command(encode(c));
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, c);
  }
}

TEST(DelcomProtocol, RejectsBadReports) {
  auto major = decode_command(std::array<std::uint8_t, 8>{0x64, 0x0C, 0, 0, 0, 0, 0, 0});
  ASSERT_FALSE(major.ok());
  EXPECT_THAT(major.error().message(), HasSubstr("major command 64, expected 65"));
  auto minor = decode_command(std::array<std::uint8_t, 8>{0x65, 0x14, 0, 0, 0, 0, 0, 0});
  ASSERT_FALSE(minor.ok());
  EXPECT_THAT(minor.error().message(), HasSubstr("unsupported minor command 14"));
  auto duty = decode_command(std::array<std::uint8_t, 8>{0x65, 0x22, 0x01, 0x65, 0, 0, 0, 0});
  ASSERT_FALSE(duty.ok());
  EXPECT_THAT(duty.error().message(), HasSubstr("above 100"));
  auto length = decode_command(std::array<std::uint8_t, 7>{0x65, 0x22, 0x01, 0x10, 0, 0, 0});
  ASSERT_FALSE(length.ok());
  EXPECT_THAT(length.error().message(), HasSubstr("expected 8 bytes, got 7"));
  auto date = decode_firmware_info(std::array<std::uint8_t, 8>{1, 2, 3, 4, 5, 0, 13, 18});
  ASSERT_FALSE(date.ok());
  EXPECT_THAT(date.error().message(), HasSubstr("implausible date"));
}

}  // namespace
}  // namespace ae::fw::delcom
