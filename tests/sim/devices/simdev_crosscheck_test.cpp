// SPDX-License-Identifier: GPL-2.0-or-later
// Cross-check (house rules R3 and R9): the firmware_iface encoders' bytes go into the emulators,
// whose parsing was written separately from devices.md, and the emulators' replies go back into
// the firmware decoders. A disagreement means one side misreads the reference; the hand-written
// vectors in simdev_hid_test say which.
#include <gtest/gtest.h>

#include <chrono>
#include <span>
#include <variant>

#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"
#include "firmware_iface/devices/delcom/delcom_protocol.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"
#include "firmware_iface/devices/embrava/embrava_protocol.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"
#include "firmware_iface/modbus_map.h"
#include "sim/devices/blink1_emulator.h"
#include "sim/devices/blinkstick_emulator.h"
#include "sim/devices/blynclight_emulator.h"
#include "sim/devices/delcom_emulator.h"
#include "sim/devices/edutainer_lamp_emulator.h"
#include "sim/devices/kuando_emulator.h"
#include "sim/devices/luxafor_emulator.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/devices/udmx_emulator.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;
namespace fwb = ae::fw;

template <typename Buffer>
std::span<const std::uint8_t> bytes(const Buffer& b) {
  return {b.data(), b.size()};
}

TEST(SimdevCrosscheck, Blink1EncodersDriveTheEmulator) {
  FakeClock clock;
  Blink1Emulator dev{clock};
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blink1::encode(fwb::blink1::FadeTo{{255, 255, 255}, 5000ms, 0}))).ok());
  EXPECT_NEAR(dev.light_at(2500ms).g, 0.5, 1e-9);
  clock.set(6s);
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blink1::encode(fwb::blink1::SetNow{{0x10, 0x20, 0x30}}))).ok());
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blink1::encode(fwb::blink1::ReadColour{1}))).ok());
  auto reply = dev.get_feature(fwb::blink1::kReportId, fwb::blink1::kReportSize);
  ASSERT_TRUE(reply.ok());
  auto colour = fwb::blink1::decode_colour_reply(*reply);
  ASSERT_TRUE(colour.ok()) << colour.error().message();
  EXPECT_EQ(colour->colour, (fwb::Rgb8{0x10, 0x20, 0x30}));
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blink1::encode(fwb::blink1::GetVersion{}))).ok());
  reply = dev.get_feature(fwb::blink1::kReportId, fwb::blink1::kReportSize);
  ASSERT_TRUE(reply.ok());
  auto version = fwb::blink1::decode_version_reply(*reply);
  ASSERT_TRUE(version.ok()) << version.error().message();
  EXPECT_EQ(*version, 204);
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blink1::encode(fwb::blink1::ServerTickle{true, 1000ms, false, 0, 0}))).ok());
  EXPECT_FALSE(dev.watchdog_fired_at(6900ms));
  EXPECT_TRUE(dev.watchdog_fired_at(7100ms));
  EXPECT_NEAR(dev.light_at(7100ms).r, 0.0, 1e-9);
}

TEST(SimdevCrosscheck, BlinkStickEncodersDriveTheEmulator) {
  FakeClock clock;
  BlinkStickEmulator dev{clock, BlinkStickOptions{.leds = 8}};
  ASSERT_TRUE(dev.send_feature(bytes(fwb::blinkstick::encode(fwb::blinkstick::SetColour{{1, 2, 3}}))).ok());
  EXPECT_EQ(dev.led(0), (std::array<std::uint8_t, 3>{1, 2, 3}));
  auto frame = fwb::blinkstick::encode(fwb::blinkstick::SetFrame{0, {{10, 20, 30}, {40, 50, 60}}});
  ASSERT_TRUE(frame.ok()) << frame.error().message();
  ASSERT_TRUE(dev.send_feature(*frame).ok());
  EXPECT_EQ(dev.led(1), (std::array<std::uint8_t, 3>{40, 50, 60}));
  auto back = dev.get_feature(0x01, 4);
  ASSERT_TRUE(back.ok());
  auto colour = fwb::blinkstick::decode_colour_reply(*back);
  ASSERT_TRUE(colour.ok()) << colour.error().message();
  EXPECT_EQ(*colour, (fwb::Rgb8{10, 20, 30}));
}

TEST(SimdevCrosscheck, LuxaforEmbravaDelcomEncodersDriveTheEmulators) {
  FakeClock clock;
  LuxaforEmulator lux{clock};
  ASSERT_TRUE(lux.send_output(bytes(fwb::luxafor::encode(fwb::luxafor::Static{fwb::luxafor::kFrontLeds, {0, 255, 0}}))).ok());
  EXPECT_NEAR(lux.light_at(0s).g, 0.5, 1e-9);  // three of six LEDs

  BlynclightEmulator bl{clock};
  fwb::embrava::Command c;
  c.colour = {0x11, 0x22, 0x33};
  ASSERT_TRUE(bl.send_output(bytes(fwb::embrava::encode(c))).ok());
  EXPECT_EQ(bl.rgb(), (std::array<std::uint8_t, 3>{0x11, 0x22, 0x33}));

  DelcomEmulator dc{clock};
  for (const auto& r : fwb::delcom::colour_reports(fwb::Rgb8{100, 50, 0})) ASSERT_TRUE(dc.send_feature(bytes(r)).ok());
  const auto s = dc.light_at(0s);
  EXPECT_NEAR(s.r, 1.0, 1e-9);
  EXPECT_NEAR(s.g, 0.5, 1e-9);
  EXPECT_NEAR(s.b, 0.0, 1e-9);
  ASSERT_TRUE(dc.send_feature(bytes(fwb::delcom::encode_firmware_info_request())).ok());
  auto info = dc.get_feature(fwb::delcom::kMajorFirmwareInfo, 8);
  ASSERT_TRUE(info.ok());
  auto decoded = fwb::delcom::decode_firmware_info(*info);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message();
  EXPECT_EQ(decoded->version, 58);
}

TEST(SimdevCrosscheck, KuandoEncoderDrivesTheEmulator) {
  FakeClock clock;
  KuandoEmulator dev{clock};
  fwb::kuando::Report colour;
  fwb::kuando::Jump j;
  j.colour = {100, 0, 50};
  colour.steps[0] = j;
  ASSERT_TRUE(dev.send_output(bytes(fwb::kuando::encode(colour))).ok());
  fwb::kuando::Report keep;
  keep.steps[0] = fwb::kuando::KeepAlive{5};
  ASSERT_TRUE(dev.send_output(bytes(fwb::kuando::encode(keep))).ok());
  EXPECT_NEAR(dev.light_at(4s).b, 0.5, 1e-9);
  EXPECT_NEAR(dev.light_at(5100ms).r, 0.0, 1e-9);
}

TEST(SimdevCrosscheck, EdutainerLampEncodersAndStatusDecoder) {
  FakeClock clock;
  EdutainerLampEmulator dev{clock};
  fwb::edutainer_lamp::SetLevels set;
  set.levels = {65535, 0, 0, 32768};
  set.fade = 1000ms;
  ASSERT_TRUE(dev.send_feature(bytes(fwb::edutainer_lamp::encode(set))).ok());
  fwb::edutainer_lamp::Watchdog wd;
  wd.timeout = 3s;
  wd.safe = {0, 0, 0, 1000};
  ASSERT_TRUE(dev.send_feature(bytes(fwb::edutainer_lamp::encode(wd))).ok());
  clock.set(1s);
  auto raw = dev.get_feature(fwb::edutainer_lamp::kReportStatus, fwb::edutainer_lamp::kStatusSize);
  ASSERT_TRUE(raw.ok());
  auto st = fwb::edutainer_lamp::decode_status(*raw);
  ASSERT_TRUE(st.ok()) << st.error().message();
  EXPECT_EQ(st->levels, (fwb::Rgbw16{65535, 0, 0, 32768}));
  EXPECT_EQ(st->watchdog_remaining, 2000ms);
  EXPECT_NE(st->status_bits & fwb::edutainer_lamp::status_bit::kWatchdogArmed, 0);

  EdutainerLampModbusEmulator mb{clock};
  const auto w = fwb::edutainer_lamp::modbus_encode(set);
  ASSERT_TRUE(mb.write_holding(w.address, w.values).ok());
  auto regs = mb.read_input(0, fwb::edutainer_lamp::input::kCount);
  ASSERT_TRUE(regs.ok());
  clock.set(3s);
  regs = mb.read_input(0, fwb::edutainer_lamp::input::kCount);
  ASSERT_TRUE(regs.ok());
  auto mst = fwb::edutainer_lamp::modbus_decode_status(*regs);
  ASSERT_TRUE(mst.ok()) << mst.error().message();
  EXPECT_EQ(mst->levels, (fwb::Rgbw16{65535, 0, 0, 32768}));
  auto sig = mb.read_input(fwb::edutainer_lamp::input::kSignature, 3);
  ASSERT_TRUE(sig.ok());
  EXPECT_TRUE(fwb::edutainer_lamp::modbus_check_signature(*sig).ok());
}

TEST(SimdevCrosscheck, UdmxEncoderDrivesTheEmulator) {
  FakeClock clock;
  UdmxEmulator dev{clock, UdmxOptions{}};
  auto req = fwb::udmx::encode(fwb::udmx::ChannelRange{0, {255, 0, 128}});
  ASSERT_TRUE(req.ok()) << req.error().message();
  ASSERT_TRUE(dev.control_out(req->setup, req->data).ok());
  EXPECT_NEAR(dev.light_at(0s).b, 128 / 255.0, 1e-9);
}

TEST(SimdevCrosscheck, ModbusMapEncoderDrivesTheDimmers) {
  for (const auto& map : {wirenboard_mrgbw_map(), ledsc_rgbw_map()}) {
    SCOPED_TRACE(map.name);
    FakeClock clock;
    ModbusDimmerEmulator dev{map, clock};
    for (const auto& w : fwb::modbus::encode_colour(map, fwb::Rgbw16{65535, 0, 32768, 0}, 0ms)) {
      const auto s = w.function == fwb::modbus::WriteFunction::fc06 ? dev.write_single(w.address, w.values.at(0))
                                                                     : dev.write_holding(w.address, w.values);
      ASSERT_TRUE(s.ok()) << s.error().message();
    }
    const auto light = dev.light_at(clock.now() + 10s);
    EXPECT_NEAR(light.r, 1.0, 1e-9);
    EXPECT_NEAR(light.g, 0.0, 1e-9);
    EXPECT_NEAR(light.b, 0.5, 0.002);
    const auto [first, count] = fwb::modbus::colour_read_range(map);
    auto regs = dev.read_holding(first, count);
    ASSERT_TRUE(regs.ok());
    auto back = fwb::modbus::decode_colour(map, first, *regs);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->r, 65535);
  }
}

}  // namespace
}  // namespace ae::sim
