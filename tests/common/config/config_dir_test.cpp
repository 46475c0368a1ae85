// SPDX-License-Identifier: GPL-2.0-or-later
// The one config-folder search: flag > $EDUTAINER_CONFIG_DIR > /etc/edutainer > source tree.
#include "common/config/config_dir.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/shared_data.h"

namespace ae::config {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Folders {
  ae::test::TempDir tmp;
  fs::path flag = tmp / "flag";
  fs::path env = tmp / "env";
  fs::path system = tmp / "etc-edutainer";
  fs::path source = tmp / "source-configs";
  Folders() {
    for (const fs::path& p : {flag, env, system / "devices", source / "devices"}) fs::create_directories(p);
  }
};

TEST(ConfigDir, FirstMatchWinsInTheDocumentedOrder) {
  Folders f;
  ConfigDirSearch s{f.flag, f.env, f.system, f.source};
  EXPECT_EQ(*find_config_dir(s), f.flag);
  s.flag.reset();
  EXPECT_EQ(*find_config_dir(s), f.env);
  s.env.reset();
  EXPECT_EQ(*find_config_dir(s), f.system);
  fs::remove_all(f.system / "devices");  // an /etc/edutainer without devices/ is not a config folder
  EXPECT_EQ(*find_config_dir(s), f.source);
  fs::remove_all(f.source);
  auto none = find_config_dir(s);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::not_found);
  EXPECT_THAT(none.error().message(), HasSubstr((f.system / "devices").string()));
  EXPECT_THAT(none.error().message(), HasSubstr("EDUTAINER_CONFIG_DIR"));
}

TEST(ConfigDir, AFlagOrVariableThatIsNotAFolderIsAnError) {
  Folders f;
  {
    std::ofstream out(f.tmp / "file");
    out << "x";
  }
  ConfigDirSearch s{f.tmp / "file", std::nullopt, f.system, f.source};
  auto flag = find_config_dir(s);
  ASSERT_FALSE(flag.ok());
  EXPECT_EQ(flag.error().kind(), ErrorKind::invalid_input);
  EXPECT_THAT(flag.error().message(), HasSubstr((f.tmp / "file").string() + ": not a folder"));
  s.flag.reset();
  s.env = f.tmp / "missing";  // set but wrong: an error, not a silent fall-through
  auto env = find_config_dir(s);
  ASSERT_FALSE(env.ok());
  EXPECT_THAT(env.error().message(), HasSubstr("(from EDUTAINER_CONFIG_DIR): not a folder"));
}

TEST(ConfigDir, DevicesFolder) {
  Folders f;
  ConfigDirSearch s{std::nullopt, std::nullopt, f.system, f.source};
  EXPECT_EQ(*find_devices_dir(std::nullopt, s), f.system / "devices");
  EXPECT_EQ(*find_devices_dir(f.flag, s), f.flag);  // --devices-dir names the devices folder itself
  s.env = f.env;                                    // a config folder without devices/
  auto none = find_devices_dir(std::nullopt, s);
  ASSERT_FALSE(none.ok());
  EXPECT_THAT(none.error().message(), HasSubstr((f.env / "devices").string()));
}

TEST(ConfigDir, TheBuildFindsTheSourceTree) {
  // Whatever the machine has in /etc, a build finds a folder holding devices/catalogue.toml.
  ::unsetenv("EDUTAINER_CONFIG_DIR");
  auto dir = find_devices_dir();
  ASSERT_TRUE(dir.ok()) << dir.error().message();
  EXPECT_TRUE(fs::exists(*dir / "catalogue.toml")) << *dir;
}

}  // namespace
}  // namespace ae::config
