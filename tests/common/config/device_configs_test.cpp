// SPDX-License-Identifier: GPL-2.0-or-later
// Device data files (house rule R5) through the one config reader: the USB catalogue, and every
// file in configs/devices/ (read from $AE_SOURCE_DIR) parsing with the loader its kind calls for.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/config/devices/device_configs.h"
#include "firmware_iface/devices/config/catalogue.h"
#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/modbus_map.h"
#include "tests/support/paths.h"

namespace ae::config {
namespace {

using fw::CatalogueEntry;
using fw::UsbIdentity;
using fw::UsbTransport;
using fw::match;
namespace dmx = fw::dmx;
namespace modbus = fw::modbus;

using ::testing::HasSubstr;

// The configs are part of the repository, so a missing folder is a failure, not a skip.
std::filesystem::path configs_dir() { return ae::test::source_path("configs/devices"); }

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr const char* kCatalogue = R"toml(
[[device]]
driver = "udmx"
name = "uDMX"
vendor_id = 0x16C0
product_id = 0x05DC
manufacturer = "www.anyma.ch"
product = "uDMX"
transport = "usb_control"

[[device]]
driver = "vusb_generic"
name = "any V-USB device"
vendor_id = 0x16C0
product_id = 0x05DC
transport = "usb_control"

[[device]]
driver = "blink1"
name = "blink(1)"
vendor_id = 0x27B8
product_id = 0x01ED
usage_page = 0xFF00
transport = "hid_feature"
)toml";

TEST(Catalogue, MatchesMostSpecificEntry) {
  auto cat = parse_catalogue(kCatalogue, "cat.toml");
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  ASSERT_EQ(cat->size(), 3U);
  const CatalogueEntry* udmx = match(*cat, {0x16C0, 0x05DC, std::nullopt, "uDMX", "www.anyma.ch"});
  ASSERT_NE(udmx, nullptr);
  EXPECT_EQ(udmx->driver, "udmx");
  const CatalogueEntry* other = match(*cat, {0x16C0, 0x05DC, std::nullopt, "USBasp", "www.fischl.de"});
  ASSERT_NE(other, nullptr);
  EXPECT_EQ(other->driver, "vusb_generic");
  EXPECT_EQ(match(*cat, {0x27B8, 0x01ED, 0xFF01, "", ""}), nullptr);  // wrong usage page
  const CatalogueEntry* blink = match(*cat, {0x27B8, 0x01ED, 0xFF00, "blink(1) mk3", "ThingM"});
  ASSERT_NE(blink, nullptr);
  EXPECT_EQ(blink->transport, UsbTransport::hid_feature);
  EXPECT_EQ(blink->line, 18);
}

TEST(Catalogue, RejectsDuplicatesAndBadFields) {
  std::string dup = kCatalogue;
  dup += "[[device]]\ndriver = \"x\"\nname = \"again\"\nvendor_id = 0x27B8\nproduct_id = 0x01ED\nusage_page = 0xFF00\n"
         "transport = \"hid_feature\"\n";
  auto d = parse_catalogue(dup, "cat.toml");
  ASSERT_FALSE(d.ok());
  EXPECT_THAT(d.error().message(), HasSubstr("has the same match as \"blink(1)\" (line 18)"));
  auto t = parse_catalogue("[[device]]\ndriver = \"x\"\nname = \"y\"\nvendor_id = 1\nproduct_id = 2\ntransport = \"serial\"\n",
                           "cat.toml");
  ASSERT_FALSE(t.ok());
  EXPECT_THAT(t.error().message(), HasSubstr("cat.toml:6:13: device[1].transport: transport \"serial\""));
  auto empty = parse_catalogue("# nothing\n", "cat.toml");
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message(), HasSubstr("no [[device]] tables"));
  auto typo = parse_catalogue("[[device]]\ndriver = \"x\"\nname = \"y\"\nvendor_id = 1\nproduct_id = 2\ntransport = \"hid_output\"\n"
                              "prodcut = \"z\"\n", "cat.toml");
  ASSERT_FALSE(typo.ok());
  EXPECT_THAT(typo.error().message(), HasSubstr("cat.toml:7:1: unknown key \"device[1].prodcut\" (did you mean \"product\"?)"));
  EXPECT_EQ(typo.error().kind(), ErrorKind::invalid_input);
  auto vid = parse_catalogue("[[device]]\ndriver = \"x\"\nname = \"y\"\nvendor_id = 0x10000\nproduct_id = 2\n", "cat.toml");
  ASSERT_FALSE(vid.ok());
  EXPECT_THAT(vid.error().message(), HasSubstr("cat.toml:4:13: device[1].vendor_id: 65536 is out of range: must be between 0 and 65535"));
}

TEST(Catalogue, FamilyDefaultsToTheDriverAndIsChecked) {
  auto cat = parse_catalogue(std::string(kCatalogue) +
                                 "[[device]]\ndriver = \"embrava\"\nname = \"Blynclight\"\nvendor_id = 0x2C0D\n"
                                 "product_id = 1\ntransport = \"hid_output\"\nfamily = \"blynclight\"\n",
                             "cat.toml");
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  EXPECT_EQ(cat->at(0).family, "");  // usb_control: addressed by its driver's own form
  EXPECT_EQ(cat->at(2).family, "blink1");
  EXPECT_EQ(cat->at(3).family, "blynclight");
  EXPECT_EQ(cat->at(3).driver, "embrava");

  const std::string head =
      "[[device]]\ndriver = \"x\"\nname = \"y\"\nvendor_id = 1\nproduct_id = 2\ntransport = \"hid_output\"\n";
  for (const char* bad : {"Blync", "blync-light", "9lives", "", "a b"}) {
    auto r = parse_catalogue(head + "family = \"" + bad + "\"\n", "cat.toml");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(r.error().message(), HasSubstr("cat.toml:7:10: device[1].family: family \"" + std::string(bad) +
                                               "\" must be a lowercase identifier"));
  }
  auto number = parse_catalogue(head + "family = 3\n", "cat.toml");
  ASSERT_FALSE(number.ok());
  EXPECT_THAT(number.error().message(), HasSubstr("cat.toml:7:10: device[1].family: expected a string"));
  auto two = parse_catalogue(head +
                                 "family = \"lamp\"\n[[device]]\ndriver = \"z\"\nname = \"w\"\nvendor_id = 1\n"
                                 "product_id = 3\ntransport = \"hid_output\"\nfamily = \"lamp\"\n",
                             "cat.toml");
  ASSERT_FALSE(two.ok());
  EXPECT_THAT(
      two.error().message(),
      HasSubstr("cat.toml:14:10: device[2].family: family \"lamp\" is served by driver \"x\" (line 1), not \"z\""));
  auto usb = parse_catalogue(
      "[[device]]\ndriver = \"udmx\"\nname = \"u\"\nvendor_id = 1\nproduct_id = 2\n"
      "transport = \"usb_control\"\nfamily = \"dmx\"\n",
      "cat.toml");
  ASSERT_FALSE(usb.ok());
  EXPECT_THAT(usb.error().message(),
              HasSubstr("cat.toml:7:10: device[1].family: family given for a usb_control device"));
}

// Every file in configs/devices parses with the loader for its kind: the catalogue, the DMX
// fixture list, or (every other file) a Modbus register map.
TEST(DeviceConfigFiles, EveryFileParses) {
  const auto dir = configs_dir();
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    auto doc = read_file(entry.path());
    ASSERT_TRUE(doc.ok()) << doc.error().message();
    const DeviceFileKind kind = kind_of(*doc);
    if (name == "catalogue.toml") {
      EXPECT_EQ(kind, DeviceFileKind::catalogue);
      auto cat = parse_catalogue(*doc);
      ASSERT_TRUE(cat.ok()) << cat.error().message();
      for (const char* driver : {"blink1", "blinkstick", "luxafor", "kuando", "embrava", "delcom", "udmx", "edutainer_lamp"})
        EXPECT_TRUE(std::any_of(cat->begin(), cat->end(), [&](const CatalogueEntry& e) { return e.driver == driver; }))
            << "no catalogue entry for " << driver;
    } else if (name == "dmx-fixtures.toml") {
      EXPECT_EQ(kind, DeviceFileKind::dmx_fixtures);
      auto fixtures = parse_fixture_profiles(*doc);
      ASSERT_TRUE(fixtures.ok()) << fixtures.error().message();
      EXPECT_GE(fixtures->size(), 1U);
    } else {
      EXPECT_EQ(kind, DeviceFileKind::modbus_map);
      auto map = parse_modbus_map(*doc);
      ASSERT_TRUE(map.ok()) << map.error().message();
    }
  }
  EXPECT_GE(files, 5);
}

TEST(DeviceConfigFiles, CatalogueMatchesTheReferenceIds) {
  const auto file = configs_dir() / "catalogue.toml";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  auto cat = parse_catalogue(read(file), "catalogue.toml");
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  // devices.md §3.1-3.6, uDMX firmware, edutainer-lamp.md §2
  const std::vector<std::pair<UsbIdentity, std::string>> devices = {
      {{0x27B8, 0x01ED, 0xFF00, "blink(1) mk2", "ThingM"}, "blink1"},
      {{0x20A0, 0x41E5, 0xFF00, "BlinkStick", "Agile Innovative Ltd"}, "blinkstick"},
      {{0x04D8, 0xF372, std::nullopt, "LUXAFOR FLAG", ""}, "luxafor"},
      {{0x27BB, 0x3BCD, std::nullopt, "Busylight UC Omega", ""}, "kuando"},
      {{0x04D8, 0xF848, std::nullopt, "Busylight", ""}, "kuando"},
      {{0x2C0D, 0x000C, std::nullopt, "Blynclight Plus", ""}, "embrava"},
      {{0x047F, 0xD005, std::nullopt, "Plantronics", ""}, "embrava"},
      {{0x0FC5, 0xB080, std::nullopt, "USB IO", "Delcom"}, "delcom"},
      {{0x16C0, 0x05DC, std::nullopt, "uDMX", "www.anyma.ch"}, "udmx"},
      {{0x1209, 0x0001, 0xFF00, "Edutainer Lamp RGBW", "maker"}, "edutainer_lamp"},
  };
  for (const auto& [id, driver] : devices) {
    const CatalogueEntry* e = match(*cat, id);
    ASSERT_NE(e, nullptr) << driver;
    EXPECT_EQ(e->driver, driver);
  }
  // A V-USB device that is not a uDMX and a pid.codes test device that is not our lamp stay unclaimed.
  EXPECT_EQ(match(*cat, {0x16C0, 0x05DC, std::nullopt, "USBasp", "www.fischl.de"}), nullptr);
  EXPECT_EQ(match(*cat, {0x1209, 0x0001, 0xFF00, "Someone else", ""}), nullptr);
}

TEST(DeviceConfigFiles, KindComesFromTheParsedTopLevel) {
  // A comment or a string that mentions "driver =" does not make a file a map (the old sniffer
  // looked at lines); a [table] with driver inside does not either.
  auto doc = parse("# driver = \"x\"\nnote = \"scale = 1\"\n[t]\ndriver = \"y\"\n", "k.toml");
  ASSERT_TRUE(doc.ok()) << doc.error().message();
  EXPECT_EQ(kind_of(*doc), DeviceFileKind::unknown);
  auto map = parse("driver = \"modbus_rgb\"\n", "k.toml");
  ASSERT_TRUE(map.ok());
  EXPECT_EQ(kind_of(*map), DeviceFileKind::modbus_map);
}

TEST(DmxFixtures, DuplicatesAndBadProfilesNameTheLine) {
  auto twice = parse_fixture_profiles(
      "[[fixture]]\nname = \"a\"\nfootprint = 3\nchannels = { r = 0 }\n"
      "[[fixture]]\nname = \"a\"\nfootprint = 3\nchannels = { r = 0 }\n", "f.toml");
  ASSERT_FALSE(twice.ok());
  EXPECT_THAT(twice.error().message(), HasSubstr("f.toml:6:8: fixture[2].name: fixture \"a\" is defined twice"));
  auto outside = parse_fixture_profiles("[[fixture]]\nname = \"a\"\nfootprint = 2\nchannels = { r = 5 }\n", "f.toml");
  ASSERT_FALSE(outside.ok());
  EXPECT_THAT(outside.error().message(), HasSubstr("f.toml:1:1: fixture[1]: dmx fixture \"a\": slot 5 is outside the footprint"));
  auto big = parse_fixture_profiles("[[fixture]]\nname = \"a\"\nfootprint = 1e9\nchannels = { r = 0 }\n", "f.toml");
  ASSERT_FALSE(big.ok());
  EXPECT_THAT(big.error().message(), HasSubstr("f.toml:3:13: fixture[1].footprint: expected a whole number"));
}

}  // namespace
}  // namespace ae::config
