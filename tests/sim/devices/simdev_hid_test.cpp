// SPDX-License-Identifier: GPL-2.0-or-later
// HID emulators decode hand-written byte vectors (devices.md §3, annotated byte by byte) into
// the right light, run their own fades and timeouts on a virtual clock, reject malformed
// reports and fail like ENODEV when unplugged.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "sim/devices/blink1_emulator.h"
#include "sim/devices/blinkstick_emulator.h"
#include "sim/devices/blynclight_emulator.h"
#include "sim/devices/delcom_emulator.h"
#include "sim/devices/edutainer_lamp_emulator.h"
#include "sim/devices/kuando_emulator.h"
#include "sim/devices/luxafor_emulator.h"
#include "tests/support/bytes_matcher.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;
using ae::test::BytesAre;
using Buf = std::vector<std::uint8_t>;

constexpr double kTol = 1e-6;

void expect_light(const LightState& s, double r, double g, double b, double w = 0.0, double tol = kTol) {
  EXPECT_NEAR(s.r, r, tol);
  EXPECT_NEAR(s.g, g, tol);
  EXPECT_NEAR(s.b, b, tol);
  EXPECT_NEAR(s.w, w, tol);
}

// ---- blink(1) (devices.md §3.1) ---------------------------------------------------------------

TEST(SimdevBlink1, FadeToWhiteInFiveSecondsRunsOnTheVirtualClock) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  const Buf fade = {
      0x01,              // report id
      0x63,              // 'c' fade to RGB
      0xFF, 0xFF, 0xFF,  // R, G, B
      0x01, 0xF4,        // T = 5000 ms / 10 = 500 = 0x01F4
      0x00,              // n = 0: all LEDs
      0x00,              // spare
  };
  ASSERT_TRUE(dev.send_feature(fade).ok());
  expect_light(dev.light_at(clock.now()), 0, 0, 0);
  expect_light(dev.light_at(2500ms), 0.5, 0.5, 0.5);
  expect_light(dev.light_at(5000ms), 1, 1, 1);
  clock.advance(1000ms);
  expect_light(dev.light_at(clock.now()), 0.2, 0.2, 0.2);
}

TEST(SimdevBlink1, SetNowThenReadRgbAnswersTheColour) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x6E, 0x10, 0x20, 0x30, 0x00, 0x00, 0x00, 0x00}).ok());  // 'n' R G B
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x72, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00}).ok());  // 'r', LED 1
  auto reply = dev.get_feature(0x01, 9);
  ASSERT_TRUE(reply.ok()) << reply.error().message();
  EXPECT_THAT(*reply, BytesAre({0x01, 0x72, 0x10, 0x20, 0x30, 0x00, 0x00, 0x01, 0x00}));  // 01 72 R G B Th Tl n
}

TEST(SimdevBlink1, FadeOfOneLedLeavesTheOther) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  // 01 63 FF 00 00 | T = 0x0064 = 100 -> 1 s | n = 1 (top LED)
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x63, 0xFF, 0x00, 0x00, 0x00, 0x64, 0x01, 0x00}).ok());
  EXPECT_EQ(dev.rgb_at(0, 1s), (std::array<std::uint8_t, 3>{0xFF, 0, 0}));
  EXPECT_EQ(dev.rgb_at(1, 1s), (std::array<std::uint8_t, 3>{0, 0, 0}));
  expect_light(dev.light_at(1s), 0.5, 0, 0);  // mean of the two LEDs
}

TEST(SimdevBlink1, VersionReplyHoldsAsciiDigits) {
  FakeClock clock;
  Blink1Emulator dev{clock, Blink1Options{.version = 204}};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x76, 0, 0, 0, 0, 0, 0, 0}).ok());  // 'v'
  auto reply = dev.get_feature(0x01, 9);
  ASSERT_TRUE(reply.ok());
  // version = (b[3] - '0') * 100 + (b[4] - '0') = 2 * 100 + 4
  EXPECT_EQ((*reply)[3], '2');
  EXPECT_EQ((*reply)[4], '4');
}

TEST(SimdevBlink1, WatchdogFallsBackToTheDarkPatternWithoutTickles) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x6E, 0x00, 0xFF, 0x00, 0, 0, 0, 0}).ok());  // green now
  const Buf tickle = {
      0x01, 0x44,  // 'D' server tickle
      0x01,        // on
      0x01, 0xF4,  // 5000 ms / 10 = 0x01F4
      0x00,        // st = 0: do not stay lit
      0x00, 0x00,  // pattern 0 .. end
      0x00,
  };
  ASSERT_TRUE(dev.send_feature(tickle).ok());
  clock.advance(4s);
  ASSERT_TRUE(dev.send_feature(tickle).ok());  // re-tickled at 4 s: now due at 9 s
  expect_light(dev.light_at(8900ms), 0, 1, 0);
  EXPECT_FALSE(dev.watchdog_fired_at(8900ms));
  EXPECT_TRUE(dev.watchdog_fired_at(9100ms));
  expect_light(dev.light_at(9100ms), 0, 0, 0);  // the default pattern memory is the safe, dark state
  clock.set(9500ms);
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x72, 0, 0, 0, 0, 0, 0x01, 0}).ok());  // read back
  auto reply = dev.get_feature(0x01, 9);
  ASSERT_TRUE(reply.ok());
  EXPECT_THAT(Buf(reply->begin() + 2, reply->begin() + 5), BytesAre({0x00, 0x00, 0x00}));
}

TEST(SimdevBlink1, WatchdogPlaysThePatternWrittenAsSafeState) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  // 'P' pattern line 0: R G B = 20 20 20, T = 0x0032 = 500 ms fade, pos 0
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x50, 0x20, 0x20, 0x20, 0x00, 0x32, 0x00, 0x00}).ok());
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x6E, 0xFF, 0x00, 0x00, 0, 0, 0, 0}).ok());  // red now
  // 'D' on, T = 0x0064 = 1 s, st = 1 (stay lit: fade from the current colour), lines 0..0
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x44, 0x01, 0x00, 0x64, 0x01, 0x00, 0x00, 0x00}).ok());
  // ep 0 means "to the last slot"; slots 1.. are dark lines of zero time, so the loop ends dark
  // after line 0; check the start of line 0's fade instead.
  expect_light(dev.light_at(999ms), 1, 0, 0);
  const auto mid = dev.light_at(1250ms);  // half way through the 500 ms fade from red to 0x20
  EXPECT_NEAR(mid.r, (1.0 + 0x20 / 255.0) / 2, 1e-6);
  EXPECT_NEAR(mid.g, 0x20 / 255.0 / 2, 1e-6);
}

TEST(SimdevBlink1, RejectsMalformedReports) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x63, 0xFF, 0xFF, 0xFF, 0x01, 0xF4, 0x00}).ok());  // 8 bytes
  EXPECT_FALSE(dev.send_feature(Buf{0x02, 0x63, 0, 0, 0, 0, 0, 0, 0}).ok());                 // id 2
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x7A, 0, 0, 0, 0, 0, 0, 0}).ok());                 // 'z'
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x63, 0, 0, 0, 0, 0, 0x03, 0}).ok());              // LED 3 of 2
  EXPECT_FALSE(dev.send_output(Buf{0x01, 0x63, 0, 0, 0, 0, 0, 0, 0}).ok());                  // output report
  // Save patterns: the real device always reports an error (the flash write outlasts USB).
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x57, 0xBE, 0xEF, 0xCA, 0xFE, 0, 0, 0}).ok());
}

TEST(SimdevBlink1, UnplugFailsEveryCallAndReplugPowerCycles) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x6E, 0xFF, 0xFF, 0xFF, 0, 0, 0, 0}).ok());
  dev.unplug();
  const auto s = dev.send_feature(Buf{0x01, 0x6E, 0, 0, 0, 0, 0, 0, 0});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("ENODEV"), std::string::npos) << s.error().message();
  EXPECT_FALSE(dev.get_feature(0x01, 9).ok());
  expect_light(dev.light_at(clock.now()), 0, 0, 0);
  dev.replug();
  expect_light(dev.light_at(clock.now()), 0, 0, 0);  // power-on: dark
  EXPECT_TRUE(dev.send_feature(Buf{0x01, 0x6E, 0xFF, 0, 0, 0, 0, 0, 0}).ok());
}

// ---- BlinkStick (devices.md §3.2) -------------------------------------------------------------

TEST(SimdevBlinkStick, Report1SetsLedZeroAndReadsBack) {
  FakeClock clock;
  BlinkStickEmulator dev{clock, BlinkStickOptions{.leds = 1}};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0xFF, 0x80, 0x00}).ok());  // id 1, R G B
  expect_light(dev.light_at(clock.now()), 1, 0x80 / 255.0, 0);
  auto reply = dev.get_feature(0x01, 4);
  ASSERT_TRUE(reply.ok());
  EXPECT_THAT(*reply, BytesAre({0x01, 0xFF, 0x80, 0x00}));
}

TEST(SimdevBlinkStick, FrameReportsAreGreenRedBlue) {
  FakeClock clock;
  BlinkStickEmulator dev{clock, BlinkStickOptions{.leds = 8}};
  Buf frame(26, 0);  // id 6: 2 + 3 * 8 bytes
  frame[0] = 0x06;   // report id
  frame[1] = 0x00;   // channel 0
  frame[2] = 0x10;   // LED 0 G
  frame[3] = 0x20;   // LED 0 R
  frame[4] = 0x30;   // LED 0 B
  frame[25] = 0xFF;  // LED 7 B
  ASSERT_TRUE(dev.send_feature(frame).ok());
  EXPECT_EQ(dev.led(0), (std::array<std::uint8_t, 3>{0x20, 0x10, 0x30}));
  EXPECT_EQ(dev.led(7), (std::array<std::uint8_t, 3>{0x00, 0x00, 0xFF}));
}

TEST(SimdevBlinkStick, InverseModeAndMalformedReports) {
  FakeClock clock;
  BlinkStickEmulator dev{clock, BlinkStickOptions{.leds = 1}};
  ASSERT_TRUE(dev.send_feature(Buf{0x04, 0x01}).ok());  // mode 1: RGB inverse
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0xFF, 0xFF, 0xFF}).ok());
  expect_light(dev.light_at(clock.now()), 0, 0, 0);
  EXPECT_EQ(dev.mode_writes(), 1);
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0xFF, 0x00}).ok());   // short
  EXPECT_FALSE(dev.send_feature(Buf{0x04, 0x03}).ok());         // mode 3
  EXPECT_FALSE(dev.send_feature(Buf(25, 0x06)).ok());           // frame one byte short
  EXPECT_FALSE(dev.send_output(Buf{0x01, 0xFF, 0xFF, 0xFF}).ok());
  dev.unplug();
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0, 0, 0}).ok());
}

// ---- Luxafor (devices.md §3.3) ----------------------------------------------------------------

TEST(SimdevLuxafor, StaticThenDeviceFade) {
  FakeClock clock;
  LuxaforEmulator dev{clock};
  // 00 | 01 static | FF all | R G B | 00 00 00
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x01, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x00, 0x00}).ok());
  expect_light(dev.light_at(clock.now()), 1, 0, 0);
  // 00 | 02 fade | FF all | R G B = 00 00 FF | time 100 (x 10 ms = 1 s) | 00 00
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x02, 0xFF, 0x00, 0x00, 0xFF, 0x64, 0x00, 0x00}).ok());
  expect_light(dev.light_at(500ms), 0.5, 0, 0.5);
  expect_light(dev.light_at(1s), 0, 0, 1);
}

TEST(SimdevLuxafor, FrontAndBackSelectors) {
  FakeClock clock;
  LuxaforEmulator dev{clock};
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x01, 0x42, 0x00, 0xFF, 0x00, 0, 0, 0}).ok());  // 42 front green
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x01, 0x06, 0x00, 0x00, 0xFF, 0, 0, 0}).ok());  // 06 LED 6 blue
  EXPECT_EQ(dev.led_at(0, 0s)[1], 1.0);
  EXPECT_EQ(dev.led_at(3, 0s)[1], 0.0);
  EXPECT_EQ(dev.led_at(5, 0s)[2], 1.0);
  expect_light(dev.light_at(0s), 0, 0.5, 1.0 / 6);
}

TEST(SimdevLuxafor, StrobeThenBackToTheColour) {
  FakeClock clock;
  LuxaforEmulator dev{clock};
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x01, 0xFF, 0x00, 0x00, 0x40, 0, 0, 0}).ok());
  // 00 | 03 strobe | FF | FF FF FF | speed 10 (100 ms) | 00 | repeat 2
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0x03, 0xFF, 0xFF, 0xFF, 0xFF, 0x0A, 0x00, 0x02}).ok());
  expect_light(dev.light_at(50ms), 1, 1, 1);
  expect_light(dev.light_at(150ms), 0, 0, 0);
  expect_light(dev.light_at(250ms), 1, 1, 1);
  expect_light(dev.light_at(450ms), 0, 0, 0x40 / 255.0);
}

TEST(SimdevLuxafor, RejectsMalformedAndReportsTheMuteButton) {
  FakeClock clock;
  LuxaforEmulator dev{clock};
  EXPECT_FALSE(dev.send_output(Buf{0x01, 0x01, 0xFF, 0, 0, 0, 0, 0, 0}).ok());  // a report id
  EXPECT_FALSE(dev.send_output(Buf{0x00, 0x01, 0xFF, 0, 0, 0, 0, 0}).ok());     // 8 bytes
  EXPECT_FALSE(dev.send_output(Buf{0x00, 0x01, 0x07, 0, 0, 0, 0, 0, 0}).ok());  // LED 7
  EXPECT_FALSE(dev.send_output(Buf{0x00, 0x09, 0xFF, 0, 0, 0, 0, 0, 0}).ok());  // mode 9
  EXPECT_FALSE(dev.send_feature(Buf{0x00, 0x01, 0xFF, 0, 0, 0, 0, 0, 0}).ok());
  dev.set_button(true);
  auto in = dev.read_input(8, 10ms);
  ASSERT_TRUE(in.ok());
  EXPECT_THAT(*in, BytesAre({0x83, 0x01, 0, 0, 0, 0, 0, 0}));
  auto none = dev.read_input(8, 10ms);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->empty());
}

// ---- Kuando (devices.md §3.4) -----------------------------------------------------------------

// The 65-byte hidapi buffer: 00, seven 8-byte steps, sens timeout trigger FF FF FF, sum16 BE.
Buf kuando_report(const std::array<std::array<std::uint8_t, 8>, 7>& steps, std::uint16_t sum) {
  Buf b{0x00};
  for (const auto& s : steps) b.insert(b.end(), s.begin(), s.end());
  b.insert(b.end(), {0x00, 0x00, 0x00, 0xFF, 0xFF, 0xFF});
  b.push_back(static_cast<std::uint8_t>(sum >> 8));
  b.push_back(static_cast<std::uint8_t>(sum & 0xFF));
  return b;
}

// Step 0: jump to 0, rep 0, R 100 %, G 0, B 0, on 0, off 0 (steady), flags 0.
// Sum of bytes 0..61: 0x10 + 0x64 + 3 * 0xFF = 16 + 100 + 765 = 881 = 0x0371.
const Buf kKuandoSteadyRed = kuando_report({{{0x10, 0x00, 0x64, 0x00, 0x00, 0x00, 0x00, 0x00}}}, 0x0371);
// Step 0: keep-alive, 15 s. Sum: 0x8F + 765 = 143 + 765 = 908 = 0x038C.
const Buf kKuandoKeepAlive15 = kuando_report({{{0x8F, 0, 0, 0, 0, 0, 0, 0}}}, 0x038C);

TEST(SimdevKuando, SteadyRedInPwmPercent) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  ASSERT_EQ(kKuandoSteadyRed.size(), 65U);
  const auto s = dev.send_output(kKuandoSteadyRed);
  ASSERT_TRUE(s.ok()) << s.error().message();
  expect_light(dev.light_at(1s), 1, 0, 0);
}

TEST(SimdevKuando, GoesDarkWithoutKeepAlive) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  ASSERT_TRUE(dev.send_output(kKuandoSteadyRed).ok());
  ASSERT_TRUE(dev.send_output(kKuandoKeepAlive15).ok());  // a keep-alive keeps the colour
  expect_light(dev.light_at(14900ms), 1, 0, 0);
  expect_light(dev.light_at(15100ms), 0, 0, 0);  // 15 s without a report: dark
}

TEST(SimdevKuando, KeepAliveEveryTenSecondsKeepsItLit) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  ASSERT_TRUE(dev.send_output(kKuandoSteadyRed).ok());
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(dev.send_output(kKuandoKeepAlive15).ok());
    clock.advance(10s);
    expect_light(dev.light_at(clock.now()), 1, 0, 0);
  }
  clock.advance(6s);  // 16 s since the last keep-alive
  expect_light(dev.light_at(clock.now()), 0, 0, 0);
}

TEST(SimdevKuando, BlinkingStep) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  // jump 0, rep 0 (until the next report), R G B 100 %, on 5 (0.5 s), off 5, flags 0.
  // Sum: 0x10 + 3 * 0x64 + 5 + 5 + 765 = 16 + 300 + 10 + 765 = 1091 = 0x0443.
  ASSERT_TRUE(dev.send_output(kuando_report({{{0x10, 0x00, 0x64, 0x64, 0x64, 0x05, 0x05, 0x00}}}, 0x0443)).ok());
  expect_light(dev.light_at(250ms), 1, 1, 1);
  expect_light(dev.light_at(750ms), 0, 0, 0);
  expect_light(dev.light_at(1250ms), 1, 1, 1);
}

TEST(SimdevKuando, RejectsBadChecksumRangeAndPadding) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  EXPECT_FALSE(dev.send_output(kuando_report({{{0x10, 0x00, 0x64, 0, 0, 0, 0, 0}}}, 0x0372)).ok());  // sum off by one
  // R = 101 % is out of range (sum 0x10 + 0x65 + 765 = 882 = 0x0372)
  EXPECT_FALSE(dev.send_output(kuando_report({{{0x10, 0x00, 0x65, 0, 0, 0, 0, 0}}}, 0x0372)).ok());
  Buf bad_pad = kKuandoSteadyRed;
  bad_pad[1 + 61] = 0x00;  // pad byte 61 must be FF (the sum changes too; either check fails)
  EXPECT_FALSE(dev.send_output(bad_pad).ok());
  EXPECT_FALSE(dev.send_output(Buf(64, 0)).ok());  // no leading 00
  EXPECT_FALSE(dev.send_feature(kKuandoSteadyRed).ok());
  dev.unplug();
  EXPECT_FALSE(dev.send_output(kKuandoSteadyRed).ok());
}

// ---- Embrava Blynclight (devices.md §3.5) -----------------------------------------------------

TEST(SimdevBlynclight, RedBlueGreenOrderFlagsAndFooter) {
  FakeClock clock;
  BlynclightEmulator dev{clock};
  // 00 | R FF | B 00 | G 80 | flags 00 | music 00 | vol 00 | FF 22
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0xFF, 0x00, 0x80, 0x00, 0x00, 0x00, 0xFF, 0x22}).ok());
  EXPECT_EQ(dev.rgb(), (std::array<std::uint8_t, 3>{0xFF, 0x80, 0x00}));
  expect_light(dev.light_at(clock.now()), 1, 0x80 / 255.0, 0);
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0xFF, 0x00, 0x80, 0x80, 0x00, 0x00, 0xFF, 0x22}).ok());  // bit 7: off
  expect_light(dev.light_at(clock.now()), 0, 0, 0);
  ASSERT_TRUE(dev.send_output(Buf{0x00, 0xFF, 0xFF, 0xFF, 0x40, 0x00, 0x00, 0xFF, 0x22}).ok());  // bit 6: dim
  expect_light(dev.light_at(clock.now()), 0.5, 0.5, 0.5);
  EXPECT_FALSE(dev.send_output(Buf{0x00, 0xFF, 0x00, 0x80, 0x00, 0x00, 0x00, 0xFF, 0x23}).ok());  // footer
  EXPECT_FALSE(dev.send_output(Buf{0x00, 0xFF, 0x00, 0x80, 0x00, 0x00, 0x00, 0xFF}).ok());        // 8 bytes
}

// ---- Delcom (devices.md §3.6) -----------------------------------------------------------------

TEST(SimdevDelcom, ResetSetPinsAndPwm) {
  FakeClock clock;
  DelcomEmulator dev{clock};
  // 65 | 0C reset/set | LSB 01: reset pin 0 (green on) | MSB FF: set the others (off)
  ASSERT_TRUE(dev.send_feature(Buf{0x65, 0x0C, 0x01, 0xFF, 0, 0, 0, 0}).ok());
  EXPECT_TRUE(dev.pin_on(0));
  EXPECT_FALSE(dev.pin_on(1));
  expect_light(dev.light_at(clock.now()), 0, 0.8, 0);  // default PWM 80 %
  // 65 | 22 PWM | pin 0 | 100 %
  ASSERT_TRUE(dev.send_feature(Buf{0x65, 0x22, 0x00, 0x64, 0, 0, 0, 0}).ok());
  expect_light(dev.light_at(clock.now()), 0, 1, 0);
  // 65 | 02 port 1 | FD = 1111 1101: pin 1 (red) low = on
  ASSERT_TRUE(dev.send_feature(Buf{0x65, 0x02, 0xFD, 0x00, 0, 0, 0, 0}).ok());
  expect_light(dev.light_at(clock.now()), 0.8, 0, 0);
}

TEST(SimdevDelcom, ReadsFirmwareInfoAndRejectsBadReports) {
  FakeClock clock;
  DelcomEmulator dev{clock, DelcomOptions{.serial = 0x01020304, .version = 58}};
  auto info = dev.get_feature(10, 8);
  ASSERT_TRUE(info.ok());
  EXPECT_THAT(*info, BytesAre({0x04, 0x03, 0x02, 0x01, 58, 1, 6, 15}));  // serial LE32, version, date, month, year
  EXPECT_FALSE(dev.send_feature(Buf{0x66, 0x0C, 0x01, 0xFF, 0, 0, 0, 0}).ok());  // major 102
  EXPECT_FALSE(dev.send_feature(Buf{0x65, 0x22, 0x04, 0x10, 0, 0, 0, 0}).ok());  // pin 4
  EXPECT_FALSE(dev.send_feature(Buf{0x65, 0x22, 0x00, 0x65, 0, 0, 0, 0}).ok());  // 101 %
  EXPECT_FALSE(dev.send_feature(Buf{0x65, 0x0C, 0x01}).ok());
  EXPECT_FALSE(dev.get_feature(11, 8).ok());
}

// ---- Edutainer lamp over HID (edutainer_lamp_protocol.h layout table) --------------------------

TEST(SimdevEdutainerLamp, SetLevelsFadesLinearly) {
  FakeClock clock;
  EdutainerLampEmulator dev{clock};
  const Buf set = {
      0x01,        // report 1: set levels
      0x00,        // mode external
      0xFF, 0xFF,  // R 65535 (LE)
      0x00, 0x00,  // G
      0x00, 0x80,  // B 0x8000 = 32768
      0x00, 0x00,  // W
      0xE8, 0x03,  // fade 1000 ms (0x03E8 LE)
  };
  ASSERT_TRUE(dev.send_feature(set).ok());
  expect_light(dev.light_at(500ms), 0.5, 0, 32768.0 / 65535 / 2);
  expect_light(dev.light_at(1s), 1, 0, 32768.0 / 65535);
}

TEST(SimdevEdutainerLamp, WatchdogFadesToTheSafeColourAndStatusSaysSo) {
  FakeClock clock;
  EdutainerLampEmulator dev{clock};
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x00}).ok());
  const Buf watchdog = {
      0x02,        // report 2: watchdog
      0x32, 0x00,  // timeout 50 x 100 ms = 5 s
      0x00, 0x00,  // safe R
      0x00, 0x00,  // safe G
      0x00, 0x00,  // safe B
      0xFF, 0x7F,  // safe W 0x7FFF
      0x00, 0x00,  // safe fade 0 ms
  };
  ASSERT_TRUE(dev.send_feature(watchdog).ok());
  clock.advance(2s);
  auto status = dev.get_feature(0x03, 21);
  ASSERT_TRUE(status.ok());
  EXPECT_THAT(*status, BytesAre({
                           0x03,                    // report 3: status
                           0x01, 0x00,              // protocol 1.0
                           0x01, 0x00, 0x00,        // firmware 1.0.0
                           0x0F,                    // channels R G B W
                           0x00,                    // mode external
                           0x02,                    // status: watchdog armed
                           0x00, 0x00,              // faults
                           0xFF, 0xFF, 0xFF, 0xFF,  // R, G
                           0xFF, 0xFF, 0x00, 0x00,  // B, W
                           0x1E, 0x00,              // watchdog left 3 s = 30 x 100 ms
                       }));
  expect_light(dev.light_at(4900ms), 1, 1, 1, 0);
  expect_light(dev.light_at(5100ms), 0, 0, 0, 0x7FFF / 65535.0);
  clock.set(6s);
  status = dev.get_feature(0x03, 21);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ((*status)[8], 0x02 | 0x04);  // armed + expired
}

TEST(SimdevEdutainerLamp, RejectsBadReportsAndLatchesTheFault) {
  FakeClock clock;
  EdutainerLampEmulator dev{clock};
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x02, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}).ok());  // mode 2
  EXPECT_FALSE(dev.send_feature(Buf{0x01, 0x00, 0, 0}).ok());                          // short
  EXPECT_FALSE(dev.send_feature(Buf{0x03, 0x00}).ok());                                // status is read-only
  auto status = dev.get_feature(0x03, 21);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ((*status)[9], 0x10);  // fault bit 4: bad request (latched)
  EXPECT_EQ((*status)[8], 0x08);  // status bit 3: power-on, nothing accepted yet
  ASSERT_TRUE(dev.send_feature(Buf{0x01, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}).ok());
  status = dev.get_feature(0x03, 21);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ((*status)[9], 0x00);  // a good write clears it
  dev.unplug();
  EXPECT_FALSE(dev.get_feature(0x03, 21).ok());
}

}  // namespace
}  // namespace ae::sim
