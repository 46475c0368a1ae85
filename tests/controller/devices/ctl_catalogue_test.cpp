// SPDX-License-Identifier: GPL-2.0-or-later
// The controller's catalogue loader: the one config reader's errors (file, line, column, kind)
// and the one config-folder search.
#include "controller/devices/catalogue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/support/shared_data.h"

namespace ae::controller {
namespace {

using ::testing::HasSubstr;

// Load a catalogue of one blink(1) entry with `last_line` as its seventh line.
Result<Catalogue> load_blink1_with(const ae::test::TempDir& dir, const std::string& last_line) {
  {
    std::ofstream out(dir / "catalogue.toml");
    out << "[[device]]\ndriver = \"blink1\"\nname = \"b\"\nvendor_id = 0x27B8\nproduct_id = 0x01ED\n"
           "transport = \"hid_feature\"\n"
        << last_line << "\n";
  }
  return load_catalogue(dir.path());
}

TEST(CtlCatalogue, HostileFoldersAndFilesNameTheFile) {
  ae::test::TempDir dir;
  auto missing = load_catalogue(dir.path());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::not_found);
  EXPECT_THAT(missing.error().message(), HasSubstr((dir / "catalogue.toml").string() + "\": no such file"));

  std::filesystem::create_directory(dir / "catalogue.toml");
  auto folder = load_catalogue(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(folder.error().message(), HasSubstr("is a folder, not a regular file"));
  std::filesystem::remove(dir / "catalogue.toml");

  auto bad = load_blink1_with(dir, "usage_page = -1");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(bad.error().message(), HasSubstr("catalogue.toml:7:14: device[1].usage_page: -1 is out of range"));
}

// A family an address would read as another form cannot be addressed: refused at load.
TEST(CtlCatalogue, FamiliesMustReadAsAddresses) {
  ae::test::TempDir dir;
  for (const std::string family : {"udmx_light", "modbus_lamp"}) {
    auto bad = load_blink1_with(dir, "family = \"" + family + "\"");
    ASSERT_FALSE(bad.ok()) << family;
    EXPECT_EQ(bad.error().kind(), ErrorKind::invalid_input);
    EXPECT_THAT(bad.error().message(), HasSubstr("catalogue.toml:1: family \"" + family + "\" cannot be an address"));
  }
  auto good = load_blink1_with(dir, "family = \"simlight\"");
  ASSERT_TRUE(good.ok()) << good.error().message();
  EXPECT_EQ(good->families(), std::vector<std::string>{"simlight"});
}

TEST(CtlCatalogue, DefaultFolderIsTheOneSearch) {
  ae::test::TempDir dir;
  std::filesystem::create_directories(dir / "devices");
  ::setenv("EDUTAINER_CONFIG_DIR", dir.path().c_str(), 1);
  EXPECT_EQ(default_devices_dir(), dir / "devices");
  ::unsetenv("EDUTAINER_CONFIG_DIR");
  EXPECT_TRUE(std::filesystem::exists(default_devices_dir() / "catalogue.toml")) << default_devices_dir();
}

}  // namespace
}  // namespace ae::controller
