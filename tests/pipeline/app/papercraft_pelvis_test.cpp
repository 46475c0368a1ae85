// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft` on the pelvis example (configs/examples/pelvis-papercraft.toml, real data
// from ../shared/data) at 72 dpi, then verify_papercraft on its folder.
#include "pipeline/app/papercraft.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/app/verify_papercraft.h"
#include "pipeline/recipe/recipe.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

namespace fs = std::filesystem;

TEST(PapercraftPelvis, EndToEndWithRealData) {
  AE_SKIP_UNLESS_EXISTS(test::shared_data("spl-abdominal-atlas/Data"));
  auto recipe = recipe::read_recipe(test::source_dir() / "configs/examples/pelvis-papercraft.toml");
  ASSERT_TRUE(recipe.ok()) << recipe.error().message();
  recipe->papercraft.dpi = 72;
  recipe->papercraft.render_height = 300;
  test::TempDir tmp;
  NullProgress progress;
  auto run = run_papercraft(*recipe, tmp.path() / "out", progress);
  ASSERT_TRUE(run.ok()) << run.error().message();
  for (const char* f : {"paper.obj", "net.obj", "net-1.svg", "net.pdf", "assembled.png", "assembled-red.png",
                        "assembled-green.png", "assembled-blue.png", "internal-red.png", "internal-green.png",
                        "internal-blue.png", "mask-bones.png", "mask-muscles.png", "mask-vessels.png", "report.json"})
    EXPECT_TRUE(fs::is_regular_file(tmp.path() / "out" / f)) << f;
  ASSERT_EQ(run->external.rows.size(), 3u);
  // Compensated for the LEDs (the recipe's default separation): each structure shows under its
  // light alone, outside and inside.
  for (const auto* figures : {&run->external, &run->internal}) {
    for (const papercraft::RevealRow& row : figures->rows) {
      EXPECT_TRUE(row.revealed) << row.layer << " " << row.lighting << " IoU " << row.iou;
      EXPECT_TRUE(row.leak_ok) << row.layer << " " << row.lighting;
      EXPECT_LT(row.area_fraction, 0.9) << row.layer;
    }
  }
  EXPECT_TRUE(run->revealed);
  auto v = verify_papercraft_dir(tmp.path() / "out", {});
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_TRUE(v->pass) << (v->failures.empty() ? "" : v->failures[0]);
}

}  // namespace
}  // namespace ae::app
