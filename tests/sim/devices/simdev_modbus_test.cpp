// SPDX-License-Identifier: GPL-2.0-or-later
// Map-driven Modbus dimmer emulators (devices.md §6.1) and the Edutainer lamp's register set:
// register writes land per map (G,R,B,W order), fade registers run on the virtual clock, a latch
// holds everything until it is written, bad addresses and values get exceptions. The slave that
// serves them over TCP and RTU is tested in tests/sim/server.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "sim/devices/edutainer_lamp_emulator.h"
#include "sim/devices/map_library.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "tests/support/shared_data.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;
using Regs = std::vector<std::uint16_t>;

void expect_light(const LightState& s, double r, double g, double b, double w, double tol = 1e-6) {
  EXPECT_NEAR(s.r, r, tol);
  EXPECT_NEAR(s.g, g, tol);
  EXPECT_NEAR(s.b, b, tol);
  EXPECT_NEAR(s.w, w, tol);
}

ModbusDimmerOptions wb_options() {
  ModbusDimmerOptions o;
  o.fade_default = 100;  // devices.md: register 13 defaults to 100 (1 s)
  return o;
}

TEST(SimdevModbusDimmer, WirenBoardRegistersAreGreenRedBlueWhite) {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, wb_options()};
  // FC16 at 0: G = 51, R = 102, B = 153, W = 204 (0.2, 0.4, 0.6, 0.8 of 255)
  ASSERT_TRUE(dev.write_holding(0, Regs{51, 102, 153, 204}).ok());
  expect_light(dev.light_at(0s), 0, 0, 0, 0);
  expect_light(dev.light_at(500ms), 0.2, 0.1, 0.3, 0.4);  // half way through the 1 s fade
  expect_light(dev.light_at(1s), 0.4, 0.2, 0.6, 0.8);
  EXPECT_TRUE(dev.fading_at(500ms));
  EXPECT_FALSE(dev.fading_at(1s));
  auto back = dev.read_holding(0, 4);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, (Regs{51, 102, 153, 204}));
}

TEST(SimdevModbusDimmer, FadeRegisterSetsTheTransition) {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, wb_options()};
  ASSERT_TRUE(dev.write_single(13, 50).ok());  // 50 x 10 ms = 500 ms
  ASSERT_TRUE(dev.write_single(1, 255).ok());  // R
  expect_light(dev.light_at(250ms), 0.5, 0, 0, 0);
  expect_light(dev.light_at(500ms), 1, 0, 0, 0);
  clock.advance(2s);
  ASSERT_TRUE(dev.write_single(1, 0).ok());  // fades down from full at t = 2 s
  expect_light(dev.light_at(2250ms), 0.5, 0, 0, 0);
}

TEST(SimdevModbusDimmer, ExceptionsForUnmappedAddressesAndBadValues) {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, wb_options()};
  Registers out;
  EXPECT_EQ(dev.write_registers(4, Regs{1}, false), ModbusException::illegal_data_address);   // nothing at 4
  EXPECT_EQ(dev.write_registers(0, Regs{256}, false), ModbusException::illegal_data_value);   // above scale
  EXPECT_EQ(dev.write_registers(13, Regs{1}, true), ModbusException::illegal_data_value);     // fade min 2
  EXPECT_EQ(dev.write_registers(13, Regs{501}, true), ModbusException::illegal_data_value);   // fade max 500
  EXPECT_EQ(dev.read_registers(RegisterTable::holding, 0, 5, out), ModbusException::illegal_data_address);
  EXPECT_EQ(dev.read_registers(RegisterTable::holding, 0, 126, out), ModbusException::illegal_data_value);
  // A rejected frame changes nothing: R stays 0 although it came before the bad value.
  EXPECT_EQ(dev.write_registers(1, Regs{255, 999}, false), ModbusException::illegal_data_value);
  EXPECT_EQ(dev.holding(1), 0);
  const auto s = dev.write_holding(40, Regs{1});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("exception 2"), std::string::npos) << s.error().message();
}

TEST(SimdevModbusDimmer, WirenBoardSignatureInInputRegisters) {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock};
  auto sig = dev.read_input(200, 6);
  ASSERT_TRUE(sig.ok());
  EXPECT_EQ(*sig, (Regs{'W', 'B', 'M', 'R', 'G', 'B'}));  // one ASCII character per register
}

TEST(SimdevModbusDimmer, LedscLatchHoldsEverythingUntilLiveModeIsEnabled) {
  FakeClock clock;
  ModbusDimmerEmulator dev{ledsc_rgbw_map(), clock};
  ASSERT_TRUE(dev.write_holding(0, Regs{1000, 0, 500, 0, 200}).ok());  // R, G, B, W, transition 200 ms
  clock.advance(1s);
  expect_light(dev.light_at(clock.now()), 0, 0, 0, 0);  // staged only
  ASSERT_TRUE(dev.write_single(5, 1).ok());             // live mode on: apply
  expect_light(dev.light_at(clock.now() + 100ms), 0.5, 0, 0.25, 0);
  expect_light(dev.light_at(clock.now() + 200ms), 1, 0, 0.5, 0);
  clock.advance(1s);
  ASSERT_TRUE(dev.write_single(1, 1000).ok());  // while live, writes apply at once (with the transition)
  expect_light(dev.light_at(clock.now() + 200ms), 1, 1, 0.5, 0);
  ASSERT_TRUE(dev.write_single(5, 0).ok());     // arm again: staged
  ASSERT_TRUE(dev.write_single(0, 0).ok());
  expect_light(dev.light_at(clock.now() + 1s), 1, 1, 0.5, 0);
  EXPECT_EQ(dev.write_registers(5, Regs{7}, true), ModbusException::illegal_data_value);
}

TEST(SimdevModbusDimmer, UnplugFailsAndReplugPowersOnDark) {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, wb_options()};
  ASSERT_TRUE(dev.write_holding(0, Regs{255, 255, 255}).ok());
  dev.unplug();
  EXPECT_FALSE(dev.read_holding(0, 1).ok());
  EXPECT_FALSE(dev.write_single(0, 1).ok());
  expect_light(dev.light_at(5s), 0, 0, 0, 0);
  dev.replug();
  EXPECT_EQ(dev.holding(0), 0);
  EXPECT_EQ(dev.holding(13), 100);
}

TEST(SimdevModbusLamp, CommitAppliesTheFrameAndReadsZero) {
  FakeClock clock;
  EdutainerLampModbusEmulator dev{clock};
  // R, G, B, W, fade 1000 ms, mode 0 (external), commit 1
  ASSERT_TRUE(dev.write_holding(0, Regs{65535, 0, 0, 0, 1000, 0, 1}).ok());
  expect_light(dev.light_at(500ms), 0.5, 0, 0, 0);
  auto hold = dev.read_holding(0, 7);
  ASSERT_TRUE(hold.ok());
  EXPECT_EQ((*hold)[6], 0);
  ASSERT_TRUE(dev.write_holding(0, Regs{0, 65535}).ok());  // no commit: nothing changes
  expect_light(dev.light_at(5s), 1, 0, 0, 0);
  auto sig = dev.read_input(100, 3);
  ASSERT_TRUE(sig.ok());
  EXPECT_EQ(*sig, (Regs{0x4145, 0x4C41, 0x4D50}));  // "AE" "LA" "MP", high byte first
  EXPECT_FALSE(dev.write_holding(13, Regs{1}).ok());
  EXPECT_FALSE(dev.write_single(5, 2).ok());  // mode 2 does not exist
}

TEST(SimdevModbusLamp, WatchdogRegistersFallBackToSafe) {
  FakeClock clock;
  EdutainerLampModbusEmulator dev{clock};
  ASSERT_TRUE(dev.write_holding(0, Regs{65535, 65535, 65535, 0, 0, 0, 1}).ok());
  ASSERT_TRUE(dev.write_holding(7, Regs{20, 0, 0, 0, 65535, 0}).ok());  // 2 s, safe = white channel only
  auto status = dev.read_input(0, 12);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ((*status)[0], 0x0100);  // protocol 1.0
  EXPECT_EQ((*status)[5], 0x02);    // armed
  EXPECT_EQ((*status)[11], 20);     // 2 s left
  expect_light(dev.light_at(1900ms), 1, 1, 1, 0);
  expect_light(dev.light_at(2100ms), 0, 0, 0, 1);
}

// The configs/devices maps, parsed by the firmware parser, say what devices.md says (our
// hand-written maps above): a cross-check between two independent readings of the reference.
TEST(SimdevModbusMaps, ConfigFilesAgreeWithDevicesMd) {
  const std::filesystem::path dir = ae::test::source_path("configs/devices");
  AE_SKIP_UNLESS_EXISTS(dir / "wirenboard-mrgb.toml");
  auto wb = load_map(dir, "wirenboard-mrgb");
  ASSERT_TRUE(wb.ok()) << wb.error().message();
  const auto ref = wirenboard_mrgbw_map();
  EXPECT_EQ(wb->channels, ref.channels);
  EXPECT_EQ(wb->scale, ref.scale);
  EXPECT_EQ(wb->fade, ref.fade);
  EXPECT_EQ(wb->signature, ref.signature);
  auto ledsc = load_map(dir, "ledsc-rgbw");
  ASSERT_TRUE(ledsc.ok()) << ledsc.error().message();
  const auto lref = ledsc_rgbw_map();
  EXPECT_EQ(ledsc->channels, lref.channels);
  EXPECT_EQ(ledsc->scale, lref.scale);
  EXPECT_EQ(ledsc->fade, lref.fade);
  EXPECT_EQ(ledsc->latch, lref.latch);
  auto maps = list_maps(dir);
  ASSERT_TRUE(maps.ok());
  for (const auto& m : *maps) EXPECT_TRUE(m.error.empty()) << m.id << ": " << m.error;
}

}  // namespace
}  // namespace ae::sim
