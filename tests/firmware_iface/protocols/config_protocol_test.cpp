// SPDX-License-Identifier: GPL-2.0-or-later
// Device data files (house rule R5): the TOML subset parser, the USB catalogue, and every file in
// configs/devices/ (read from $AE_SOURCE_DIR) parsing with the loader its content calls for.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "firmware_iface/devices/config/catalogue.h"
#include "firmware_iface/devices/config/toml_subset.h"
#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/modbus_map.h"
#include "tests/support/paths.h"

namespace ae::fw {
namespace {

using ::testing::HasSubstr;

// The configs are part of the repository, so a missing folder is a failure, not a skip.
std::filesystem::path configs_dir() { return ae::test::source_path("configs/devices"); }

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TomlSubset, ParsesTheSubset) {
  const char* text =
      "# comment\n"
      "a = 1_000   # trailing comment\n"
      "b = -0x10\n"
      "c = \"x \\\"y\\\"\"\n"
      "d = [1, 2,\n  3,  # multi-line\n]\n"
      "e = { k = true, l = \"v\" }\n"
      "[t]\n"
      "x = 0xFF00\n"
      "[[arr]]\n"
      "n = 1\n"
      "[[arr]]\n"
      "n = 2\n";
  auto doc = toml::parse(text, "s.toml");
  // -0x10 is refused: hex integers cannot be negative in TOML.
  ASSERT_FALSE(doc.ok());
  EXPECT_THAT(doc.error().message(), HasSubstr("s.toml:3: hex integers cannot be negative"));

  std::string fixed = text;
  fixed.replace(fixed.find("-0x10"), 5, "-16");
  auto ok_doc = toml::parse(fixed, "s.toml");
  ASSERT_TRUE(ok_doc.ok()) << ok_doc.error().message();
  toml::Reader r{*ok_doc, "s.toml", 1};
  EXPECT_EQ(*r.integer("a", 0, 10000), 1000);
  EXPECT_EQ(*r.integer("b", -100, 100), -16);
  EXPECT_EQ(*r.string("c"), "x \"y\"");
  const toml::Value* d = r.find("d");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(std::get<toml::Array>(d->data).size(), 3U);
  auto e = r.table("e");
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(*e->boolean("k", false));
  EXPECT_EQ(*e->string("l"), "v");
  auto t = r.table("t");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(*t->integer("x", 0, 0xFFFF), 0xFF00);
  auto arr = r.tables("arr");
  ASSERT_TRUE(arr.ok());
  ASSERT_EQ(arr->size(), 2U);
  EXPECT_EQ(*(*arr)[1].integer("n", 0, 9), 2);
  EXPECT_TRUE(r.finish().ok());
}

TEST(TomlSubset, RejectsWithLineNumbers) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a = 1\na = 2\n", "x.toml:2: duplicate key \"a\""},
      {"a.b = 1\n", "x.toml:1: dotted keys are not supported"},
      {"a = 'lit'\n", "x.toml:1: literal strings"},
      {"a = \"open\n", "x.toml:1: unterminated string"},
      {"\n\na = [1, 2\n", "x.toml:4: unterminated array"},
      {"a = { b = 1\n", "x.toml:1: expected ',' or '}' in inline table"},
      {"a = 1 2\n", "x.toml:1: unexpected '2' after the value"},
      {"[t]\n[t]\n", "x.toml:2: table [t] is defined twice"},
      {"a = 99999999999999999999\n", "x.toml:1: integer out of range"},
      {"a = 1.5\n", "x.toml:1: floats are not supported"},
      {"a = 01\n", "x.toml:1: leading zeros"},
      {"= 1\n", "x.toml:1: expected a key"},
      {"a =\n", "x.toml:1: expected a value"},
  };
  for (const auto& [text, want] : cases) {
    auto doc = toml::parse(text, "x.toml");
    ASSERT_FALSE(doc.ok()) << text;
    EXPECT_THAT(doc.error().message(), HasSubstr(want)) << text;
  }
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
  EXPECT_THAT(t.error().message(), HasSubstr("transport \"serial\""));
  auto vid = parse_catalogue("[[device]]\ndriver = \"x\"\nname = \"y\"\nvendor_id = 0x10000\nproduct_id = 2\n", "cat.toml");
  ASSERT_FALSE(vid.ok());
  EXPECT_THAT(vid.error().message(), HasSubstr("cat.toml:4: \"device[0].vendor_id\" = 65536 is out of range"));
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
    const std::string text = read(entry.path());
    if (name == "catalogue.toml") {
      auto cat = parse_catalogue(text, name);
      ASSERT_TRUE(cat.ok()) << cat.error().message();
      for (const char* driver : {"blink1", "blinkstick", "luxafor", "kuando", "embrava", "delcom", "udmx", "edutainer_lamp"})
        EXPECT_TRUE(std::any_of(cat->begin(), cat->end(), [&](const CatalogueEntry& e) { return e.driver == driver; }))
            << "no catalogue entry for " << driver;
    } else if (name == "dmx-fixtures.toml") {
      auto fixtures = dmx::parse_fixture_profiles(text, name);
      ASSERT_TRUE(fixtures.ok()) << fixtures.error().message();
      EXPECT_GE(fixtures->size(), 1U);
    } else {
      auto map = modbus::parse_modbus_map(text, name);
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

}  // namespace
}  // namespace ae::fw
