// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft`'s flags as a function: every number a user types is refused with the flag's
// name before any work (exit 2), and the flags override the recipe's [papercraft] table.
#include "pipeline/cli/papercraft_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/exit_codes.h"
#include "tests/support/shared_data.h"

namespace ae::cli {
namespace {

using ::testing::HasSubstr;

PapercraftFlags flags_with_layer() {
  PapercraftFlags f;
  f.print.layers = {"bones:cyan:bones.obj"};
  f.print.out = "out";
  return f;
}

TEST(PapercraftCommand, FlagsOverrideTheTable) {
  test::TempDir tmp;
  std::ofstream(tmp.path() / "r.toml") << "[[layers]]\nname = \"a\"\nink = \"cyan\"\nfiles = [\"a.obj\"]\n"
                                       << "[papercraft]\ntriangles = 192\ntab_mm = 4\n";
  PapercraftFlags f;
  f.print.recipe = (tmp.path() / "r.toml").string();
  auto r = papercraft_recipe_from_flags(f);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->papercraft.triangles, 192);
  f.triangles = 768;
  f.tab_mm = 6;
  f.page = "letter";
  f.single_piece = true;
  f.seed = 7;
  r = papercraft_recipe_from_flags(f);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->papercraft.triangles, 768);
  EXPECT_EQ(r->papercraft.tab_mm, 6);
  EXPECT_EQ(r->papercraft.page, print::PaperSize::letter);
  EXPECT_TRUE(r->papercraft.single_piece);
  EXPECT_EQ(r->papercraft.seed, 7);
}

TEST(PapercraftCommand, HostileFlagsNameTheFlag) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::function<void(PapercraftFlags&)>, std::string>> bad = {
      {[](PapercraftFlags& f) { f.triangles = 0; }, "--triangles"},
      {[](PapercraftFlags& f) { f.triangles = -48; }, "--triangles"},
      {[](PapercraftFlags& f) { f.triangles = 1000000; }, "--triangles"},
      {[&](PapercraftFlags& f) { f.offset_mm = nan; }, "--offset"},
      {[](PapercraftFlags& f) { f.offset_mm = -1; }, "--offset"},
      {[&](PapercraftFlags& f) { f.tab_mm = inf; }, "--tab"},
      {[](PapercraftFlags& f) { f.tab_mm = 0; }, "--tab"},
      {[](PapercraftFlags& f) { f.margin_mm = -5; }, "--margin"},
      {[&](PapercraftFlags& f) { f.margin_mm = nan; }, "--margin"},
      {[](PapercraftFlags& f) { f.time_budget_s = 0; }, "--time-budget"},
      {[](PapercraftFlags& f) { f.seed = -1; }, "--seed"},
      {[](PapercraftFlags& f) { f.dpi = 5; }, "--dpi"},
      {[](PapercraftFlags& f) { f.page = "A5"; }, "--page"},
      {[](PapercraftFlags& f) { f.print.layers = {"bones:black:a.obj"}; }, "black"},
  };
  for (const auto& [change, flag] : bad) {
    PapercraftFlags f = flags_with_layer();
    change(f);
    auto r = papercraft_recipe_from_flags(f);
    ASSERT_FALSE(r.ok()) << flag;
    EXPECT_THAT(r.error().message(), HasSubstr(flag));
    std::ostringstream out, err;
    app::NullProgress progress;
    EXPECT_EQ(run_papercraft_command(f, progress, out, err), kExitUsage) << flag;
    EXPECT_THAT(err.str(), HasSubstr("edutainer papercraft: "));
  }
}

TEST(PapercraftCommand, NoRecipeAndNoLayerIsAUsageError) {
  PapercraftFlags f;
  f.print.out = "out";
  std::ostringstream out, err;
  app::NullProgress progress;
  EXPECT_EQ(run_papercraft_command(f, progress, out, err), kExitUsage);
  EXPECT_THAT(err.str(), HasSubstr("give a recipe file or at least one --layer"));
}

TEST(PapercraftCommand, AMissingMeshIsAnInputErrorAndWritesNothing) {
  test::TempDir tmp;
  PapercraftFlags f;
  f.print.layers = {"bones:cyan:" + (tmp.path() / "nope.obj").string()};
  f.print.out = (tmp.path() / "out").string();
  std::ostringstream out, err;
  app::NullProgress progress;
  EXPECT_EQ(run_papercraft_command(f, progress, out, err), kExitUsage) << err.str();
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "out" / "report.json"));
}

}  // namespace
}  // namespace ae::cli
