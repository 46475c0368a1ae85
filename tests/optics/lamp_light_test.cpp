// SPDX-License-Identifier: GPL-2.0-or-later
// A lamp's drive levels as an optics light: a pure red drive is the red LED light, zero drive
// is dark, levels scale the power, channels add, and bad emission data is refused.
#include "optics/lamp_light.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "optics/cie_tables.h"
#include "tests/optics/block_dye_inks.h"
#include "tests/support/shared_data.h"

namespace ae::optics {
namespace {

using test::block_dye_inks;

constexpr fw::Rgbw16 kRed{fw::kLevelMax, 0, 0, 0};

// The "red-led", "green-led" and "blue-led" lights of light.cpp (color.md §2), plus D50 white.
LampEmission rgbw_lamp() {
  LampEmission lamp;
  lamp.name = "test lamp";
  lamp.channels = {led_channel(630, 20), led_channel(525, 35), led_channel(460, 22), LampChannel{cie_d50(), 1.0}};
  return lamp;
}

TEST(OpticsLampLight, PureRedDriveIsTheRedLedLight) {
  const InkSpectra inks = block_dye_inks();
  auto lamp = lamp_light(rgbw_lamp(), kRed, inks);
  ASSERT_TRUE(lamp.ok()) << lamp.error().message();
  auto led = light_from_spectrum("red-led", gaussian_led(630, 20), inks);
  ASSERT_TRUE(led.ok());
  EXPECT_EQ(lamp->reveals, "red");
  EXPECT_EQ(lamp->name, "test lamp");
  for (std::size_t i = 0; i < kPrimaryCount; ++i) EXPECT_NEAR(lamp->primaries[i], led->primaries[i], 1e-9) << i;
  for (std::size_t i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(lamp->tint[i], led->tint[i]);
  ASSERT_TRUE(lamp->spectrum.has_value());
  for (double nm = 380; nm <= 780; nm += 10) EXPECT_NEAR(lamp->spectrum->at(nm), gaussian_led(630, 20).at(nm), 1e-12) << nm;
}

TEST(OpticsLampLight, ZeroDriveIsDark) {
  auto s = lamp_spectrum(rgbw_lamp(), fw::Rgbw16{});
  ASSERT_TRUE(s.ok());
  for (double v : s->value) EXPECT_EQ(v, 0.0);
  auto light = lamp_light(rgbw_lamp(), fw::Rgbw16{}, block_dye_inks());
  ASSERT_FALSE(light.ok());
  EXPECT_NE(light.error().message().find("lamp \"test lamp\": it is dark at drive 0,0,0,0"), std::string::npos)
      << light.error().message();
}

TEST(OpticsLampLight, LevelsScaleThePowerAndChannelsAdd) {
  const LampEmission lamp = rgbw_lamp();
  auto full = lamp_spectrum(lamp, kRed);
  auto half = lamp_spectrum(lamp, fw::Rgbw16{32768, 0, 0, 0});
  auto green = lamp_spectrum(lamp, fw::Rgbw16{0, fw::kLevelMax, 0, 0});
  auto both = lamp_spectrum(lamp, fw::Rgbw16{fw::kLevelMax, fw::kLevelMax, 0, 0});
  ASSERT_TRUE(full.ok() && half.ok() && green.ok() && both.ok());
  const double ratio = 32768.0 / 65535.0;
  for (double nm : {600.0, 630.0, 650.0}) EXPECT_NEAR(half->at(nm), ratio * full->at(nm), 1e-12) << nm;
  for (double nm = 380; nm <= 780; nm += 5) EXPECT_NEAR(both->at(nm), full->at(nm) + green->at(nm), 1e-12) << nm;
  // The shape, not the power, makes a Light: half drive reveals like full drive.
  auto a = lamp_light(lamp, kRed, block_dye_inks());
  auto b = lamp_light(lamp, fw::Rgbw16{32768, 0, 0, 0}, block_dye_inks());
  ASSERT_TRUE(a.ok() && b.ok());
  for (std::size_t i = 0; i < kPrimaryCount; ++i) EXPECT_NEAR(a->primaries[i], b->primaries[i], 1e-9);
}

TEST(OpticsLampLight, GammaShapesTheResponse) {
  LampEmission lamp = rgbw_lamp();
  lamp.channels[0].gamma = 2.0;
  auto half = lamp_spectrum(lamp, fw::Rgbw16{32768, 0, 0, 0});
  ASSERT_TRUE(half.ok());
  const double r = 32768.0 / 65535.0;
  EXPECT_NEAR(half->at(630), r * r, 1e-9);
}

TEST(OpticsLampLight, ARgbLampHasNoWhite) {
  LampEmission lamp = rgbw_lamp();
  lamp.channels[3] = {};
  auto s = lamp_spectrum(lamp, fw::Rgbw16{0, 0, 0, fw::kLevelMax});
  ASSERT_TRUE(s.ok());
  for (double v : s->value) EXPECT_EQ(v, 0.0);
}

TEST(OpticsLampLight, RefusesBadEmissionData) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  LampEmission lamp = rgbw_lamp();
  lamp.channels[1].gamma = nan;
  auto g = lamp_spectrum(lamp, kRed);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().kind(), ErrorKind::invalid_input);
  EXPECT_NE(g.error().message().find("green channel of lamp \"test lamp\""), std::string::npos) << g.error().message();

  for (const double bad : {nan, inf, -1.0}) {
    LampEmission l = rgbw_lamp();
    l.channels[2].emission.value[100] = bad;
    auto r = lamp_spectrum(l, kRed);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message().find("blue channel"), std::string::npos) << r.error().message();
  }
  LampEmission unordered = rgbw_lamp();
  unordered.channels[0].emission = Spectrum{{500, 400}, {1, 1}};
  EXPECT_FALSE(lamp_spectrum(unordered, kRed).ok());
  LampEmission negative_gamma = rgbw_lamp();
  negative_gamma.channels[3].gamma = -2.2;
  EXPECT_FALSE(lamp_spectrum(negative_gamma, fw::Rgbw16{}).ok()) << "checked whatever the drive";
}

// The catalogue's blink(1) data (configs/devices/catalogue.toml) as parsed.
fw::LedEmission ws2812_data() {
  fw::LedEmission data;
  data.channels = {fw::LedPeak{625, 18, 1.0}, fw::LedPeak{522, 35, 0.5}, fw::LedPeak{470, 22, 1.0}, std::nullopt};
  data.gamma = 2.0;
  data.source = "WS2812B datasheet";
  return data;
}

TEST(OpticsLampEmission, PeaksBecomeGaussianChannelsWithTheirPowerAndGamma) {
  auto lamp = lamp_emission(ws2812_data(), "blink(1)");
  ASSERT_TRUE(lamp.ok()) << lamp.error().message();
  EXPECT_EQ(lamp->name, "blink(1)");
  EXPECT_NEAR(lamp->channels[0].emission.at(625), 1.0, 1e-9);
  EXPECT_NEAR(lamp->channels[0].emission.at(625 + 9), 0.5, 1e-3);  // half maximum at FWHM / 2
  EXPECT_NEAR(lamp->channels[1].emission.at(522), 0.5, 1e-9);      // power scales the peak
  EXPECT_DOUBLE_EQ(lamp->channels[2].gamma, 2.0);
  EXPECT_TRUE(lamp->channels[3].emission.nm.empty());  // no white LED
  // Half drive with gamma 2 gives a quarter of the power.
  auto half = lamp_spectrum(*lamp, fw::Rgbw16{32768, 0, 0, 0});
  ASSERT_TRUE(half.ok());
  EXPECT_NEAR(half->at(625), 0.25, 1e-3);
}

TEST(OpticsLampEmission, RefusesHostileData) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), -1.0, 0.0, std::numeric_limits<double>::infinity()}) {
    fw::LedEmission peak = ws2812_data();
    peak.channels[1]->peak_nm = bad;
    EXPECT_FALSE(lamp_emission(peak, "x").ok()) << bad;
    fw::LedEmission fwhm = ws2812_data();
    fwhm.channels[0]->fwhm_nm = bad;
    EXPECT_FALSE(lamp_emission(fwhm, "x").ok()) << bad;
    fw::LedEmission power = ws2812_data();
    power.channels[2]->power = bad;
    EXPECT_FALSE(lamp_emission(power, "x").ok()) << bad;
    fw::LedEmission gamma = ws2812_data();
    gamma.gamma = bad;
    auto e = lamp_emission(gamma, "lamp-x");
    ASSERT_FALSE(e.ok()) << bad;
    EXPECT_EQ(e.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(e.error().message().find("lamp-x"), std::string::npos) << e.error().message();
  }
}

TEST(OpticsLampEmission, SpectrumFileColumnsAndItsErrors) {
  ae::test::TempDir dir;
  {
    std::ofstream csv(dir / "leds.csv");
    csv << "# test LEDs\nnm,red,green,blue\n";
    for (int nm = 380; nm <= 780; nm += 5)
      csv << nm << "," << (nm >= 620 && nm <= 640 ? 1 : 0) << "," << (nm >= 510 && nm <= 540 ? 1 : 0) << ","
          << (nm >= 450 && nm <= 470 ? 1 : 0) << "\n";
    std::ofstream(dir / "two.csv") << "# no blue\nnm,red,green\n400,1,0\n700,1,0\n";
  }
  fw::LedEmission data;
  data.spectrum_file = (dir / "leds.csv").string();
  data.source = "test";
  auto lamp = lamp_emission(data, "csv lamp");
  ASSERT_TRUE(lamp.ok()) << lamp.error().message();
  EXPECT_NEAR(lamp->channels[0].emission.at(630), 1.0, 1e-9);
  EXPECT_NEAR(lamp->channels[0].emission.at(530), 0.0, 1e-9);
  EXPECT_NEAR(lamp->channels[2].emission.at(460), 1.0, 1e-9);
  EXPECT_TRUE(lamp->channels[3].emission.nm.empty());  // no white column: no white LED

  data.spectrum_file = (dir / "two.csv").string();
  auto no_blue = lamp_emission(data, "csv lamp");
  ASSERT_FALSE(no_blue.ok());
  EXPECT_NE(no_blue.error().message().find("no column \"blue\""), std::string::npos) << no_blue.error().message();
  data.spectrum_file = (dir / "missing.csv").string();
  auto missing = lamp_emission(data, "csv lamp");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("missing.csv"), std::string::npos) << missing.error().message();
  data.spectrum_file = dir.path().string();
  EXPECT_FALSE(lamp_emission(data, "csv lamp").ok());  // a folder
}

TEST(OpticsLampLightSet, EachChannelAtFullDrivePlaysItsPrimary) {
  const InkSpectra inks = block_dye_inks();
  auto lamp = lamp_emission(ws2812_data(), "ThingM blink(1)");
  ASSERT_TRUE(lamp.ok());
  auto set = lamp_light_set(*lamp, "blink1", "blink(1) LEDs", "WS2812B datasheet", inks);
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->name, "blink1");
  EXPECT_EQ(set->light_names(), (std::vector<std::string>{"blink1-red", "blink1-green", "blink1-blue"}));
  const auto at = [](const Light& l, Primary p) { return l.primaries[static_cast<std::size_t>(p)]; };
  const Light& red = set->by_primary.at("red");
  EXPECT_EQ(red.reveals, "red");
  EXPECT_EQ(red.primaries_source, "WS2812B datasheet");
  EXPECT_LT(at(red, Primary::c), 0.05);  // cyan dark under the red LED
  EXPECT_GT(at(red, Primary::m), 0.95);  // magenta and yellow vanish
  EXPECT_GT(at(red, Primary::y), 0.95);
  const Light& green = set->by_primary.at("green");
  EXPECT_EQ(green.reveals, "green");
  EXPECT_LT(at(green, Primary::m), 0.1);
  const Light& blue = set->by_primary.at("blue");
  EXPECT_EQ(blue.reveals, "blue");
  EXPECT_LT(at(blue, Primary::y), 0.1);
  EXPECT_GT(at(blue, Primary::c), 0.9);
}

TEST(OpticsLampLightSet, RealInksUnderTheProductLeds) {
  const auto file = ae::test::shared_data("spectra/synthetic_process_inks.csv");
  AE_SKIP_UNLESS_EXISTS(file);
  auto table = load_spectra_csv(file);
  ASSERT_TRUE(table.ok()) << table.error().message();
  auto inks = ink_spectra_from(*table);
  ASSERT_TRUE(inks.ok());
  fw::LedEmission data;
  data.channels = {fw::LedPeak{630, 20}, fw::LedPeak{525, 35}, fw::LedPeak{460, 22}, std::nullopt};
  data.source = "color.md §2";
  auto lamp = lamp_emission(data, "edutainer lamp");
  ASSERT_TRUE(lamp.ok());
  auto set = lamp_light_set(*lamp, "edutainer_lamp", "lamp", "color.md §2", *inks);
  ASSERT_TRUE(set.ok()) << set.error().message();
  // The same LEDs as the built-in "led" set: its §2 primaries within the table's precision.
  auto led = builtin_light_set("led");
  ASSERT_TRUE(led.ok());
  for (const char* primary : {"red", "green", "blue"})
    for (std::size_t i = 0; i < kPrimaryCount; ++i)
      EXPECT_NEAR(set->by_primary.at(primary).primaries[i], led->by_primary.at(primary).primaries[i], 0.005)
          << primary << " " << i;
}

TEST(OpticsLampLightSet, RefusesAChannelThatDoesNotPlayItsPrimaryOrIsMissing) {
  const InkSpectra inks = block_dye_inks();
  fw::LedEmission amber = ws2812_data();
  amber.channels[0] = fw::LedPeak{560, 40, 1.0};  // a "red" LED that is really yellow-green
  auto lamp = lamp_emission(amber, "odd lamp");
  ASSERT_TRUE(lamp.ok());
  auto set = lamp_light_set(*lamp, "odd", "odd", "", inks);
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find("red channel at full drive plays green"), std::string::npos)
      << set.error().message();
  fw::LedEmission no_blue = ws2812_data();
  no_blue.channels[2].reset();
  auto dark = lamp_light_set(*lamp_emission(no_blue, "rg lamp"), "rg", "rg", "", inks);
  ASSERT_FALSE(dark.ok());
  EXPECT_NE(dark.error().message().find("dark"), std::string::npos) << dark.error().message();
}

}  // namespace
}  // namespace ae::optics
