// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/show/show_file.h"

#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace ae::show {
namespace {

TEST(ShowFile, TheMinimalExampleParsesAsWritten) {
  auto show = read_show(test::source_path("configs/shows/minimal.toml"));
  ASSERT_TRUE(show.ok()) << show.error().message();
  EXPECT_EQ(show->api.listen, "127.0.0.1:8470");
  ASSERT_EQ(show->stations.size(), 1U);
  EXPECT_EQ(show->stations[0].name, "knee");
  EXPECT_EQ(show->stations[0].program, "rgb");
  ASSERT_EQ(show->stations[0].lights.size(), 1U);
  EXPECT_EQ(show->stations[0].lights[0].address, "modbus-tcp://127.0.0.1:1502/1?map=wirenboard-mrgb");
  EXPECT_EQ(show->stations[0].lights[0].role, Role::external);
  const Program& p = show->programs.at("rgb");
  ASSERT_EQ(p.steps.size(), 3U);
  EXPECT_EQ(p.steps[1].colour.light, "green");
  EXPECT_EQ(p.steps[1].dwell.count(), 4000);
  EXPECT_EQ(p.steps[1].fade.count(), 500);
  EXPECT_EQ(show->frame_hz, 50);
}

}  // namespace
}  // namespace ae::show
