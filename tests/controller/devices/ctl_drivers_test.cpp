// SPDX-License-Identifier: GPL-2.0-or-later
// Drivers send exactly the firmware encoders' bytes (through a recording link), the catalogue
// loads and matches, every config parses as TOML 1.0 (toml++), and the committed udev rules
// are what the generator makes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "common/config/devices/device_configs.h"
#include "common/files/read_file.h"
#include "controller/devices/catalogue.h"
#include "controller/devices/recording_links.h"
#include "controller/devices/registry.h"
#include "controller/devices/udev_rules.h"
#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"
#include "tests/support/bytes_matcher.h"
#include "tests/support/paths.h"

namespace ae::controller {
namespace {

using namespace std::chrono_literals;
using ae::test::BytesAre;

std::filesystem::path devices_dir() { return ae::test::source_path("configs/devices"); }

struct Rig {
  RecordingLinks links;
  Catalogue catalogue;
  std::unique_ptr<Driver> driver;
  explicit Rig(const std::string& address, DriverOptions options = {}) {
    auto cat = load_catalogue(devices_dir());
    EXPECT_TRUE(cat.ok()) << (cat.ok() ? "" : cat.error().message());
    if (cat) catalogue = *cat;
    auto a = parse_address(address);
    EXPECT_TRUE(a.ok());
    options.modbus_check_signature = false;
    auto d = make_driver(default_registry(), *a, DriverContext{links, catalogue, devices_dir(), options});
    EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message());
    if (d) driver = std::move(*d);
    EXPECT_TRUE(driver->open().ok());
  }
};

const fw::Rgbw16 kOrange = fw::to_rgbw16(fw::Rgb8{255, 128, 0});

TEST(CtlDrivers, Blink1SetAndFadeAreTheEncoderBytes) {
  Rig rig{"blink1:2000ab12"};
  ASSERT_TRUE(rig.driver->write({kOrange, 0ms}).ok());
  ASSERT_TRUE(rig.driver->write({kOrange, 500ms}).ok());
  ASSERT_EQ(rig.links.calls().size(), 2u);
  EXPECT_EQ(rig.links.calls()[0].op, RecordedCall::Op::hid_feature);
  EXPECT_THAT(rig.links.calls()[0].bytes, BytesAre(fw::blink1::encode(fw::blink1::SetNow{{255, 128, 0}})));
  EXPECT_THAT(rig.links.calls()[1].bytes, BytesAre(fw::blink1::encode(fw::blink1::FadeTo{{255, 128, 0}, 500ms, 0})));
  EXPECT_EQ(rig.driver->name(), "blink1 2000ab12");
}

TEST(CtlDrivers, Blink1ReadDecodesTheReplyAndNamesTheDeviceOnError) {
  Rig rig{"blink1:2000ab12"};
  // reply `01 72 R G B Th Tl n` (devices.md §3.1)
  rig.links.queue_reply({0x01, 0x72, 0x10, 0x20, 0x30, 0x00, 0x32, 0x01, 0x00});
  auto c = rig.driver->read();
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(*c, fw::to_rgbw16(fw::Rgb8{0x10, 0x20, 0x30}));
  rig.links.queue_reply({0x01, 0x72, 0x00, 0x00});  // truncated
  auto bad = rig.driver->read();
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message().rfind("failed to read blink1 2000ab12: ", 0), 0u) << bad.error().message();
  auto none = rig.driver->read();  // no reply at all
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message().rfind("failed to read blink1 2000ab12: ", 0), 0u) << none.error().message();
}

TEST(CtlDrivers, KuandoColourAndKeepAliveAreOutputReports) {
  Rig rig{"kuando"};
  ASSERT_TRUE(rig.driver->write({kOrange, 0ms}).ok());
  ASSERT_TRUE(rig.driver->keep_alive().ok());
  ASSERT_EQ(rig.links.calls().size(), 2u);
  EXPECT_EQ(rig.links.calls()[0].op, RecordedCall::Op::hid_output);
  EXPECT_THAT(rig.links.calls()[0].bytes, BytesAre(fw::kuando::encode(fw::kuando::steady_colour({100, 50, 0}))));
  EXPECT_THAT(rig.links.calls()[1].bytes, BytesAre(fw::kuando::encode(fw::kuando::keep_alive(15))));
  EXPECT_EQ(rig.driver->capabilities().keepalive, 10s);
  EXPECT_EQ(rig.driver->capabilities().channel_max, 100u);
}

TEST(CtlDrivers, LuxaforIsAnOutputReport) {
  Rig rig{"luxafor"};
  ASSERT_TRUE(rig.driver->write({kOrange, 0ms}).ok());
  EXPECT_THAT(rig.links.calls().at(0).bytes,
              BytesAre(fw::luxafor::encode(fw::luxafor::Static{fw::luxafor::kAllLeds, {255, 128, 0}})));
}

TEST(CtlDrivers, EdutainerLampOverHidAndModbus) {
  Rig hid{"hid:1209:0001"};
  ASSERT_TRUE(hid.driver->write({kOrange, 250ms}).ok());
  EXPECT_THAT(hid.links.calls().at(0).bytes,
              BytesAre(fw::edutainer_lamp::encode(fw::edutainer_lamp::SetLevels{kOrange, 250ms})));
  Rig mb{"modbus-tcp://127.0.0.1:1502/1?map=edutainer-lamp"};
  ASSERT_TRUE(mb.driver->write({kOrange, 250ms}).ok());
  const auto expected = fw::edutainer_lamp::modbus_encode(fw::edutainer_lamp::SetLevels{kOrange, 250ms});
  ASSERT_EQ(mb.links.calls().size(), 1u);
  EXPECT_EQ(mb.links.calls()[0].op, RecordedCall::Op::modbus_write_holding);
  EXPECT_EQ(mb.links.calls()[0].address, expected.address);
  EXPECT_EQ(mb.links.calls()[0].registers, expected.values);
}

TEST(CtlDrivers, ModbusMapDriverWritesTheMapsRegisterWrites) {
  Rig rig{"modbus-tcp://127.0.0.1:1502/1?map=wirenboard-mrgb"};
  ASSERT_TRUE(rig.driver->write({kOrange, 1000ms}).ok());
  auto text = files::read_file(devices_dir() / "wirenboard-mrgb.toml");
  ASSERT_TRUE(text.ok());
  auto map = config::parse_modbus_map(*text, "wirenboard-mrgb.toml");
  ASSERT_TRUE(map.ok());
  const auto writes = fw::modbus::encode_colour(*map, kOrange, 1000ms);
  ASSERT_EQ(rig.links.calls().size(), writes.size());
  for (std::size_t i = 0; i < writes.size(); ++i) {
    EXPECT_EQ(rig.links.calls()[i].address, writes[i].address);
    EXPECT_EQ(rig.links.calls()[i].registers, writes[i].values);
  }
}

TEST(CtlDrivers, UdmxIsOneControlTransfer) {
  Rig rig{"udmx/4"};
  ASSERT_TRUE(rig.driver->write({kOrange, 0ms}).ok());
  auto expected = fw::udmx::encode(fw::udmx::ChannelRange{3, {255, 128, 0}});
  ASSERT_TRUE(expected.ok());
  ASSERT_EQ(rig.links.calls().size(), 1u);
  EXPECT_EQ(rig.links.calls()[0].setup, expected->setup);
  EXPECT_THAT(rig.links.calls()[0].bytes, BytesAre(expected->data));
  EXPECT_EQ(rig.driver->capabilities().refresh, 800ms);
}

TEST(CtlDrivers, OlaSetsThreeChannelsOfItsUniverse) {
  Rig rig{"ola:7/508?port=9011"};
  EXPECT_EQ(rig.driver->name(), "ola:7/508?port=9011");
  ASSERT_TRUE(rig.driver->write({kOrange, 0ms}).ok());
  ASSERT_TRUE(rig.driver->write({fw::Rgbw16{0, 0, 0, fw::kLevelMax}, 0ms}).ok());  // white folded into R, G, B
  ASSERT_EQ(rig.links.calls().size(), 2u);
  EXPECT_EQ(describe(rig.links.calls()[0]), "dmx 7/508 = ff 80 00");
  EXPECT_EQ(describe(rig.links.calls()[1]), "dmx 7/508 = ff ff ff");
  const Capabilities& caps = rig.driver->capabilities();
  EXPECT_EQ(caps.channel_max, 255u);
  EXPECT_FALSE(caps.device_fade);
  EXPECT_FALSE(caps.has_white);
  EXPECT_EQ(caps.refresh, 1000ms);  // DMX receivers count silence as loss
  EXPECT_FALSE(rig.driver->read().ok());
}

// A fade the device cannot run was clamped silently (1 h sent as 655 s, 65.5 s, 5 s): refused now.
TEST(CtlDrivers, FadesLongerThanTheDeviceCanAreRefusedNotClamped) {
  const struct {
    const char* address;
    Millis longest;
  } cases[] = {
      {"blink1", 655350ms},
      {"hid:1209:0001", 65535ms},
      {"modbus-tcp://127.0.0.1:1502/1?map=edutainer-lamp", 65535ms},
      {"modbus-tcp://127.0.0.1:1502/1?map=wirenboard-mrgb", 5000ms},
  };
  for (const auto& c : cases) {
    Rig rig{c.address};
    EXPECT_EQ(rig.driver->capabilities().max_device_fade, c.longest) << c.address;
    EXPECT_TRUE(rig.driver->write({kOrange, c.longest}).ok()) << c.address;
    rig.links.clear();
    const Status s = rig.driver->write({kOrange, 3600000ms});
    ASSERT_FALSE(s.ok()) << c.address;
    EXPECT_EQ(s.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(s.error().message().find("fade 3600000 ms is longer than the " + std::to_string(c.longest.count()) +
                                       " ms the device can run"),
              std::string::npos)
        << s.error().message();
    EXPECT_TRUE(rig.links.calls().empty()) << c.address << ": nothing may be sent";
    EXPECT_FALSE(rig.driver->write({kOrange, -5ms}).ok()) << c.address;
  }
}

TEST(CtlDrivers, Blink1TickleOutsideTheWatchdogRangeIsRefused) {
  for (const Millis bad : {-5ms, 5ms, 655360ms}) {
    DriverOptions opt;
    opt.blink1_tickle = bad;
    Rig rig{"blink1", opt};
    const Status s = rig.driver->keep_alive();
    ASSERT_FALSE(s.ok()) << bad.count();
    EXPECT_EQ(s.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(s.error().message().find("is not in 10-655350 ms"), std::string::npos) << s.error().message();
    EXPECT_TRUE(rig.links.calls().empty());
  }
  DriverOptions opt;
  opt.blink1_tickle = 2000ms;
  Rig rig{"blink1", opt};
  EXPECT_TRUE(rig.driver->keep_alive().ok());
}

TEST(CtlDrivers, UnknownMapIsAClearError) {
  RecordingLinks links;
  Catalogue cat;
  auto a = parse_address("modbus-tcp://127.0.0.1:1502/1?map=nope");
  auto d = make_driver(default_registry(), *a, DriverContext{links, cat, devices_dir(), {}});
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message().find("failed to set up modbus-tcp://127.0.0.1:1502/1: unknown map \"nope\""),
            std::string::npos)
      << d.error().message();
}

TEST(CtlDrivers, RegistryWithOneDriver) {
  RecordingLinks links;
  Catalogue cat;
  const RegistryEntry only[] = {default_registry().back()};  // "sim"
  auto sim = make_driver(only, *parse_address("sim:desk"), DriverContext{links, cat, devices_dir(), {}});
  ASSERT_TRUE(sim.ok());
  EXPECT_FALSE(make_driver(only, *parse_address("blink1"), DriverContext{links, cat, devices_dir(), {}}).ok());
}

// Family names are catalogue data: the address names the family, the catalogue its driver.
TEST(CtlDrivers, FamiliesComeFromTheCatalogue) {
  auto cat = load_catalogue(devices_dir());
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  EXPECT_EQ(cat->families(), (std::vector<std::string>{"blink1", "blinkstick", "luxafor", "kuando", "blynclight",
                                                       "delcom", "edutainer_lamp"}));
  for (const auto& family : cat->families()) {
    auto a = parse_address(family);
    ASSERT_TRUE(a.ok()) << family;
    auto driver = driver_for(*a, *cat);
    ASSERT_TRUE(driver.ok()) << driver.error().message();
    EXPECT_EQ(*driver, cat->first_of_family(family)->driver);
  }
  EXPECT_EQ(*driver_for(*parse_address("blynclight"), *cat), "embrava");
  EXPECT_EQ(cat->ids_of_family("blynclight"), cat->ids_for("embrava"));
  EXPECT_TRUE(cat->ids_of_family("embrava").empty());  // the driver name is not an address

  RecordingLinks links;
  auto blync =
      make_driver(default_registry(), *parse_address("blynclight:B1"), DriverContext{links, *cat, devices_dir(), {}});
  ASSERT_TRUE(blync.ok()) << blync.error().message();
  EXPECT_EQ((*blync)->name(), "blynclight B1");

  auto unknown =
      make_driver(default_registry(), *parse_address("blinky:12"), DriverContext{links, *cat, devices_dir(), {}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().kind(), ErrorKind::not_found);
  EXPECT_NE(unknown.error().message().find(
                "failed to set up blinky 12: unknown device family \"blinky\" (" + cat->source.string() +
                " lists blink1, blinkstick, luxafor, kuando, blynclight, delcom, edutainer_lamp)"),
            std::string::npos)
      << unknown.error().message();
  // The embrava driver serves the family, not its own name.
  EXPECT_FALSE(
      make_driver(default_registry(), *parse_address("embrava"), DriverContext{links, *cat, devices_dir(), {}}).ok());
}

TEST(CtlCatalogue, LoadsAndMatches) {
  auto cat = load_catalogue(devices_dir());
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  EXPECT_EQ(cat->ids_for("kuando").size(), 6u);
  EXPECT_EQ(cat->ids_for("blink1"), (std::vector<UsbId>{{0x27B8, 0x01ED}}));
  const auto* e = cat->match({0x27B8, 0x01ED, 0xFF00, "blink(1) mk3", "ThingM"});
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->driver, "blink1");
  EXPECT_EQ(cat->match({0x1234, 0x5678, std::nullopt, "", ""}), nullptr);
  EXPECT_FALSE(load_catalogue("/nonexistent").ok());
}

TEST(CtlCatalogue, EveryDeviceConfigIsToml10) {
  for (const auto& f : std::filesystem::directory_iterator(devices_dir())) {
    if (f.path().extension() != ".toml") continue;
    SCOPED_TRACE(f.path().string());
    try {
      (void)toml::parse_file(f.path().string());
    } catch (const toml::parse_error& e) {
      ADD_FAILURE() << e.description() << " at line " << e.source().begin.line;
    }
  }
}

TEST(CtlUdevRules, CommittedFileIsUpToDate) {
  auto cat = load_catalogue(devices_dir());
  ASSERT_TRUE(cat.ok());
  auto committed = files::read_file(ae::test::source_path("configs/udev") / kUdevRulesFile);
  ASSERT_TRUE(committed.ok());
  auto generated = generate_udev_rules(*cat, kDefaultLightsGroup);
  ASSERT_TRUE(generated.ok()) << generated.error().message();
  EXPECT_EQ(*committed, *generated)
      << "regenerate: edutainerctl udev-rules --output configs/udev/70-edutainer-lights.rules";
}

TEST(CtlUdevRules, CoversUsbAndHidrawWithAGroup) {
  auto cat = load_catalogue(devices_dir());
  ASSERT_TRUE(cat.ok());
  auto generated = generate_udev_rules(*cat, "plugdev");
  ASSERT_TRUE(generated.ok()) << generated.error().message();
  const std::string& rules = *generated;
  EXPECT_NE(rules.find(R"(SUBSYSTEM=="usb", ATTR{idVendor}=="27b8", ATTR{idProduct}=="01ed", GROUP="plugdev", MODE="0660")"),
            std::string::npos);
  EXPECT_NE(rules.find(R"(KERNEL=="hidraw*", SUBSYSTEM=="hidraw", ATTRS{idVendor}=="27b8", ATTRS{idProduct}=="01ed", GROUP="plugdev", MODE="0660")"),
            std::string::npos);
  EXPECT_EQ(rules.find("uaccess"), std::string::npos);
}

// The rules are installed as root: `--group 'x", RUN+="/bin/true'` wrote a RUN rule.
TEST(CtlUdevRules, RefusesEveryValueThatCouldAddAKey) {
  auto cat = load_catalogue(devices_dir());
  ASSERT_TRUE(cat.ok());
  for (const char* bad : {"x\", RUN+=\"/bin/true", "", "Plugdev", "9lives", "a b", "a\nb", "back\\slash",
                          "abcdefghijklmnopqrstuvwxyzabcdefg"}) {
    auto r = generate_udev_rules(*cat, bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(r.error().message().find("is not a group name"), std::string::npos) << r.error().message();
  }
  EXPECT_TRUE(generate_udev_rules(*cat, "_lights-2").ok());

  Catalogue hostile = *cat;
  hostile.entries.at(0).name = "lamp\nRUN+=\"/bin/true\"";
  auto named = generate_udev_rules(hostile, "plugdev");
  ASSERT_FALSE(named.ok());
  EXPECT_NE(named.error().message().find("name"), std::string::npos) << named.error().message();
  hostile = *cat;
  for (auto& e : hostile.entries)
    if (e.transport == fw::UsbTransport::usb_control) e.product = "uDMX\", RUN+=\"/bin/true";
  EXPECT_FALSE(generate_udev_rules(hostile, "plugdev").ok());
}

}  // namespace
}  // namespace ae::controller
