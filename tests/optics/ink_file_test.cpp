// SPDX-License-Identifier: GPL-2.0-or-later
// Ink files: a written set reads back the same, and every malformed number, key or path is
// refused with the file, line and key in the message.
#include "optics/ink_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include <sys/stat.h>

#include "tests/support/shared_data.h"

namespace ae::optics {
namespace {

constexpr std::string_view kGood = R"(version = 1
name = "lab"
label = "lab LEDs"
provenance = "hand-typed from color.md"

[[light]]
name = "red-led"
reveals = "red"
primaries = { paper = 1, C = 0.038, M = 0.948, Y = 0.937, MY = 0.886, CY = 0.037, CM = 0.037, CMY = 0.036 }
yule_nielsen_n = 1.6
tvi_at_50 = [0.12, 0.14, 0.1]

[[light]]
name = "blue-led"
reveals = "blue"
primaries = { paper = 1, C = 0.736, M = 0.232, Y = 0.072, MY = 0.031, CY = 0.058, CM = 0.175, CMY = 0.028 }
)";

// kGood with the first occurrence of `from` replaced by `to`.
std::string with(std::string_view from, std::string_view to) {
  std::string text(kGood);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The parse error's message, or a failure if it parsed.
std::string error_of(const std::string& text) {
  auto set = parse_ink_file(text, "inks.toml");
  EXPECT_FALSE(set.ok()) << text;
  if (set.ok()) return {};
  EXPECT_EQ(set.error().kind(), ErrorKind::invalid_input) << set.error().message();
  return set.error().message();
}

#define EXPECT_HAS(haystack, needle) EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

TEST(OpticsInkFile, ParsesLightsPrimariesAndFit) {
  auto set = parse_ink_file(kGood, "inks.toml");
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->name, "lab");
  EXPECT_EQ(set->label, "lab LEDs");
  EXPECT_EQ(set->provenance, "hand-typed from color.md");
  EXPECT_EQ(set->light_names(), (std::vector<std::string>{"red-led", "blue-led"}));
  const Light& red = set->by_primary.at("red");
  EXPECT_EQ(red.reveals, "red");
  EXPECT_EQ(red.label, "red-led");  // label defaults to the name
  EXPECT_DOUBLE_EQ(red.primaries[static_cast<std::size_t>(Primary::c)], 0.038);
  EXPECT_DOUBLE_EQ(red.primaries[static_cast<std::size_t>(Primary::cmy)], 0.036);
  EXPECT_EQ(red.primaries_source, "inks.toml: hand-typed from color.md");
  EXPECT_FLOAT_EQ(red.tint[0], 1.0F);
  EXPECT_FLOAT_EQ(red.tint[2], 0.0F);
  ASSERT_TRUE(set->fit_by_primary.contains("red"));
  EXPECT_EQ(set->fit_by_primary.at("red").yule_nielsen_n, 1.6);
  EXPECT_EQ(set->fit_by_primary.at("red").tvi_at_50, (std::array<double, 3>{0.12, 0.14, 0.1}));
  EXPECT_FALSE(set->fit_by_primary.contains("blue"));  // no fit given: none invented
}

TEST(OpticsInkFile, FormatThenParseGivesTheSameSet) {
  auto builtin = builtin_light_set("gel");
  ASSERT_TRUE(builtin.ok());
  LightSet set = *builtin;
  set.label = "gels \"quoted\" \\ and\ta tab";  // escaping must survive
  set.fit_by_primary["green"] = InkFit{1.83, std::array<double, 3>{0.1234567890123, -0.02, 0.5}};
  set.by_primary.at("blue").primaries[1] = 1.0 / 3.0;  // needs all 17 digits to round-trip
  const std::string text = format_ink_file(set, "round trip\nsecond line");
  auto back = parse_ink_file(text, "rt.toml");
  ASSERT_TRUE(back.ok()) << back.error().message() << "\n" << text;
  EXPECT_EQ(back->name, set.name);
  EXPECT_EQ(back->label, set.label);
  EXPECT_EQ(back->provenance, "round trip\nsecond line");
  EXPECT_EQ(back->light_names(), set.light_names());
  for (const auto& [primary, light] : set.by_primary) {
    const Light& got = back->by_primary.at(primary);
    EXPECT_EQ(got.name, light.name);
    EXPECT_EQ(got.label, light.label);
    EXPECT_EQ(got.reveals, light.reveals);
    EXPECT_EQ(got.primaries, light.primaries) << primary;  // exact, not near
  }
  EXPECT_EQ(back->fit_by_primary, set.fit_by_primary);
}

TEST(OpticsInkFile, ReadsAFileAndRefusesFoldersFifosAndMissingFiles) {
  test::TempDir dir;
  { std::ofstream(dir / "inks.toml") << kGood; }
  auto set = read_ink_file(dir / "inks.toml");
  ASSERT_TRUE(set.ok()) << set.error().message();
  EXPECT_EQ(set->by_primary.size(), 2U);
  EXPECT_HAS(set->by_primary.at("blue").primaries_source, "inks.toml");

  auto missing = read_ink_file(dir / "none.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  EXPECT_HAS(missing.error().message(), "none.toml");

  auto folder = read_ink_file(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_HAS(folder.error().message(), "folder");

  const auto fifo = dir / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto from_fifo = read_ink_file(fifo);  // would block forever if it were opened
  ASSERT_FALSE(from_fifo.ok());
  EXPECT_HAS(from_fifo.error().message(), "FIFO");
}

TEST(OpticsInkFile, RefusesBadPrimaries) {
  // A missing primary (7 values): named, with the line of its table.
  std::string e = error_of(with(", CMY = 0.036 }", " }"));
  EXPECT_HAS(e, "inks.toml:9:");
  EXPECT_HAS(e, "CMY");
  e = error_of(with("C = 0.038", "C = nan"));
  EXPECT_HAS(e, "light[1].primaries.C");
  EXPECT_HAS(e, "nan");
  EXPECT_HAS(error_of(with("C = 0.038", "C = inf")), "not finite");
  EXPECT_HAS(error_of(with("C = 0.038", "C = -0.01")), "out of range");
  EXPECT_HAS(error_of(with("M = 0.948", "M = 1.21")), "out of range");
  EXPECT_TRUE(parse_ink_file(with("M = 0.948", "M = 1.2"), "inks.toml").ok());  // the bound itself is fine
  EXPECT_HAS(error_of(with("M = 0.948", "M = 94.8")), "out of range");          // a percentage
  EXPECT_HAS(error_of(with("C = 0.038", "C = \"0.038\"")), "C");                // a string
  // Paper is 1 by definition: an absolute reflectance is refused, not rescaled.
  e = error_of(with("paper = 1, C = 0.038", "paper = 0.85, C = 0.038"));
  EXPECT_HAS(e, "paper");
  EXPECT_HAS(e, "must be 1");
  // A duplicate primary is a TOML error with its position.
  EXPECT_HAS(error_of(with("C = 0.038", "C = 0.038, C = 0.04")), "inks.toml:9:");
  EXPECT_HAS(error_of(with("CMY = 0.036", "CMY = 0.036, K = 0.01")), "K");  // unknown primary
  EXPECT_HAS(error_of(with("primaries = {", "primaries = [1] # {")), "primaries");
}

TEST(OpticsInkFile, RefusesBadLightsAndKeys) {
  EXPECT_HAS(error_of(with("reveals = \"blue\"", "reveals = \"red\"")), "already given");
  EXPECT_HAS(error_of(with("reveals = \"blue\"", "reveals = \"white\"")), "not a primary");
  EXPECT_HAS(error_of(with("name = \"blue-led\"", "name = \"red-led\"")), "given twice");
  EXPECT_HAS(error_of(with("name = \"blue-led\"", "name = \"\"")), "needs a name");
  EXPECT_HAS(error_of(with("yule_nielsen_n = 1.6", "yule_nielsen_n = 0.5")), "yule_nielsen_n");
  EXPECT_HAS(error_of(with("yule_nielsen_n = 1.6", "yule_nielsen_n = nan")), "nan");
  EXPECT_HAS(error_of(with("[0.12, 0.14, 0.1]", "[0.12, 0.14]")), "tvi_at_50");
  EXPECT_HAS(error_of(with("[0.12, 0.14, 0.1]", "[0.12, 0.14, 0.7]")), "tvi_at_50");
  // Unknown keys, at the root and in a light, are typos and refused (with a suggestion).
  EXPECT_HAS(error_of(with("label = \"lab LEDs\"", "lable = \"lab LEDs\"")), "lable");
  EXPECT_HAS(error_of(with("yule_nielsen_n = 1.6", "yule_nielson_n = 1.6")), "yule_nielson_n");
  EXPECT_HAS(error_of(with("version = 1", "version = 2")), "version 2 is not known");
  EXPECT_HAS(error_of(with("version = 1\n", "")), "version");
  EXPECT_HAS(error_of(with("provenance = \"hand-typed from color.md\"\n", "")), "provenance");
  EXPECT_HAS(error_of("version = 1\nname = \"x\"\nprovenance = \"p\"\n"), "no [[light]]");
  EXPECT_HAS(error_of("version = 1\nname = \"x\nprovenance"), "inks.toml:2:");  // syntax error
  EXPECT_HAS(error_of(""), "version");
}

}  // namespace
}  // namespace ae::optics
