// SPDX-License-Identifier: GPL-2.0-or-later
#include "optics/spectra.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "optics/cie_tables.h"
#include "optics/light.h"
#include "tests/optics/color_md_table.h"
#include "tests/support/shared_data.h"

namespace ae::optics {
namespace {

constexpr std::string_view kSmall =
    "# two filters, made up\n"
    "nm,A,B\n"
    "400,0.1,0.9\n"
    "410,0.3,0.7\n"
    "420,0.5,0.5\n";

TEST(OpticsSpectra, ParsesCommentHeaderAndRows) {
  auto t = parse_spectra_csv(kSmall, "small.csv");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->comment, "two filters, made up");
  EXPECT_EQ(t->columns, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(t->nm, (std::vector<double>{400, 410, 420}));
  auto b = t->column("B");
  ASSERT_TRUE(b.ok());
  EXPECT_DOUBLE_EQ(b->at(405), 0.8);   // linear interpolation
  EXPECT_DOUBLE_EQ(b->at(380), 0.9);   // nearest end below the range
  EXPECT_DOUBLE_EQ(b->at(700), 0.5);   // and above
}

TEST(OpticsSpectra, AcceptsCrLfLineEnds) {
  auto t = parse_spectra_csv("# x\r\nnm,A\r\n400,0.5\r\n", "crlf.csv");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_DOUBLE_EQ(t->data[0][0], 0.5);
}

TEST(OpticsSpectra, BadNumberNamesFileAndLine) {
  auto t = parse_spectra_csv("# x\nnm,A,B\n400,0.1,0.2\n410,abc,0.2\n", "lee.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "failed to parse lee.csv: line 4: field 2 (\"abc\") is not a number");
}

TEST(OpticsSpectra, WrongFieldCountNamesLine) {
  auto t = parse_spectra_csv("# x\nnm,A,B\n400,0.1\n", "inks.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "failed to parse inks.csv: line 3: expected 3 fields, got 2");
}

TEST(OpticsSpectra, WavelengthsMustIncrease) {
  auto t = parse_spectra_csv("# x\nnm,A\n400,0.1\n400,0.2\n", "w.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "failed to parse w.csv: line 4: wavelength 400 nm does not increase");
}

TEST(OpticsSpectra, HeaderMustStartWithNm) {
  auto t = parse_spectra_csv("# x\nlambda,A\n400,0.1\n", "h.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "failed to parse h.csv: line 2: header must start with \"nm\", got \"lambda\"");
}

TEST(OpticsSpectra, NegativeValueAndEmptyFileAreErrors) {
  auto neg = parse_spectra_csv("# x\nnm,A\n400,-0.1\n", "n.csv");
  ASSERT_FALSE(neg.ok());
  EXPECT_EQ(neg.error().message(), "failed to parse n.csv: line 3: negative value -0.1 in column \"A\"");
  auto empty = parse_spectra_csv("# only a comment\n", "e.csv");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().message(), "failed to parse e.csv: no header line");
  auto no_rows = parse_spectra_csv("# x\nnm,A\n", "r.csv");
  ASSERT_FALSE(no_rows.ok());
  EXPECT_EQ(no_rows.error().message(), "failed to parse r.csv: no data rows");
}

TEST(OpticsSpectra, UnknownColumnListsColumns) {
  auto t = parse_spectra_csv(kSmall, "small.csv");
  ASSERT_TRUE(t.ok());
  auto c = t->column("C");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message(), "failed to find column \"C\" in small.csv (columns: A, B)");
}

TEST(OpticsSpectra, MissingFileNamesPath) {
  ae::test::TempDir dir;
  auto t = load_spectra_csv(dir / "nothing.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "failed to read \"" + (dir / "nothing.csv").string() + "\": no such file");
  EXPECT_EQ(t.error().kind(), ErrorKind::not_found);
  auto all = load_spectral_data(dir.path());
  ASSERT_FALSE(all.ok());
  EXPECT_NE(all.error().message().find("failed to load spectral data: failed to read"), std::string::npos);
}

TEST(OpticsSpectra, LoadsFileWrittenByTest) {
  ae::test::TempDir dir;
  std::ofstream(dir / "f.csv") << kSmall;
  auto t = load_spectra_csv(dir / "f.csv");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->source, (dir / "f.csv").string());
}

TEST(OpticsSpectrum, GeneratorsHaveTheirDefiningValues) {
  const Spectrum led = gaussian_led(630, 20);
  EXPECT_NEAR(led.at(630), 1.0, 1e-12);
  EXPECT_NEAR(led.at(620), 0.5, 1e-9);  // half maximum at peak ± FWHM/2
  EXPECT_NEAR(led.at(640), 0.5, 1e-9);
  const Spectrum lamp = blackbody(3200);
  EXPECT_NEAR(lamp.at(560), 1.0, 1e-12);
  EXPECT_GT(lamp.at(700), lamp.at(450));  // a tungsten lamp is red-heavy
  const Spectrum block = block_filter(600, 700);
  EXPECT_EQ(block.at(599), 0.0);
  EXPECT_EQ(block.at(600), 1.0);
  EXPECT_EQ(block.at(700), 0.0);
  EXPECT_FALSE(validate(Spectrum{{400, 400}, {1, 1}}).ok());
  EXPECT_FALSE(validate(Spectrum{{400}, {1, 1}}).ok());
}

TEST(OpticsCieTables, PeaksWhereCieSays) {
  // CIE 015: ȳ(555 nm) = 1 exactly; D50 is normalised to 100 (here 1.0) at 560 nm.
  EXPECT_DOUBLE_EQ(cie1931_y().at(555), 1.0);
  EXPECT_DOUBLE_EQ(cie1931_y().at(500), 0.323);
  EXPECT_DOUBLE_EQ(cie_d50().at(560), 1.0);
  EXPECT_DOUBLE_EQ(cie_d50().at(380), 0.245);
  EXPECT_EQ(cie1931_y().nm.size(), 81U);
  EXPECT_EQ(cie_d50().nm.size(), 81U);
}

TEST(OpticsSpectra, SharedFilesLoad) {
  const auto folder = ae::test::shared_data("spectra");
  AE_SKIP_UNLESS_EXISTS(folder / "synthetic_process_inks.csv");
  auto data = load_spectral_data(folder);
  ASSERT_TRUE(data.ok()) << data.error().message();
  EXPECT_EQ(data->inks.reflectance[0].nm.front(), 400);  // color.md §7: 400–700 nm, 5 nm
  EXPECT_EQ(data->inks.reflectance[0].nm.back(), 700);
  EXPECT_EQ(data->lee.nm.front(), 405);
  EXPECT_EQ(data->lee.columns.size(), 14U);
  EXPECT_EQ(data->wratten.columns.size(), 6U);
}

TEST(OpticsSpectra, InkTableNeedsAllEightPrimaries) {
  auto t = parse_spectra_csv("# x\nnm,paper,C,M,Y,MY,CY,CM\n400,1,1,1,1,1,1,1\n", "inks.csv");
  ASSERT_TRUE(t.ok());
  auto inks = ink_spectra_from(*t);
  ASSERT_FALSE(inks.ok());
  EXPECT_EQ(inks.error().message(),
            "failed to read ink reflectances: failed to find column \"CMY\" in inks.csv (columns: paper, C, M, Y, MY, "
            "CY, CM)");
}

// A daemon's LED given by its spectrum lands on the named LED's figures.
TEST(OpticsSpectra, LightFromSpectrumMatchesNamedLed) {
  const auto folder = ae::test::shared_data("spectra");
  AE_SKIP_UNLESS_EXISTS(folder / "synthetic_process_inks.csv");
  auto data = load_spectral_data(folder);
  ASSERT_TRUE(data.ok()) << data.error().message();
  auto led = light_from_spectrum("fixture 3 blue", gaussian_led(460, 22), data->inks);
  ASSERT_TRUE(led.ok()) << led.error().message();
  EXPECT_EQ(led->reveals, "blue");
  EXPECT_NEAR(led->primaries[2], 0.232, 0.005);  // color.md §2 blue LED: M
  EXPECT_NEAR(led->primaries[3], 0.072, 0.005);  // Y
  auto gel = spectral_light_by_name("blue-gel", *data);
  ASSERT_TRUE(gel.ok());
  EXPECT_EQ(gel->reveals, "blue");
  EXPECT_EQ(gel->primaries_source, "spectral: " + (folder / "synthetic_process_inks.csv").string());
  auto unknown = spectral_light_by_name("uv", *data);
  ASSERT_FALSE(unknown.ok());
}

// The spectral computation (ink × filter × lamp × ȳ) against every row of color.md §2.
TEST(OpticsSpectra, SpectralMatchesColorMdTable_Within002) {
  const auto folder = ae::test::shared_data("spectra");
  AE_SKIP_UNLESS_EXISTS(folder / "synthetic_process_inks.csv");
  auto data = load_spectral_data(folder);
  ASSERT_TRUE(data.ok()) << data.error().message();
  struct Case {
    std::string_view row, light;
    bool tungsten;
  };
  const std::vector<Case> cases = {
      {"Lee 106 Primary Red, D50", "red-gel", false},    {"Lee 106 Primary Red, 3200 K", "red-gel", true},
      {"Wratten 25 red, D50", "wratten-25", false},      {"red LED 630 nm / 20 nm", "red-led", false},
      {"Lee 139 Primary Green, D50", "green-gel", false}, {"Lee 139 Primary Green, 3200 K", "green-gel", true},
      {"Wratten 58 green, D50", "wratten-58", false},    {"green LED 525 nm / 35 nm", "green-led", false},
      {"Lee 119 Dark Blue, D50", "blue-gel", false},     {"Lee 119 Dark Blue, 3200 K", "blue-gel", true},
      {"Wratten 47 blue, D50", "wratten-47", false},     {"blue LED 460 nm / 22 nm", "blue-led", false},
  };
  ASSERT_EQ(cases.size(), test::kColorMdTable.size());
  double worst = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& row = test::kColorMdTable[i];
    ASSERT_EQ(row.what, cases[i].row);
    SCOPED_TRACE(std::string(row.what));
    auto light = cases[i].tungsten ? spectral_light_by_name(cases[i].light, *data, blackbody(3200))
                                   : spectral_light_by_name(cases[i].light, *data);
    ASSERT_TRUE(light.ok()) << light.error().message();
    EXPECT_DOUBLE_EQ(light->primaries[0], 1.0);
    for (std::size_t k = 0; k < 7; ++k) {
      EXPECT_NEAR(light->primaries[k + 1], row.values[k], 0.02) << primary_name(static_cast<Primary>(k + 1));
      worst = std::max(worst, std::abs(light->primaries[k + 1] - row.values[k]));
    }
  }
  RecordProperty("worst_abs_difference", std::to_string(worst));
  std::printf("worst |spectral - color.md| = %.4f\n", worst);
}

}  // namespace
}  // namespace ae::optics
