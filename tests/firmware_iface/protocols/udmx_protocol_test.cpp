// SPDX-License-Identifier: GPL-2.0-or-later
// uDMX cmd_SetChannelRange (uDMX_cmds.h, quoted in udmx_protocol.h; devices.md §4 for DMX timing)
// and the DMX fixture profiles of configs/devices/dmx-fixtures.toml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/config/devices/device_configs.h"

#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"
#include "tests/support/bytes_matcher.h"

namespace ae::fw {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

TEST(UdmxProtocol, SetChannelRangeRequest) {
  auto req = udmx::encode(udmx::ChannelRange{9, {0xFF, 0x80, 0x00}});
  ASSERT_TRUE(req.ok()) << req.error().message();
  EXPECT_EQ(req->setup.request_type, 0x40);  // USB_TYPE_VENDOR | USB_RECIP_DEVICE | USB_ENDPOINT_OUT
  EXPECT_EQ(req->setup.request, 2);          // cmd_SetChannelRange
  EXPECT_EQ(req->setup.value, 3);            // wValue = number of channels
  EXPECT_EQ(req->setup.index, 9);            // wIndex = first channel, 0-based (DMX slot 10)
  EXPECT_THAT(req->data, BytesAre({0xFF, 0x80, 0x00}));  // data stage = values, wLength = 3
}

TEST(UdmxProtocol, FullUniverseAndLimits) {
  auto full = udmx::encode(udmx::ChannelRange{0, std::vector<std::uint8_t>(512, 7)});
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(full->setup.value, 512);
  auto past = udmx::encode(udmx::ChannelRange{500, std::vector<std::uint8_t>(13, 0)});
  ASSERT_FALSE(past.ok());
  EXPECT_THAT(past.error().message(), HasSubstr("channels 500..512 run past channel 511"));
  auto empty = udmx::encode(udmx::ChannelRange{0, {}});
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message(), HasSubstr("no channels"));
}

TEST(UdmxProtocol, RoundTripAndRejects) {
  const udmx::ChannelRange range{100, {1, 2, 3, 4}};
  auto req = udmx::encode(range);
  ASSERT_TRUE(req.ok());
  auto back = udmx::decode(req->setup, req->data);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, range);

  auto wrong_type = udmx::decode(ControlSetup{0xC0, 2, 4, 100}, req->data);
  ASSERT_FALSE(wrong_type.ok());
  EXPECT_THAT(wrong_type.error().message(), HasSubstr("bmRequestType 192"));
  auto single = udmx::decode(ControlSetup{0x40, 1, 255, 0}, {});
  ASSERT_FALSE(single.ok());
  EXPECT_THAT(single.error().message(), HasSubstr("bRequest 1"));
  auto short_data = udmx::decode(ControlSetup{0x40, 2, 5, 0}, req->data);
  ASSERT_FALSE(short_data.ok());
  EXPECT_THAT(short_data.error().message(), HasSubstr("4 data bytes for 5 channels"));
  auto overflow = udmx::decode(ControlSetup{0x40, 2, 20, 500}, std::vector<std::uint8_t>(20));
  ASSERT_FALSE(overflow.ok());
  EXPECT_THAT(overflow.error().message(), HasSubstr("do not fit in 512"));
}

dmx::FixtureProfile dimmer_rgb() {
  return {"dimmer-rgb", 5, 8, {{dmx::Role::dimmer, 0}, {dmx::Role::r, 1}, {dmx::Role::g, 2}, {dmx::Role::b, 3}}, {}};
}

TEST(DmxFixture, EightBitWithDimmer) {
  const Bytes slots = dmx::render(dimmer_rgb(), {65535, 32896, 0, 65535}, 65535);
  EXPECT_THAT(slots, BytesAre({
                         0xFF,  // dimmer full
                         0xFF,  // R 65535 -> 255
                         0x80,  // G 32896 = 128 * 257 -> 128
                         0x00,  // B 0 stays exactly 0 (reveal purity)
                         0x00,  // slot 4 (strobe) unlisted -> 0; W dropped: no white channel
                     }));
}

TEST(DmxFixture, WithoutDimmerTheColourIsScaled) {
  const dmx::FixtureProfile rgb{"generic-rgb", 3, 8, {{dmx::Role::r, 0}, {dmx::Role::g, 1}, {dmx::Role::b, 2}}, {}};
  EXPECT_THAT(dmx::render(rgb, {65535, 65535, 0, 0}, 32896), BytesAre({0x80, 0x80, 0x00}));
}

TEST(DmxFixture, SixteenBitCoarseThenFineAndFixedSlot) {
  const dmx::FixtureProfile p{"rgbw16", 9, 16,
                              {{dmx::Role::r, 0}, {dmx::Role::g, 2}, {dmx::Role::b, 4}, {dmx::Role::w, 6}},
                              {{8, 0xFF}}};
  ASSERT_TRUE(dmx::validate(p).ok());
  const Bytes slots = dmx::render(p, {0x1234, 0x00FF, 0xFF00, 0x0001});
  EXPECT_THAT(slots, BytesAre({
                         0x12, 0x34,  // R coarse, fine
                         0x00, 0xFF,  // G
                         0xFF, 0x00,  // B
                         0x00, 0x01,  // W
                         0xFF,        // fixed slot (shutter open)
                     }));
  auto back = dmx::decode(p, slots);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->colour, (Rgbw16{0x1234, 0x00FF, 0xFF00, 0x0001}));
}

TEST(DmxFixture, ValidateAndPlace) {
  dmx::FixtureProfile overlap{"bad", 4, 16, {{dmx::Role::r, 0}, {dmx::Role::g, 1}}, {}};
  auto st = dmx::validate(overlap);
  ASSERT_FALSE(st.ok());
  EXPECT_THAT(st.error().message(), HasSubstr("slot 1 is used twice"));
  dmx::FixtureProfile outside{"bad", 3, 8, {{dmx::Role::r, 3}}, {}};
  EXPECT_FALSE(dmx::validate(outside).ok());

  std::array<std::uint8_t, 512> universe{};
  const Bytes slots = dmx::render(dimmer_rgb(), {65535, 0, 0, 0});
  ASSERT_TRUE(dmx::place(universe, 508, slots).ok());  // slots 508-512
  EXPECT_EQ(universe[507], 0xFF);
  EXPECT_EQ(universe[508], 0xFF);
  auto past = dmx::place(universe, 509, slots);
  ASSERT_FALSE(past.ok());
  EXPECT_THAT(past.error().message(), HasSubstr("do not fit"));
  EXPECT_FALSE(dmx::place(universe, 0, slots).ok());
}

TEST(DmxFixture, ParsesProfilesAndNamesTheLine) {
  const char* text =
      "[[fixture]]\n"
      "name = \"a\"\n"
      "footprint = 6\n"
      "channels = { dimmer = 0, r = 2, g = 3, b = 4 }\n"
      "fixed = [ { offset = 5, value = 10 } ]\n";
  auto profiles = config::parse_fixture_profiles(text, "mem.toml");
  ASSERT_TRUE(profiles.ok()) << profiles.error().message();
  ASSERT_EQ(profiles->size(), 1U);
  EXPECT_EQ((*profiles)[0].channels.size(), 4U);
  EXPECT_EQ((*profiles)[0].fixed[0].value, 10);

  auto bad = config::parse_fixture_profiles("[[fixture]]\nname = \"a\"\nfootprint = 3\nchannels = { red = 0 }\n", "mem.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr("mem.toml:4:20: fixture[1].channels.red: unknown channel role \"red\""));
}

}  // namespace
}  // namespace ae::fw
