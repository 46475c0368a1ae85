// SPDX-License-Identifier: GPL-2.0-or-later
// EmulatorLinks: lights built from the catalogue (the drivers and Writer of controller/devices)
// drive the sim/devices emulators in process. A colour set on the Light shows in the emulator's
// light for a HID family (blink(1)), uDMX and a Modbus map (Wiren Board); unplugging through the
// provider gives ErrorKind::device_gone, and after a replug (a power cycle: dark) the Writer
// reopens and replays the state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "controller/devices/address.h"
#include "controller/devices/button.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/light.h"
#include "controller/devices/registry.h"
#include "sim/devices/blink1_emulator.h"
#include "sim/devices/map_library.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/devices/udmx_emulator.h"
#include "sim/links/emulator_links.h"
#include "tests/support/paths.h"

namespace ae::sim {
namespace {

using namespace std::chrono_literals;

std::filesystem::path devices_dir() { return ae::test::source_dir() / "configs" / "devices"; }

const fw::Rgbw16 kRed{65535, 0, 0, 0};
const fw::Rgbw16 kBlue{0, 0, 65535, 0};

/// The catalogue, the provider and a way to build drivers from addresses.
struct Rig {
  FakeClock clock;
  EmulatorLinks links;
  controller::Catalogue catalogue;
  Rig() {
    auto cat = controller::load_catalogue(devices_dir());
    EXPECT_TRUE(cat.ok()) << (cat.ok() ? "" : cat.error().message());
    if (cat) catalogue = *cat;
  }
  UsbId first_id(std::string_view driver) const {
    const auto ids = catalogue.ids_for(driver);
    EXPECT_FALSE(ids.empty()) << driver;
    return ids.empty() ? UsbId{} : ids.front();
  }
  std::unique_ptr<controller::Driver> driver(const std::string& address) {
    auto a = controller::parse_address(address);
    EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message());
    if (!a) return nullptr;
    auto d = controller::make_driver(controller::default_registry(), *a,
                                     controller::DriverContext{links, catalogue, devices_dir(), {}});
    EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message());
    return d ? std::move(*d) : nullptr;
  }
};

/// Tick `light` on a fake steady time (and the emulators' virtual clock alongside) until `done`
/// holds or `limit` has passed; true when it held.
bool tick_until(controller::Light& light, FakeClock& clock, ClockTime& now, const std::function<bool()>& done,
                std::chrono::milliseconds limit = 30s) {
  const ClockTime end = now + limit;
  while (now < end) {
    (void)light.tick(now);
    if (done()) return true;
    now += 10ms;
    clock.advance(10ms);
  }
  return false;
}

bool shows(const LightState& s, double r, double g, double b) {
  return std::abs(s.r - r) < 1e-3 && std::abs(s.g - g) < 1e-3 && std::abs(s.b - b) < 1e-3;
}

/// The whole story for one device: set shows, unplug is device_gone, replug replays.
void set_unplug_replug(Rig& rig, EmulatedDevice& emulator, const std::string& address) {
  // The driver directly: an unplugged device's write is device_gone (the Writer closes and
  // reopens on that kind), and a reopen finds nothing until the replug.
  {
    auto d = rig.driver(address);
    ASSERT_TRUE(d);
    ASSERT_TRUE(d->open().ok());
    ASSERT_TRUE(d->write({kBlue, 0ms}).ok());
    rig.clock.advance(100ms);  // past a Modbus dimmer's minimum fade
    EXPECT_TRUE(shows(emulator.light_at(rig.clock.now()), 0, 0, 1)) << address;
    rig.links.unplug(emulator);
    const Status st = d->write({kRed, 0ms});
    ASSERT_FALSE(st.ok()) << address;
    EXPECT_EQ(st.error().kind(), ErrorKind::device_gone) << st.error().message();
    const Status reopened = d->open();
    ASSERT_FALSE(reopened.ok());
    EXPECT_EQ(reopened.error().kind(), ErrorKind::not_found) << reopened.error().message();
    rig.links.replug(emulator);
    EXPECT_TRUE(shows(emulator.light_at(rig.clock.now()), 0, 0, 0)) << "replug is a power cycle";
  }
  // A Light: the Writer keeps the state through the unplug and replays it on the new link.
  auto d = rig.driver(address);
  ASSERT_TRUE(d);
  controller::Light light{std::move(d), rig.clock};
  ClockTime now{std::chrono::seconds{1000}};
  light.set(kRed);
  ASSERT_TRUE(tick_until(light, rig.clock, now, [&] { return shows(emulator.light_at(rig.clock.now()), 1, 0, 0); }))
      << address << ": " << light.health().last_error;
  EXPECT_EQ(light.health().state, controller::HealthState::ok);

  rig.links.unplug(emulator);
  light.set(kRed);  // the next write finds the device gone (an idle writer with no refresh sends nothing)
  ASSERT_TRUE(tick_until(light, rig.clock, now, [&] {
    return light.health().state == controller::HealthState::disconnected;
  })) << address;
  // The write failed (device gone: "unplugged"), then reopens find nothing ("plugged in").
  EXPECT_NE(light.health().last_error.find("plugged"), std::string::npos) << light.health().last_error;

  rig.links.replug(emulator);  // dark again
  ASSERT_TRUE(tick_until(light, rig.clock, now, [&] { return shows(emulator.light_at(rig.clock.now()), 1, 0, 0); }))
      << address << ": not replayed; " << light.health().last_error;
  EXPECT_EQ(light.health().state, controller::HealthState::ok);
  EXPECT_GE(light.stats().opens, 2u);
}

TEST(SimLinks, Blink1FromTheCatalogue) {
  Rig rig;
  Blink1Emulator blink1{rig.clock};
  rig.links.add_hid(rig.first_id("blink1"), "2000ab12", blink1);
  set_unplug_replug(rig, blink1, "blink1:2000ab12");
}

TEST(SimLinks, UdmxFixture) {
  Rig rig;
  UdmxOptions options;
  options.fixtures = {DmxFixture{"par", 1, "RGB", DmxFixture::OnLoss::blackout}};
  UdmxEmulator udmx{rig.clock, options};
  rig.links.add_usb(rig.first_id("udmx"), std::nullopt, udmx);
  set_unplug_replug(rig, udmx, "udmx/1");
}

TEST(SimLinks, WirenBoardModbusMap) {
  Rig rig;
  auto map = load_map(devices_dir(), "wirenboard-mrgb");
  ASSERT_TRUE(map.ok()) << map.error().message();
  ModbusDimmerEmulator dimmer{*map, rig.clock, {}};
  ModbusEndpoint at;
  at.host = "10.0.0.7";
  at.port = 502;
  at.unit = 1;
  rig.links.add_modbus(at, dimmer);
  set_unplug_replug(rig, dimmer, "modbus-tcp://10.0.0.7:502/1?map=wirenboard-mrgb");
}

// A visitor button wired to the dimmer's discrete input 0 (and its coil 0): press and release
// show in poll(), an unplug is a lost link and after the replug the button reopens by itself.
TEST(SimLinks, ButtonOnTheDimmer) {
  Rig rig;
  ModbusDimmerEmulator dimmer{wirenboard_mrgbw_map(), rig.clock, {}};
  ModbusEndpoint at;
  at.host = "10.0.0.7";
  at.port = 502;
  at.unit = 1;
  rig.links.add_modbus(at, dimmer);
  auto address = controller::parse_button_address("modbus-tcp://10.0.0.7:502/1?discrete=0");
  ASSERT_TRUE(address.ok()) << address.error().message();
  controller::Button button{*address, rig.links, rig.clock};
  auto up = button.poll();
  ASSERT_TRUE(up.ok()) << up.error().message();
  EXPECT_FALSE(*up);
  ASSERT_EQ(dimmer.set_discrete_input(0, true), ModbusException::none);
  auto down = button.poll();
  ASSERT_TRUE(down.ok()) << down.error().message();
  EXPECT_TRUE(*down);

  rig.links.unplug(dimmer);
  auto gone = button.poll();
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error().kind(), ErrorKind::device_gone);
  EXPECT_FALSE(button.is_open());
  rig.links.replug(dimmer);  // a power cycle: released
  rig.clock.advance(1s);     // past the first reconnect delay
  auto back = button.poll();
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_FALSE(*back);

  // The coil of the same unit, written as a master would (FC05 through the PDU path is in
  // tests/sim/server); an input the unit does not have is an exception, and the link stays.
  ASSERT_EQ(dimmer.write_coils(0, Bits{true}), ModbusException::none);
  controller::Button coil{*controller::parse_button_address("modbus-tcp://10.0.0.7:502/1?coil=0"), rig.links,
                          rig.clock};
  auto latched = coil.poll();
  ASSERT_TRUE(latched.ok()) << latched.error().message();
  EXPECT_TRUE(*latched);
  controller::Button missing{*controller::parse_button_address("modbus-tcp://10.0.0.7:502/1?discrete=5"), rig.links,
                             rig.clock};
  auto none = missing.poll();
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("exception 2 (illegal data address)"), std::string::npos)
      << none.error().message();
  EXPECT_TRUE(missing.is_open());
}

TEST(SimLinks, NothingPluggedInIsNotFoundNamingWhatWasAsked) {
  Rig rig;
  Blink1Emulator blink1{rig.clock};
  rig.links.add_hid(rig.first_id("blink1"), "2000ab12", blink1);
  auto other_serial = rig.driver("blink1:99999999");
  ASSERT_TRUE(other_serial);
  const Status st = other_serial->open();
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind(), ErrorKind::not_found);
  EXPECT_NE(st.error().message().find("serial 99999999"), std::string::npos) << st.error().message();
  auto modbus = rig.driver("modbus-tcp://10.0.0.8:502/1?map=wirenboard-mrgb");
  ASSERT_TRUE(modbus);
  EXPECT_FALSE(modbus->open().ok());
  EXPECT_EQ(rig.links.opens(), 0);
}

}  // namespace
}  // namespace ae::sim
