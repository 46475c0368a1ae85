// SPDX-License-Identifier: GPL-2.0-or-later
// The LEDs' emission in the device files: [emission.FAMILY] in the catalogue and [emission] in a
// Modbus map parse into fw::LedEmission, hostile numbers are refused at FILE:LINE, and every
// shipped family and map carries its LEDs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/config/devices/device_configs.h"
#include "tests/support/paths.h"

namespace ae::config {
namespace {

using ::testing::HasSubstr;

constexpr std::string_view kDevices = R"toml([[device]]
driver = "blink1"
name = "blink(1)"
vendor_id = 0x27B8
product_id = 0x01ED
transport = "hid_feature"

[[device]]
driver = "blink1"
name = "blink(1) clone"
vendor_id = 0x27B8
product_id = 0x01EE
transport = "hid_feature"

[[device]]
driver = "kuando"
name = "Busylight"
vendor_id = 0x04D8
product_id = 0xF848
transport = "hid_output"
)toml";

std::string catalogue_with(std::string_view emission) {
  return std::string(kDevices) + "\n[emission.blink1]\n" + std::string(emission);
}

constexpr std::string_view kGood = R"toml(source = "WS2812B datasheet"
gamma = 1.5
red = { peak_nm = 625, fwhm_nm = 18 }
green = { peak_nm = 522, fwhm_nm = 35, power = 0.8 }
blue = { peak_nm = 470, fwhm_nm = 22 }
)toml";

// Line 22 of the catalogue text is "[emission.blink1]"; the emission's keys follow it.
std::string error_of(std::string_view emission) {
  auto cat = parse_catalogue(catalogue_with(emission), "cat.toml");
  EXPECT_FALSE(cat.ok()) << emission;
  if (cat.ok()) return {};
  EXPECT_EQ(cat.error().kind(), ErrorKind::invalid_input);
  return cat.error().message();
}

std::string replaced(std::string_view from, std::string_view to) {
  std::string text(kGood);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(LedEmission, CatalogueFamilyGivesEveryEntryItsLeds) {
  auto cat = parse_catalogue(catalogue_with(kGood), "cat.toml");
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  ASSERT_EQ(cat->size(), 3U);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE((*cat)[i].emission.has_value()) << i;
    const fw::LedEmission& e = *(*cat)[i].emission;
    EXPECT_EQ(e.source, "WS2812B datasheet");
    EXPECT_DOUBLE_EQ(e.gamma, 1.5);
    ASSERT_TRUE(e.channels[0] && e.channels[1] && e.channels[2]);
    EXPECT_FALSE(e.channels[3]);  // no white LED given: none invented
    EXPECT_DOUBLE_EQ(e.channels[0]->peak_nm, 625);
    EXPECT_DOUBLE_EQ(e.channels[1]->fwhm_nm, 35);
    EXPECT_DOUBLE_EQ(e.channels[1]->power, 0.8);
    EXPECT_DOUBLE_EQ(e.channels[2]->power, 1.0);
    EXPECT_EQ(e.line, 22);
  }
  EXPECT_FALSE((*cat)[2].emission.has_value());  // kuando: none given
}

TEST(LedEmission, RefusesHostileNumbersAtTheKey) {
  std::string e = error_of(replaced("peak_nm = 625", "peak_nm = nan"));
  EXPECT_THAT(e, HasSubstr("cat.toml:25:19:"));
  EXPECT_THAT(e, HasSubstr("emission.blink1.red.peak_nm"));
  EXPECT_THAT(e, HasSubstr("nan"));
  EXPECT_THAT(error_of(replaced("peak_nm = 625", "peak_nm = -625")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("peak_nm = 625", "peak_nm = 359")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("peak_nm = 625", "peak_nm = 831")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("peak_nm = 625", "peak_nm = inf")), HasSubstr("not finite"));
  EXPECT_THAT(error_of(replaced("peak_nm = 625", "peak_nm = \"625\"")), HasSubstr("peak_nm"));
  EXPECT_THAT(error_of(replaced("fwhm_nm = 18", "fwhm_nm = 0")), HasSubstr("red.fwhm_nm"));
  EXPECT_THAT(error_of(replaced("fwhm_nm = 18", "fwhm_nm = 1e6")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("power = 0.8", "power = 0")), HasSubstr("green.power"));
  EXPECT_THAT(error_of(replaced("power = 0.8", "power = -1")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("gamma = 1.5", "gamma = 0")), HasSubstr("emission.blink1.gamma"));
  EXPECT_THAT(error_of(replaced("gamma = 1.5", "gamma = -2.2")), HasSubstr("out of range"));
  EXPECT_THAT(error_of(replaced("gamma = 1.5", "gamma = nan")), HasSubstr("nan"));
  EXPECT_THAT(error_of(replaced("gamma = 1.5", "gamma = 1e300")), HasSubstr("out of range"));
}

TEST(LedEmission, RefusesMissingMixedAndUnknownData) {
  EXPECT_THAT(error_of(replaced("source = \"WS2812B datasheet\"", "")), HasSubstr("source"));
  EXPECT_THAT(error_of(replaced("source = \"WS2812B datasheet\"", "source = \"\"")), HasSubstr("where the numbers"));
  EXPECT_THAT(error_of("source = \"x\"\n"), HasSubstr("no LED given"));
  EXPECT_THAT(error_of(std::string(kGood) + "spectrum = \"leds.csv\"\n"), HasSubstr("not both"));
  EXPECT_THAT(error_of("source = \"x\"\nspectrum = \"\"\n"), HasSubstr("empty"));
  EXPECT_THAT(error_of(replaced("fwhm_nm = 18", "fwhm_nm = 18, fwhm = 3")), HasSubstr("fwhm"));  // typo
  EXPECT_THAT(error_of(replaced("red =", "amber =")), HasSubstr("amber"));
  EXPECT_THAT(error_of(replaced("red = { peak_nm = 625, fwhm_nm = 18 }", "red = { peak_nm = 625 }")),
              HasSubstr("fwhm_nm"));
  // An emission for a family no device has is a typo of a family name.
  auto cat = parse_catalogue(std::string(kDevices) + "\n[emission.blink2]\n" + std::string(kGood), "cat.toml");
  ASSERT_FALSE(cat.ok());
  EXPECT_THAT(cat.error().message(), HasSubstr("cat.toml:22:"));
  EXPECT_THAT(cat.error().message(), HasSubstr("no [[device]] has family \"blink2\""));
}

TEST(LedEmission, ModbusMapEmissionAndARelativeSpectrumFile) {
  const std::string map = R"toml(name = "test map"
driver = "modbus_rgb"
scale = 255
channels = { r = 0, g = 1, b = 2 }
[emission]
source = "measured with a spectrometer"
spectrum = "strip.csv"
gamma = 2.2
)toml";
  auto parsed = parse_modbus_map(map, "/etc/edutainer/devices/test-map.toml");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message();
  ASSERT_TRUE(parsed->emission.has_value());
  EXPECT_EQ(parsed->emission->spectrum_file, "/etc/edutainer/devices/strip.csv");  // beside the map
  EXPECT_DOUBLE_EQ(parsed->emission->gamma, 2.2);
  EXPECT_FALSE(parsed->emission->channels[0]);
  auto bad = parse_modbus_map(map + "red = { peak_nm = 630, fwhm_nm = 20 }\n", "map.toml");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr("map.toml:"));
  EXPECT_THAT(bad.error().message(), HasSubstr("not both"));
}

TEST(LedEmission, EveryShippedFamilyAndMapCarriesItsLeds) {
  const auto dir = test::source_path("configs/devices");
  auto doc = read_file(dir / "catalogue.toml");
  ASSERT_TRUE(doc.ok()) << doc.error().message();
  auto cat = parse_catalogue(*doc);
  ASSERT_TRUE(cat.ok()) << cat.error().message();
  for (const fw::CatalogueEntry& e : *cat) {
    if (e.family.empty()) continue;  // usb_control (uDMX): its fixtures are DMX data
    ASSERT_TRUE(e.emission.has_value()) << e.name;
    for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(e.emission->channels[i].has_value()) << e.name << " " << i;
    EXPECT_FALSE(e.emission->source.empty()) << e.name;
  }
  int maps = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    auto file = read_file(entry.path());
    ASSERT_TRUE(file.ok()) << file.error().message();
    if (kind_of(*file) != DeviceFileKind::modbus_map) continue;
    ++maps;
    auto map = parse_modbus_map(*file);
    ASSERT_TRUE(map.ok()) << map.error().message();
    EXPECT_TRUE(map->emission.has_value()) << entry.path();
  }
  EXPECT_GE(maps, 3);
}

}  // namespace
}  // namespace ae::config
