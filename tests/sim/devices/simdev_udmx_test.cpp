// SPDX-License-Identifier: GPL-2.0-or-later
// The uDMX emulator: vendor control requests set slots of a 512-slot universe, fixture profiles
// turn slots into light, and fixtures react to DMX loss 1 s after the signal stops.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "sim/devices/udmx_emulator.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;
using Buf = std::vector<std::uint8_t>;

// bmRequestType 0x40 = vendor | host-to-device | device; bRequest 2 = SetChannelRange with
// wValue = channel count and wIndex = first channel (0-based).
ControlSetup range(std::uint16_t first, std::uint16_t count) { return {0x40, 2, count, first}; }

UdmxOptions two_fixtures(DmxFixture::OnLoss second_on_loss) {
  UdmxOptions o;
  o.fixtures = {DmxFixture{"par rgb", 1, "RGB", DmxFixture::OnLoss::blackout},
                DmxFixture{"dimmer par", 10, "DRGBW", second_on_loss}};
  return o;
}

TEST(SimdevUdmx, ChannelRangeDrivesAnRgbFixture) {
  FakeClock clock;
  UdmxEmulator dev{clock, UdmxOptions{}};
  ASSERT_TRUE(dev.control_out(range(0, 3), Buf{0xFF, 0x80, 0x00}).ok());  // slots 1..3 = R G B
  EXPECT_EQ(dev.slot(2), 0x80);
  const auto s = dev.light_at(clock.now());
  EXPECT_NEAR(s.r, 1.0, 1e-9);
  EXPECT_NEAR(s.g, 0x80 / 255.0, 1e-9);
  EXPECT_NEAR(s.b, 0.0, 1e-9);
}

TEST(SimdevUdmx, SingleChannelAndMasterDimmer) {
  FakeClock clock;
  UdmxEmulator dev{clock, two_fixtures(DmxFixture::OnLoss::hold)};
  // bRequest 1 = SetSingleChannel: wValue = value, wIndex = channel (0-based): slot 10 = dimmer
  ASSERT_TRUE(dev.control_out(ControlSetup{0x40, 1, 0x80, 9}, {}).ok());
  ASSERT_TRUE(dev.control_out(range(10, 4), Buf{0xFF, 0x00, 0x00, 0xFF}).ok());  // slots 11..14 R G B W
  const auto f = dev.fixture_light_at(1, clock.now());
  EXPECT_NEAR(f.r, 0x80 / 255.0, 1e-9);
  EXPECT_NEAR(f.w, 0x80 / 255.0, 1e-9);
  EXPECT_NEAR(f.g, 0.0, 1e-9);
}

TEST(SimdevUdmx, DmxLostOneSecondAfterUnplug) {
  FakeClock clock;
  UdmxEmulator dev{clock, two_fixtures(DmxFixture::OnLoss::hold)};
  ASSERT_TRUE(dev.control_out(range(0, 3), Buf{0xFF, 0xFF, 0xFF}).ok());
  ASSERT_TRUE(dev.control_out(range(9, 2), Buf{0xFF, 0xFF}).ok());  // dimmer full, R full
  clock.advance(10s);                                              // the interface retransmits by itself
  EXPECT_TRUE(dev.signal_at(clock.now()));
  dev.unplug();
  EXPECT_FALSE(dev.control_out(range(0, 1), Buf{0}).ok());
  EXPECT_NEAR(dev.fixture_light_at(0, clock.now() + 900ms).r, 1.0, 1e-9);  // still within 1 s
  EXPECT_NEAR(dev.fixture_light_at(0, clock.now() + 1100ms).r, 0.0, 1e-9);  // blackout on loss
  EXPECT_NEAR(dev.fixture_light_at(1, clock.now() + 1100ms).r, 1.0, 1e-9);  // this one holds
  dev.replug();
  EXPECT_NEAR(dev.light_at(clock.now()).r, 0.0, 1e-9);  // power-on universe is dark
}

TEST(SimdevUdmx, HostTimedInterfaceLosesDmxWithoutFrames) {
  FakeClock clock;
  UdmxOptions o;
  o.retransmits = false;
  UdmxEmulator dev{clock, o};
  ASSERT_TRUE(dev.control_out(range(0, 3), Buf{0xFF, 0xFF, 0xFF}).ok());
  EXPECT_NEAR(dev.light_at(999ms).r, 1.0, 1e-9);
  EXPECT_NEAR(dev.light_at(1001ms).r, 0.0, 1e-9);
}

TEST(SimdevUdmx, SixteenBitProfileFromTheFixtureFile) {
  // configs/devices/dmx-fixtures.toml "generic-rgbw-16bit": R, G, B, W coarse/fine at 0, 2, 4, 6.
  fw::dmx::FixtureProfile p;
  p.name = "generic-rgbw-16bit";
  p.footprint = 8;
  p.resolution = 16;
  p.channels = {{fw::dmx::Role::r, 0}, {fw::dmx::Role::g, 2}, {fw::dmx::Role::b, 4}, {fw::dmx::Role::w, 6}};
  const DmxFixture f = fixture_from_profile(p, 5);
  EXPECT_EQ(f.layout, "RrGgBbWw");
  FakeClock clock;
  UdmxOptions o;
  o.fixtures = {f};
  UdmxEmulator dev{clock, o};
  // slots 5..12: R = 0x8000 (80 00), G = 0x0001 (00 01), B = 0xFFFF, W = 0
  ASSERT_TRUE(dev.control_out(range(4, 8), Buf{0x80, 0x00, 0x00, 0x01, 0xFF, 0xFF, 0x00, 0x00}).ok());
  const auto s = dev.light_at(clock.now());
  EXPECT_NEAR(s.r, 32768 / 65535.0, 1e-12);
  EXPECT_NEAR(s.g, 1 / 65535.0, 1e-12);  // a dark fade step 8-bit DMX cannot show
  EXPECT_NEAR(s.b, 1.0, 1e-12);
  EXPECT_EQ(s.w, 0.0);
}

TEST(SimdevUdmx, RejectsMalformedRequests) {
  FakeClock clock;
  UdmxEmulator dev{clock, UdmxOptions{}};
  EXPECT_FALSE(dev.control_out(ControlSetup{0xC0, 2, 1, 0}, Buf{1}).ok());  // device-to-host type
  EXPECT_FALSE(dev.control_out(range(0, 3), Buf{1, 2}).ok());              // wValue 3, two bytes
  EXPECT_FALSE(dev.control_out(range(510, 3), Buf{1, 2, 3}).ok());         // past slot 512
  EXPECT_FALSE(dev.control_out(ControlSetup{0x40, 1, 256, 0}, {}).ok());   // value above 255
  EXPECT_FALSE(dev.control_out(ControlSetup{0x40, 7, 0, 0}, {}).ok());     // unknown request
  EXPECT_FALSE(dev.control_in(ControlSetup{0xC0, 1, 0, 0}, 8).ok());
}

}  // namespace
}  // namespace ae::sim
