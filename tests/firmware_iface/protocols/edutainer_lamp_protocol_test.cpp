// SPDX-License-Identifier: GPL-2.0-or-later
// Edutainer lamp vectors from docs/protocols/edutainer-lamp.md (§3 HID reports, §4 Modbus
// registers, §7 worked example). Multi-byte HID fields are little-endian.
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::edutainer_lamp {
namespace {

using namespace std::chrono_literals;
using ae::test::BytesAre;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const SetLevels kExampleLevels{{0xFFFF, 0x8000, 0x0000, 0x0100}, 1500ms, Mode::external};
const Watchdog kExampleWatchdog{5s, {0, 0, 0, 0x4000}, 2000ms};

StatusReport example_status() {
  StatusReport s;
  s.firmware = {1, 2, 3};
  s.channel_mask = 0x0F;
  s.status_bits = status_bit::kFading | status_bit::kWatchdogArmed;
  s.fault_bits = fault_bit::kOverTemperature;
  s.levels = {0x1234, 0, 0, 0x00FF};
  s.watchdog_remaining = 4200ms;
  return s;
}

TEST(EdutainerLampProtocol, SetLevelsReport) {
  const std::array<std::uint8_t, 12> expected = {
      0x01,        // report id 1 = set levels (edutainer-lamp.md §3.1)
      0x00,        // mode 0 = external
      0xFF, 0xFF,  // R = 0xFFFF, little-endian
      0x00, 0x80,  // G = 0x8000
      0x00, 0x00,  // B = 0
      0x00, 0x01,  // W = 0x0100
      0xDC, 0x05,  // fade 1500 ms = 0x05DC
  };
  EXPECT_THAT(encode(kExampleLevels), BytesAre(expected));
}

TEST(EdutainerLampProtocol, WatchdogReport) {
  const std::array<std::uint8_t, 13> expected = {
      0x02,        // report id 2 = watchdog (§3.2)
      0x32, 0x00,  // timeout 5 s = 50 x 100 ms
      0x00, 0x00,  // safe R
      0x00, 0x00,  // safe G
      0x00, 0x00,  // safe B
      0x00, 0x40,  // safe W = 0x4000
      0xD0, 0x07,  // safe fade 2000 ms = 0x07D0
  };
  EXPECT_THAT(encode(kExampleWatchdog), BytesAre(expected));
}

TEST(EdutainerLampProtocol, WatchdogRoundsUpSoShortTimeoutsStayArmed) {
  EXPECT_EQ(encode(Watchdog{1ms, {}, 0ms})[1], 0x01);    // 1 ms -> 1 unit, not 0 (= off)
  EXPECT_EQ(encode(Watchdog{101ms, {}, 0ms})[1], 0x02);  // 101 ms -> 2 units
  const auto max = encode(Watchdog{10000s, {}, 0ms});
  EXPECT_EQ(max[1], 0xFF);  // clamped to 6553.5 s
  EXPECT_EQ(max[2], 0xFF);
}

TEST(EdutainerLampProtocol, StatusReport) {
  const std::array<std::uint8_t, 21> expected = {
      0x03,              // report id 3 = status (§3.3)
      0x01, 0x00,        // protocol 1.0
      0x01, 0x02, 0x03,  // firmware 1.2.3
      0x0F,              // channel mask R|G|B|W
      0x00,              // mode external
      0x03,              // status: fading | watchdog armed
      0x01, 0x00,        // faults: over-temperature
      0x34, 0x12,        // R = 0x1234
      0x00, 0x00,        // G
      0x00, 0x00,        // B
      0xFF, 0x00,        // W = 0x00FF
      0x2A, 0x00,        // watchdog remaining 4.2 s = 42 x 100 ms
  };
  EXPECT_THAT(encode(example_status()), BytesAre(expected));
  auto back = decode_status(expected);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, example_status());
}

TEST(EdutainerLampProtocol, HidRoundTrips) {
  for (const SetLevels& s : {kExampleLevels, SetLevels{{1, 2, 3, 4}, 0ms, Mode::internal}, SetLevels{}}) {
    auto back = decode_set_levels(encode(s));
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(*back, s);
  }
  auto w = decode_watchdog(encode(kExampleWatchdog));
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(*w, kExampleWatchdog);
}

TEST(EdutainerLampProtocol, StatusFromALaterMinorVersionIsAccepted) {
  const auto base = encode(example_status());
  std::vector<std::uint8_t> longer(base.begin(), base.end());
  longer[2] = 0x03;                 // protocol 1.3
  longer.insert(longer.end(), {0xAA, 0xBB, 0xCC});  // fields appended by 1.3
  auto s = decode_status(longer);
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s->protocol_minor, 3);
}

TEST(EdutainerLampProtocol, HidDecodersReject) {
  auto short_levels = decode_set_levels(std::array<std::uint8_t, 5>{0x01, 0, 0, 0, 0});
  ASSERT_FALSE(short_levels.ok());
  EXPECT_THAT(short_levels.error().message(), HasSubstr("expected 12 bytes, got 5"));
  auto bad_mode = encode(kExampleLevels);
  bad_mode[1] = 0x02;
  auto m = decode_set_levels(bad_mode);
  ASSERT_FALSE(m.ok());
  EXPECT_THAT(m.error().message(), HasSubstr("mode 2, expected 0 (external) or 1 (internal)"));
  auto wrong_id = encode(kExampleWatchdog);
  wrong_id[0] = 0x01;
  auto w = decode_watchdog(wrong_id);
  ASSERT_FALSE(w.ok());
  EXPECT_THAT(w.error().message(), HasSubstr("report id 01, expected 02"));
  auto major2 = encode(example_status());
  major2[1] = 0x02;
  auto s = decode_status(major2);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error().message(), HasSubstr("protocol version 2.0, this host speaks major 1"));
}

TEST(EdutainerLampProtocol, ReportDescriptorDeclaresTheThreeFeatureReports) {
  const auto d = report_descriptor();
  ASSERT_EQ(d.size(), 39U);  // edutainer-lamp.md §3.4
  EXPECT_THAT(d.first(7), BytesAre({0x06, 0x00, 0xFF, 0x09, 0x01, 0xA1, 0x01}));  // page FF00, usage 1, application
  EXPECT_EQ(d.back(), 0xC0);                                                       // end collection
  // Report Count items (0x95) carry the payload sizes 11, 12, 20 (report size minus the id).
  std::vector<std::uint8_t> counts;
  for (std::size_t i = 0; i + 1 < d.size(); ++i)
    if (d[i] == 0x95) counts.push_back(d[i + 1]);
  EXPECT_THAT(counts, ElementsAre(kSetLevelsSize - 1, kWatchdogSize - 1, kStatusSize - 1));
}

TEST(EdutainerLampProtocol, ModbusSetLevelsIsOneFc16Frame) {
  const HoldingWrite w = modbus_encode(kExampleLevels);
  EXPECT_EQ(w.address, 0);  // holding register 0 (§4.1)
  EXPECT_THAT(w.values, ElementsAre(0xFFFF,   // 0 R
                                    0x8000,   // 1 G
                                    0x0000,   // 2 B
                                    0x0100,   // 3 W
                                    1500,     // 4 fade ms
                                    0,        // 5 mode external
                                    1));      // 6 commit
  auto back = modbus_decode_set_levels(w.values);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, kExampleLevels);
}

TEST(EdutainerLampProtocol, ModbusWatchdogFrame) {
  const HoldingWrite w = modbus_encode(kExampleWatchdog);
  EXPECT_EQ(w.address, 7);  // holding register 7 (§4.1)
  EXPECT_THAT(w.values, ElementsAre(50,       // 7 timeout, 100 ms units
                                    0, 0, 0,  // 8-10 safe R, G, B
                                    0x4000,   // 11 safe W
                                    2000));   // 12 safe fade ms
  auto back = modbus_decode_watchdog(w.values);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, kExampleWatchdog);
}

TEST(EdutainerLampProtocol, ModbusStatusRegisters) {
  const std::vector<std::uint16_t> regs = modbus_encode_status(example_status());
  EXPECT_THAT(regs, ElementsAre(0x0100,   // 0 protocol 1.0
                                0x0102,   // 1 firmware 1.2
                                0x0003,   // 2 firmware patch 3
                                0x000F,   // 3 channel mask
                                0x0000,   // 4 mode
                                0x0003,   // 5 status bits
                                0x0001,   // 6 fault bits
                                0x1234,   // 7 R
                                0x0000,   // 8 G
                                0x0000,   // 9 B
                                0x00FF,   // 10 W
                                42));     // 11 watchdog remaining
  auto back = modbus_decode_status(regs);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, example_status());
}

TEST(EdutainerLampProtocol, ModbusDecodersReject) {
  auto no_commit = modbus_decode_set_levels(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 0, 0});
  ASSERT_FALSE(no_commit.ok());
  EXPECT_THAT(no_commit.error().message(), HasSubstr("commit register holds 0, expected 1"));
  auto short_regs = modbus_decode_status(std::vector<std::uint16_t>{0x0100, 0});
  ASSERT_FALSE(short_regs.ok());
  EXPECT_THAT(short_regs.error().message(), HasSubstr("expected input registers 0-11 (12), got 2"));
  EXPECT_TRUE(modbus_check_signature(std::vector<std::uint16_t>{0x4145, 0x4C41, 0x4D50}).ok());  // "AELAMP"
  auto sig = modbus_check_signature(std::vector<std::uint16_t>{0x5742, 0x4D52, 0x4742});
  ASSERT_FALSE(sig.ok());
  EXPECT_THAT(sig.error().message(), HasSubstr("read \"WBMRGB\", expected \"AELAMP\""));
}

}  // namespace
}  // namespace ae::fw::edutainer_lamp
