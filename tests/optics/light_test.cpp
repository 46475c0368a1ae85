// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/light.h"

#include <gtest/gtest.h>

#include <cmath>

#include "optics/cie_tables.h"
#include "tests/optics/block_dye_inks.h"
#include "tests/optics/color_md_table.h"

namespace ae::optics {
namespace {

using test::block_dye_inks;

TEST(OpticsLight, KnowsTheProductLights) {
  for (const char* n : {"red-gel", "green-gel", "blue-gel", "red-led", "green-led", "blue-led", "white", "red", "green",
                        "blue"}) {
    auto light = light_by_name(n);
    ASSERT_TRUE(light.ok()) << n;
    EXPECT_EQ(light->name, n);
    EXPECT_FALSE(light->label.empty());
    EXPECT_DOUBLE_EQ(light->primaries[0], 1.0);
  }
  EXPECT_EQ(light_by_name("red-gel")->label, "red gel (Lee 106 Primary Red)");
  EXPECT_EQ(light_by_name("red-gel")->reveals, "red");
  EXPECT_EQ(light_by_name("green-led")->reveals, "green");
  EXPECT_EQ(light_by_name("blue")->reveals, "blue");
  EXPECT_EQ(light_by_name("white")->reveals, "white");
}

TEST(OpticsLight, UnknownNameListsKnownLights) {
  auto light = light_by_name("uv-torch");
  ASSERT_FALSE(light.ok());
  EXPECT_EQ(light.error().message(),
            "failed to find light \"uv-torch\" (known lights: red-gel, green-gel, blue-gel, red-led, green-led, "
            "blue-led, wratten-25, wratten-58, wratten-47, white, red, green, blue)");
}

// Built-in primaries = color.md §2 rows (D50 for gels and filters, LED rows for LEDs).
TEST(OpticsLight, BuiltinPrimariesMatchColorMd_Within0005) {
  const std::vector<std::pair<std::string_view, std::string_view>> rows = {
      {"red-gel", "Lee 106 Primary Red, D50"},     {"green-gel", "Lee 139 Primary Green, D50"},
      {"blue-gel", "Lee 119 Dark Blue, D50"},      {"red-led", "red LED 630 nm / 20 nm"},
      {"green-led", "green LED 525 nm / 35 nm"},   {"blue-led", "blue LED 460 nm / 22 nm"},
      {"wratten-25", "Wratten 25 red, D50"},       {"wratten-58", "Wratten 58 green, D50"},
      {"wratten-47", "Wratten 47 blue, D50"},
  };
  for (const auto& [light_name, row_name] : rows) {
    SCOPED_TRACE(std::string(light_name));
    auto light = light_by_name(light_name);
    ASSERT_TRUE(light.ok());
    const auto* row = &test::kColorMdTable[0];
    for (const auto& r : test::kColorMdTable)
      if (r.what == row_name) row = &r;
    ASSERT_EQ(row->what, row_name);
    for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(light->primaries[k + 1], row->values[k], 0.005);
    EXPECT_NE(light->primaries_source.find("color.md"), std::string::npos);
  }
}

TEST(OpticsLight, WhiteUsesFogra39Luminance) {
  // color.md §2 "FOGRA39 solids": Y/Y_paper C 0.262, M 0.192, Y 0.846, C+M+Y 0.043; C+M L* 24.
  auto white = light_by_name("white");
  ASSERT_TRUE(white.ok());
  EXPECT_DOUBLE_EQ(white->primaries[1], 0.262);
  EXPECT_DOUBLE_EQ(white->primaries[2], 0.192);
  EXPECT_DOUBLE_EQ(white->primaries[3], 0.846);
  EXPECT_DOUBLE_EQ(white->primaries[7], 0.043);
  EXPECT_NEAR(white->primaries[6], std::pow(40.0 / 111.0, 3), 1e-12);  // ((24+16)/116)³ / ((95+16)/116)³
}

TEST(OpticsLight, IdealFiltersUseTextbookDensities) {
  // color.md §2 textbook table: through R, C has D 1.52 (3 %), M 0.25 (56 %), Y 0.07 (85 %).
  auto red = light_by_name("red");
  ASSERT_TRUE(red.ok());
  EXPECT_NEAR(red->primaries[1], std::pow(10, -1.52), 1e-9);
  EXPECT_NEAR(red->primaries[2], std::pow(10, -0.25), 1e-9);
  EXPECT_NEAR(red->primaries[3], std::pow(10, -0.07), 1e-9);
  // Overprints: ink-body densities add, the 1.8 % flare is counted once: never below it.
  for (std::size_t k = 4; k < 8; ++k) EXPECT_GE(red->primaries[k], 0.018);
  EXPECT_LT(red->primaries[5], red->primaries[1]);  // CY darker than C
  auto blue = light_by_name("blue");
  EXPECT_NEAR(blue->primaries[2], std::pow(10, -0.85), 1e-9);  // magenta's blue ghost: 14 %
}

TEST(OpticsLight, SpectrumLightInfersPrimaryAndIntegrates) {
  const InkSpectra inks = block_dye_inks();
  auto red = light_from_spectrum("my red led", gaussian_led(640, 15), inks);
  ASSERT_TRUE(red.ok()) << red.error().message();
  EXPECT_EQ(red->reveals, "red");
  EXPECT_EQ(red->label, "my red led");
  ASSERT_TRUE(red->spectrum.has_value());
  EXPECT_NEAR(red->primaries[1], 0.0, 1e-3);  // block cyan absorbs all of it
  EXPECT_NEAR(red->primaries[2], 1.0, 1e-3);  // block magenta none
  EXPECT_NEAR(red->primaries[3], 1.0, 1e-12);
  auto white = light_from_spectrum("daylight", cie_d50(), inks);
  ASSERT_TRUE(white.ok());
  EXPECT_EQ(white->reveals, "white");
  EXPECT_NEAR(white->tint[1], 1.0, 0.2);
  auto blue = light_from_spectrum("b", gaussian_led(455, 20), inks);
  EXPECT_EQ(blue->reveals, "blue");
}

TEST(OpticsLight, SpectrumLightWithoutVisiblePowerIsError) {
  auto ir = light_from_spectrum("ir", gaussian_led(900, 10), block_dye_inks());
  ASSERT_FALSE(ir.ok());
  EXPECT_EQ(ir.error().message(), "failed to make light \"ir\": no power between 400 and 700 nm");
  auto bad = light_from_spectrum("bad", Spectrum{{500, 400}, {1, 1}}, block_dye_inks());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("failed to make light \"bad\": spectrum wavelengths not increasing"),
            std::string::npos);
}

TEST(OpticsLight, LightSetsPerModel) {
  EXPECT_EQ(light_names_for_model(InkModelKind::ideal), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(light_names_for_model(InkModelKind::measured),
            (std::vector<std::string>{"red-gel", "green-gel", "blue-gel", "red-led", "green-led", "blue-led"}));
  const auto sets = light_sets_for_model(InkModelKind::measured);
  ASSERT_EQ(sets.size(), 2U);
  auto map = light_map(sets[1]);
  ASSERT_TRUE(map.ok());
  EXPECT_EQ(map->at("blue").name, "blue-led");
  auto twice = light_map({"red-gel", "red-led"});
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().message(), "failed to make light set: \"red-gel\" and \"red-led\" are both red");
  EXPECT_FALSE(light_map({"nope"}).ok());
  EXPECT_EQ(parse_ink_model("measured"), InkModelKind::measured);
  EXPECT_EQ(parse_ink_model("spectral"), std::nullopt);
}

}  // namespace
}  // namespace ae::optics
