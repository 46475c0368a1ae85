// SPDX-License-Identifier: GPL-2.0-or-later
// A lamp's drive levels as an optics light: a pure red drive is the red LED light, zero drive
// is dark, levels scale the power, channels add, and bad emission data is refused.
#include "optics/lamp_light.h"

#include <gtest/gtest.h>

#include <limits>

#include "optics/cie_tables.h"
#include "tests/optics/block_dye_inks.h"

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

}  // namespace
}  // namespace ae::optics
