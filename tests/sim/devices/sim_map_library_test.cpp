// SPDX-License-Identifier: GPL-2.0-or-later
// The simulator's map library: maps are told apart by their parsed top level (not by sniffing
// lines), files that are not TOML are listed with their error, and the folder is found the one way.
#include "sim/devices/map_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/shared_data.h"

namespace ae::sim {
namespace {

using ::testing::HasSubstr;

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

constexpr const char* kMap = "name = \"M\"\ndriver = \"modbus_rgb\"\nscale = 255\nchannels = { r = 0 }\n";

TEST(SimMapLibrary, ListsWhatParsesAsAMap) {
  ae::test::TempDir dir;
  write(dir / "plain.toml", kMap);
  // Quoted keys are still the keys driver and scale: the old line sniffer skipped this map.
  write(dir / "quoted.toml", "\"name\" = \"Q\"\n\"driver\" = \"modbus_rgb\"\n\"scale\" = 255\nchannels = { r = 1 }\n");
  // "driver =" inside a multi-line string is not a key: the old sniffer listed this as a broken map.
  write(dir / "notes.toml", "text = \"\"\"\ndriver = \"x\"\nscale = 1\n\"\"\"\n");
  write(dir / "catalogue.toml", "[[device]]\ndriver = \"blink1\"\n");
  write(dir / "garbage.toml", "\x01\x02 not = = toml [[[");
  write(dir / "broken.toml", "name = \"B\"\ndriver = \"modbus_rgb\"\nscale = nan\nchannels = { r = 0 }\n");
  write(dir / "readme.txt", kMap);
  auto maps = list_maps(dir.path());
  ASSERT_TRUE(maps.ok()) << maps.error().message();
  ASSERT_EQ(maps->size(), 4U);
  EXPECT_EQ((*maps)[0].id, "broken");
  EXPECT_THAT((*maps)[0].error, HasSubstr("broken.toml:3:9: scale: expected a whole number"));
  EXPECT_EQ((*maps)[1].id, "garbage");
  EXPECT_THAT((*maps)[1].error, HasSubstr("garbage.toml:1:"));
  EXPECT_EQ((*maps)[2].id, "plain");
  EXPECT_EQ((*maps)[2].name, "M");
  EXPECT_EQ((*maps)[2].error, "");
  EXPECT_EQ((*maps)[3].id, "quoted");
  EXPECT_EQ((*maps)[3].name, "Q");
}

TEST(SimMapLibrary, LoadNamesTheFileAndTheKnownMaps) {
  ae::test::TempDir dir;
  write(dir / "plain.toml", kMap);
  auto ok = load_map(dir.path(), "plain");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  auto missing = load_map(dir.path(), "nope");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  EXPECT_THAT(missing.error().message(), HasSubstr("(known: plain)"));
  EXPECT_THAT(missing.error().message(), HasSubstr("nope.toml\": no such file"));
  std::filesystem::create_directory(dir / "folder.toml");
  auto folder = load_map(dir.path(), (dir / "folder.toml").string());
  ASSERT_FALSE(folder.ok());
  EXPECT_THAT(folder.error().message(), HasSubstr("is a folder, not a regular file"));
}

TEST(SimMapLibrary, MapsFolder) {
  ae::test::TempDir dir;
  EXPECT_EQ(*resolve_maps_dir(dir.path()), dir.path());
  auto bad = resolve_maps_dir(dir / "missing");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr("missing: not a folder"));
  ::unsetenv("EDUTAINER_CONFIG_DIR");
  auto found = resolve_maps_dir(std::nullopt);  // a build tree finds the source tree's maps
  ASSERT_TRUE(found.ok()) << found.error().message();
  EXPECT_TRUE(std::filesystem::exists(*found / "wirenboard-mrgb.toml"));
}

}  // namespace
}  // namespace ae::sim
