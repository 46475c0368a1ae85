// SPDX-License-Identifier: GPL-2.0-or-later
// The lights a print is judged under, from what a user types: each kind of spec resolves to the
// right set, and hostile specs (unknown names, missing files, folders, FIFOs, bad spectra) are
// refused naming the spec and what is known.
#include "pipeline/app/light_sets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <sys/stat.h>

#include "optics/ink_file.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path spectra_dir() { return test::shared_data("spectra"); }

LightSources sources_in(const fs::path& base) {
  return LightSources{base, test::source_path("configs/devices"), spectra_dir()};
}

double primary(const optics::LightSet& set, const char* light, optics::Primary p) {
  return set.by_primary.at(light).primaries[static_cast<std::size_t>(p)];
}

// Gaussian-ish LED columns: red 630, green 525, blue 460 nm.
void write_led_csv(const fs::path& file, double blue_peak = 460) {
  std::ofstream csv(file);
  csv << "# test LEDs at the sheet\nnm,red,green,blue\n";
  const auto g = [](double nm, double peak, double fwhm) {
    const double s = fwhm / 2.3548;
    return std::exp(-0.5 * (nm - peak) * (nm - peak) / (s * s));
  };
  for (int nm = 380; nm <= 780; nm += 5)
    csv << nm << "," << g(nm, 630, 20) << "," << g(nm, 525, 35) << "," << g(nm, blue_peak, 22) << "\n";
}

TEST(AppLightSets, SpecKindsFromTheirForm) {
  EXPECT_EQ(light_spec_kind("led"), LightSpecKind::builtin);
  EXPECT_EQ(light_spec_kind("gel"), LightSpecKind::builtin);
  EXPECT_EQ(light_spec_kind("ideal"), LightSpecKind::builtin);
  EXPECT_EQ(light_spec_kind("blink1"), LightSpecKind::device);
  EXPECT_EQ(light_spec_kind("spectra.csv"), LightSpecKind::csv_file);
  EXPECT_EQ(light_spec_kind("inks.toml"), LightSpecKind::ink_file);
  EXPECT_EQ(light_spec_kind("calib/inks"), LightSpecKind::ink_file);  // a path is a file
}

TEST(AppLightSets, BuiltinsNeedNoFiles) {
  const LightSources nowhere{"/nonexistent", fs::path("/nonexistent"), fs::path("/nonexistent")};
  auto led = resolve_light_set("led", nowhere);
  ASSERT_TRUE(led.ok()) << led.error().message();
  EXPECT_EQ(led->name, "led");
  EXPECT_EQ(led->light_names(), (std::vector<std::string>{"red-led", "green-led", "blue-led"}));
  auto gel = resolve_light_set("gel", nowhere);
  ASSERT_TRUE(gel.ok());
  EXPECT_EQ(gel->by_primary.at("blue").name, "blue-gel");
}

TEST(AppLightSets, UnknownAndEmptySpecsListTheKnownNames) {
  auto unknown = resolve_light_set("blink2", sources_in("."));
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(unknown.error().message(), HasSubstr("\"blink2\""));
  EXPECT_THAT(unknown.error().message(), HasSubstr("led, gel, ideal, blink1"));
  EXPECT_THAT(unknown.error().message(), HasSubstr("edutainer-lamp-modbus"));
  auto empty = resolve_light_set("", sources_in("."));
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error().message(), HasSubstr("give a light set"));
  auto names = known_light_set_names(sources_in("."));
  ASSERT_TRUE(names.ok()) << names.error().message();
  for (const char* n : {"led", "gel", "ideal", "blink1", "blinkstick", "luxafor", "kuando", "blynclight", "delcom",
                        "edutainer_lamp", "edutainer-lamp-modbus", "ledsc-rgbw", "wirenboard-mrgb"})
    EXPECT_THAT(*names, ::testing::Contains(std::string(n)));
}

TEST(AppLightSets, ACatalogueFamilyIsItsLedsAtFullDrive) {
  AE_SKIP_UNLESS_EXISTS(spectra_dir() / "synthetic_process_inks.csv");
  auto set = resolve_light_set("blink1", sources_in("."));
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->name, "blink1");
  EXPECT_THAT(set->label, HasSubstr("blink(1)"));
  EXPECT_THAT(set->provenance, HasSubstr("WS2812B"));
  for (const char* p : {"red", "green", "blue"}) EXPECT_EQ(set->by_primary.at(p).reveals, p);
  EXPECT_LT(primary(*set, "red", optics::Primary::c), 0.06);    // cyan dark under the red LED
  EXPECT_GT(primary(*set, "red", optics::Primary::y), 0.9);     // yellow vanishes
  EXPECT_LT(primary(*set, "green", optics::Primary::m), 0.08);  // magenta dark under green
  EXPECT_LT(primary(*set, "blue", optics::Primary::y), 0.15);   // yellow dark under blue
  // A Modbus map by file name and by its `name`; the product lamp is the built-in LED set.
  auto map = resolve_light_set("edutainer-lamp-modbus", sources_in("."));
  ASSERT_TRUE(map.ok()) << map.error().message();
  auto by_name = resolve_light_set("Edutainer lamp (Modbus)", sources_in("."));
  ASSERT_TRUE(by_name.ok()) << by_name.error().message();
  auto led = resolve_light_set("led", sources_in("."));
  ASSERT_TRUE(led.ok());
  for (const char* p : {"red", "green", "blue"})
    for (std::size_t i = 0; i < optics::kPrimaryCount; ++i)
      EXPECT_NEAR(map->by_primary.at(p).primaries[i], led->by_primary.at(p).primaries[i], 0.005) << p << i;
}

TEST(AppLightSets, CatalogueLightSetsGiveOnePerFamily) {
  AE_SKIP_UNLESS_EXISTS(spectra_dir() / "synthetic_process_inks.csv");
  auto sets = catalogue_light_sets(sources_in("."));
  ASSERT_TRUE(sets.ok()) << sets.error().message();
  std::vector<std::string> names;
  for (const auto& s : *sets) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"blink1", "blinkstick", "luxafor", "kuando", "blynclight", "delcom",
                                             "edutainer_lamp"}));
}

TEST(AppLightSets, FamiliesNeedTheInkSpectra) {
  const LightSources no_inks{".", test::source_path("configs/devices"), fs::path("/nonexistent")};
  auto set = resolve_light_set("blink1", no_inks);
  ASSERT_FALSE(set.ok());
  EXPECT_THAT(set.error().message(), HasSubstr("AE_SHARED_DATA"));
  EXPECT_THAT(set.error().message(), HasSubstr("\"blink1\""));
}

TEST(AppLightSets, ASpectraCsvIntegratedAgainstTheInks) {
  AE_SKIP_UNLESS_EXISTS(spectra_dir() / "synthetic_process_inks.csv");
  test::TempDir dir;
  write_led_csv(dir / "leds.csv");
  auto set = resolve_light_set("leds.csv", sources_in(dir.path()));  // relative to base_dir
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->name, "leds.csv");
  auto led = resolve_light_set("led", sources_in("."));
  ASSERT_TRUE(led.ok());
  for (const char* p : {"red", "green", "blue"})
    for (std::size_t i = 0; i < optics::kPrimaryCount; ++i)
      EXPECT_NEAR(set->by_primary.at(p).primaries[i], led->by_primary.at(p).primaries[i], 0.01) << p << i;

  // Hostile CSVs: a missing column, a "blue" column that is green, a missing file, a folder, a FIFO.
  std::ofstream(dir / "two.csv") << "# two\nnm,red,green\n400,0,1\n700,1,0\n";
  EXPECT_THAT(resolve_light_set("two.csv", sources_in(dir.path())).error().message(), HasSubstr("no column \"blue\""));
  write_led_csv(dir / "green_blue.csv", 540);
  auto wrong = resolve_light_set("green_blue.csv", sources_in(dir.path()));
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(wrong.error().message(), HasSubstr("column \"blue\" plays green"));
  auto missing = resolve_light_set("none.csv", sources_in(dir.path()));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  EXPECT_THAT(missing.error().message(), HasSubstr("none.csv"));
  fs::create_directory(dir / "folder.csv");
  EXPECT_FALSE(resolve_light_set("folder.csv", sources_in(dir.path())).ok());
  ASSERT_EQ(::mkfifo((dir / "fifo.csv").c_str(), 0600), 0);
  EXPECT_FALSE(resolve_light_set("fifo.csv", sources_in(dir.path())).ok());  // would block if opened
}

TEST(AppLightSets, AnInkFile) {
  test::TempDir dir;
  auto gel = optics::builtin_light_set("gel");
  ASSERT_TRUE(gel.ok());
  std::ofstream(dir / "inks.toml") << optics::format_ink_file(*gel, "test");
  auto set = resolve_light_set("inks.toml", sources_in(dir.path()));
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->name, "inks.toml");
  EXPECT_EQ(set->by_primary.at("blue").primaries, gel->by_primary.at("blue").primaries);
  std::ofstream(dir / "bad.toml") << "version = 1\nname = \"x\"\nprovenance = \"p\"\n";
  auto bad = resolve_light_set("bad.toml", sources_in(dir.path()));
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr("\"bad.toml\""));
  EXPECT_THAT(bad.error().message(), HasSubstr("no [[light]]"));
  auto none = resolve_light_set("none.toml", sources_in(dir.path()));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::not_found);
}

}  // namespace
}  // namespace ae::app
